// The white furnace (docs/sampling.md): a BRDF lit by a uniform white
// environment reflects its directional albedo E(theta_o) = the integral of
// f_r cos(theta_i) over the hemisphere, which energy conservation keeps at
// or below 1 and a lossless BRDF holds at 1. Estimated with the BRDF's own
// importance sampler (stratified (u1, u2)), per parameter set and angle:
// brdf-check --furnace prints it as a table and draws it.
#pragma once
#include "brdf/Plot.h"
#include "brdf/SamplingCheck.h"
#include <cstdint>
#include <string>
#include <vector>

namespace brdf {

struct FurnaceOptions {
  unsigned gridSide = 128; // gridSide^2 stratified samples per angle
  std::vector<double> thetaDegrees = {0, 10, 20, 30, 40, 50, 60, 70, 80, 85, 89};
};

struct FurnaceRow {
  double thetaDegrees = 0;
  // Rec. 709 luminance, and its standard error, over the finite samples
  // (NaN where there are none).
  double albedo = 0, sigma = 0;
  size_t nonFinite = 0; // samples left out: the BRDF was NaN or Inf there
};

struct FurnaceCurve {
  std::vector<Vec3d> params;
  std::string label; // "defaults", "ranges at 1/4", "ranges at 3/4"
  std::vector<FurnaceRow> rows;
};

struct FurnaceReport {
  std::string strategy;
  std::vector<FurnaceCurve> curves;
  // The largest E - 1 over 3 sigma (energy gain where positive), and where.
  double worstGain = -1;
  std::string worstWhere;
  size_t nonFinite = 0; // over every row
};

// The albedo at one outgoing direction, as the furnace and energy
// compensation's table estimate it: gridSide^2 stratified (u1, u2), jittered
// from `seed`, through the sampler's mixture at wo; the Rec. 709 luminance
// of f_r cos theta_i / pdf, a direction below the surface counting 0, a NaN
// or Inf value left out and counted. NaN where no value is finite.
struct SampledAlbedo {
  double albedo = 0, sigma = 0;
  size_t nonFinite = 0;
};
SampledAlbedo sampledAlbedo(const Function &f, Sampler &sampler, Interpreter<double> &eval, const Vec3d &wo,
                            const std::vector<Vec3d> &params, unsigned gridSide, std::uint64_t seed);

FurnaceReport runFurnace(const Function &f, const std::vector<Vec3d> &params, const FurnaceOptions &options = {});
std::string formatFurnaceText(const FurnaceReport &report, const std::string &file);
std::string formatFurnaceJson(const FurnaceReport &report, const std::string &file);
// E(theta_o) per parameter set, as curves for drawPlot (albedo axes).
std::vector<PlotCurve> furnaceCurves(const FurnaceReport &report);

} // namespace brdf
