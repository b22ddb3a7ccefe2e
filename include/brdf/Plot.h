// BRDF plots as BRDF Explorer users look at them first: the BRDF in the
// plane of incidence (polar), against the half-angle theta_h, and the
// directional albedo against the incident angle; several BRDFs overlaid.
#pragma once
#include "brdf/Expected.h"
#include "brdf/CommandLine.h"
#include "brdf/Function.h"
#include "brdf/Interpreter.h"
#include <string>
#include <vector>

namespace brdf {

enum class PlotKind { Polar, ThetaH, Albedo };

struct PlotCurve {
  std::string label;
  std::vector<double> x, y; // degrees and the value plotted
};

struct PlotInput {
  const Function *function;
  std::vector<Vec3d> params;
  std::string label;
};

struct PlotSettings {
  PlotKind kind = PlotKind::Polar;
  double thetaIncidentDegrees = 45; // polar: the incident direction
  unsigned samples = 64;            // albedo: samples per axis of the stratified grid
  unsigned width = 720, height = 540;
};

// --kind, --theta-i, --samples and --size as brdf-plot spells them, or fails
// with the error.
Status plotSettingsFromCommandLine(const CommandLine &cl, PlotSettings &settings);

// Samples each BRDF (its luminance, Rec. 709; f_r, the cosine divided out
// of an @cosine file). Albedo is the cosine-weighted stratified estimate of
// the integral of f_r cos(theta_o) over the hemisphere.
std::vector<PlotCurve> samplePlot(const std::vector<PlotInput> &inputs, const PlotSettings &settings);

// Draws the curves with axes, labels, grid and legend; SVG or PNG by the
// file name's extension (cairo). Fails with an error.
Status drawPlot(const std::vector<PlotCurve> &curves, const PlotSettings &settings, const std::string &path);

// The curves as CSV: curve,x,y per line.
std::string plotCsv(const std::vector<PlotCurve> &curves);

} // namespace brdf
