// BRDF plots as BRDF Explorer users look at them first: the BRDF in the
// plane of incidence (polar), against the half-angle theta_h, and the
// directional albedo against the incident angle, several BRDFs overlaid;
// and the image slice, f_r over theta_h x theta_d, as measured (MERL)
// BRDFs are usually shown, one panel per BRDF.
#pragma once
#include "brdf/Expected.h"
#include "brdf/CommandLine.h"
#include "brdf/Function.h"
#include "brdf/Interpreter.h"
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace brdf {

// Furnace: the white-furnace albedo E(theta_o) of each BRDF at its three
// parameter sets, estimated with its importance sampler (brdf/Furnace.h).
// Sampling: for O at thetaOutgoingDegrees, the density over theta_i of the
// directions the sampler draws (a histogram) beside its pdf's marginal.
enum class PlotKind { Polar, ThetaH, Albedo, Slice, Lobe3D, Furnace, Sampling };

struct PlotCurve {
  std::string label;
  std::vector<double> x, y; // degrees and the value plotted
};

struct PlotInput {
  const Function *function; // null for a measured input
  std::vector<Vec3d> params;
  std::string label;
  // A measured BRDF (brdf-plot --measured: a MERL table's lookup), f_r at
  // (wi, wo): plotted as polar, theta-h and slice only.
  std::function<Vec3d(const Vec3d &, const Vec3d &)> measured;
};

struct PlotSettings {
  PlotKind kind = PlotKind::Polar;
  double thetaIncidentDegrees = 45; // polar: the incident direction
  double thetaOutgoingDegrees = 45; // sampling: the outgoing direction (azimuth 0)
  unsigned samples = 64;            // albedo: samples per axis of the stratified grid
  double phiDDegrees = 90;          // slice and theta-h: the difference angle's azimuth
  double thetaDDegrees = 0;         // theta-h: the difference angle
  std::string title;                // instead of the kind's own title, where not empty
  double viewAzimuthDegrees = -60, viewElevationDegrees = 25; // lobe3d: where the camera is
  unsigned width = 720, height = 540;
};

// --kind, --theta-i, --samples and --size as brdf-plot spells them, or fails
// with the error.
Status plotSettingsFromCommandLine(const CommandLine &cl, PlotSettings &settings);

// Samples each BRDF (its luminance, Rec. 709; f_r, the cosine divided out
// of an @cosine file). Albedo is the cosine-weighted stratified estimate of
// the integral of f_r cos(theta_o) over the hemisphere.
std::vector<PlotCurve> samplePlot(const std::vector<PlotInput> &inputs, const PlotSettings &settings);

// Any kind of plot of `inputs`, as brdf-plot and brdf-studio's Plots tab
// draw it: sampled, its numbers written to `dataPath` as CSV where given,
// drawn to `path` (SVG or PNG by the extension). Fails with an error.
Status plotToFile(const std::vector<PlotInput> &inputs, const PlotSettings &settings, const std::string &path,
                  const std::string &dataPath = "");

// Draws the curves with axes, labels, grid and legend; SVG or PNG by the
// file name's extension (cairo). Fails with an error.
Status drawPlot(const std::vector<PlotCurve> &curves, const PlotSettings &settings, const std::string &path);

// The curves as CSV: curve,x,y per line.
std::string plotCsv(const std::vector<PlotCurve> &curves);

// One BRDF's image slice: f_r (luminance; the cosine divided out of an
// @cosine file) at the centres of a 90 x 90 grid of one-degree cells over
// theta_h (columns) and theta_d (rows) in Rusinkiewicz's half/difference
// parameterisation, with phi_h = 0 and phi_d = settings.phiDDegrees. NaN
// where I or O is below the horizon.
struct SliceImage {
  static constexpr unsigned kCells = 90;
  std::string label;
  std::vector<double> value; // value[row * kCells + column]: theta_d row, theta_h column
  double at(unsigned thetaH, unsigned thetaD) const { return value[thetaD * kCells + thetaH]; }
};
// The directions (local frame: N = +z, T = +x) at theta_h, theta_d,
// phi_d (phi_h = 0), in degrees: I and O, mirror images about H.
std::pair<Vec3d, Vec3d> halfDifferenceDirections(double thetaH, double thetaD, double phiD);
std::vector<SliceImage> sampleSlices(const std::vector<PlotInput> &inputs, const PlotSettings &settings);
// One panel per BRDF, side by side: log10 of f_r in viridis over four
// decades up to the values' 99th percentile (rounded up to a power of
// ten), a colour bar, grey where undefined.
Status drawSlices(const std::vector<SliceImage> &slices, const PlotSettings &settings, const std::string &path);
// curve,theta_h,theta_d,value per cell (the cell centres, in degrees).
std::string sliceCsv(const std::vector<SliceImage> &slices);
// Where drawSlices puts panel k of `count` (its left and top edges and its
// side, in pixels), and which cell a pixel of the drawing falls in: for a
// readout under the cursor.
struct SlicePanel {
  double left, top, side;
};
SlicePanel slicePanel(const PlotSettings &settings, size_t count, size_t k);
struct SliceCell {
  size_t panel;
  unsigned thetaH, thetaD; // the cell's column and row (its centre is + 0.5 degrees)
};
std::optional<SliceCell> sliceCellAt(const PlotSettings &settings, size_t count, double x, double y);

// One BRDF's 3D lobe for the incident direction at settings.thetaIncident
// (from phi = 180, as the polar plot's light): the radius in each outgoing
// direction is f_r(I, O) cos(theta_I), the outgoing radiance for a unit
// incident radiance (an @cosine formula's value as it is), on a grid of
// kTheta + 1 polar angles from 0 to 90 degrees by kPhi azimuths.
struct LobeSurface {
  static constexpr unsigned kTheta = 45, kPhi = 96;
  std::string label;
  Vec3d incident;
  std::vector<double> radius; // radius[t * kPhi + p]: theta_o = 2t degrees, phi_o = p * 360 / kPhi
  double at(unsigned t, unsigned p) const { return radius[t * kPhi + p]; }
};
std::vector<LobeSurface> sampleLobes(const std::vector<PlotInput> &inputs, const PlotSettings &settings);
// One panel per BRDF: the surface seen from the camera's azimuth and
// elevation (--view), shaded and coloured by radius, over the tangent
// plane's disc, with N and the incident direction drawn.
Status drawLobes(const std::vector<LobeSurface> &lobes, const PlotSettings &settings, const std::string &path);
// curve,theta_o,phi_o,radius per grid point (degrees).
std::string lobeCsv(const std::vector<LobeSurface> &lobes);

} // namespace brdf
