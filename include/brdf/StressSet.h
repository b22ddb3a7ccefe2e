// The inputs brdf-check evaluates a BRDF at: a dense grid of direction
// pairs that includes every degenerate case a renderer meets (normal
// incidence, grazing at 89.9, 89.999 and exactly 90 degrees, just below
// the horizon, I = O, I mirrored to O so H = N, I = -O so H is undefined)
// and every parameter at its range minimum, maximum and default.
#pragma once
#include "brdf/Interpreter.h"
#include <string>
#include <vector>

namespace brdf {

struct DirectionPair {
  Vec3d wi, wo;
};

struct ParameterConfiguration {
  std::string label; // "defaults", "alpha=min", "all at max", ...
  std::vector<Vec3d> values;
};

struct StressSet {
  std::vector<DirectionPair> pairs;
  std::vector<ParameterConfiguration> configurations;
  size_t size() const { return pairs.size() * configurations.size(); }
};

// The polar angles (degrees) of the grid; 90.001 and 91 are below the horizon.
const std::vector<double> &stressPolarAngles();

// The direction at polar angle theta and azimuth phi (degrees) in the local
// frame; theta = 90 gives z = 0 exactly, not cos(pi/2) ~ 6e-17.
Vec3d directionAt(double thetaDegrees, double phiDegrees);

// Both directions within 85 degrees of N and |I + O| > 1e-3: where the
// guards must not change the value (docs/numerics.md).
bool isNonDegenerate(const Vec3d &wi, const Vec3d &wo);
// Both directions on or above the horizon.
bool isAboveHorizon(const Vec3d &wi, const Vec3d &wo);

// `base` is the configuration to vary (the defaults with --param applied).
StressSet buildStressSet(const Function &f, const std::vector<Vec3d> &base);

// "(theta 89.999, phi 90)" for a direction.
std::string describeDirection(const Vec3d &d);

} // namespace brdf
