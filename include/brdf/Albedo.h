// Directional albedo, the one definition brdf-check and brdf-plot share:
// rho(O) = integral over the hemisphere of I of f_r(I, O) cos(theta_I),
// per channel and as Rec. 709 luminance (docs/numerics.md).
#pragma once
#include "brdf/Interpreter.h"
#include <cstddef>
#include <vector>

namespace brdf {

// The definition in words, for reports that state what they measured.
inline constexpr const char *kAlbedoDefinition =
    "rho(O) = integral of f_r(I, O) cos theta_I over the hemisphere of I, per channel, and its Rec. 709 "
    "luminance 0.2126 r + 0.7152 g + 0.0722 b";

// Rec. 709 luminance, as the language's luminance(c).
inline double rec709Luminance(const Vec3d &c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }

// One angle's estimate, each value with its standard error sigma =
// stddev / sqrt(n) (an overstatement for a stratified estimate).
struct AlbedoEstimate {
  double thetaDegrees = 0;   // O's polar angle (azimuth 0)
  Vec3d albedo{}, sigma{};   // r, g, b
  double luminance = 0, luminanceSigma = 0;
  size_t samples = 0;        // finite samples averaged
  size_t nonFinite = 0;      // samples left out: NaN or Inf
  bool defined() const { return samples > 1; }
};

// The estimate for O at polar angle thetaDegrees: gridSide x gridSide
// cosine-weighted stratified samples of I (one jittered sample per cell,
// a fixed seed per call, so the same angle and grid give the same number
// in every tool), each sample pi * f_r. For an @cosine program the value
// is divided by cos(theta_I) first.
AlbedoEstimate directionalAlbedo(const Function &f, Interpreter<double> &interp, const std::vector<Vec3d> &params,
                                 double thetaDegrees, unsigned gridSide);

} // namespace brdf
