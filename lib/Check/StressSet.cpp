#include "brdf/StressSet.h"
#include "brdf/NumberFormat.h"
#include <algorithm>
#include <cmath>
#include <numbers>

namespace brdf {

const std::vector<double> &stressPolarAngles() {
  static const std::vector<double> angles = {0, 1e-3, 10, 30, 45, 60, 75, 85, 89, 89.9, 89.999, 90, 90.001, 91};
  return angles;
}

static const std::vector<double> kAzimuths = {0, 30, 90, 135, 180, 270};

Vec3d directionAt(double thetaDegrees, double phiDegrees) {
  double theta = thetaDegrees * std::numbers::pi / 180, phi = phiDegrees * std::numbers::pi / 180;
  double z = thetaDegrees == 90 ? 0 : std::cos(theta), r = std::sin(theta);
  double x = r * std::cos(phi), y = r * std::sin(phi);
  // Exact zeros at the axes keep I = -O and mirror pairs exact.
  if (phiDegrees == 90 || phiDegrees == 270)
    x = 0;
  if (phiDegrees == 0 || phiDegrees == 180)
    y = 0;
  return {x, y, z};
}

bool isNonDegenerate(const Vec3d &wi, const Vec3d &wo) {
  double limit = std::cos(85 * std::numbers::pi / 180);
  double sx = wi[0] + wo[0], sy = wi[1] + wo[1], sz = wi[2] + wo[2];
  return wi[2] >= limit && wo[2] >= limit && std::sqrt(sx * sx + sy * sy + sz * sz) > 1e-3;
}

bool isAboveHorizon(const Vec3d &wi, const Vec3d &wo) { return wi[2] >= 0 && wo[2] >= 0; }

std::string describeDirection(const Vec3d &d) {
  double theta = std::acos(std::clamp(d[2], -1.0, 1.0)) * 180 / std::numbers::pi;
  double phi = std::atan2(d[1], d[0]) * 180 / std::numbers::pi;
  if (phi < 0)
    phi += 360;
  auto round = [](double x) { return std::round(x * 1000) / 1000; };
  return "(theta " + formatShortest(round(theta)) + ", phi " + formatShortest(round(phi)) + ")";
}

StressSet buildStressSet(const Function &f, const std::vector<Vec3d> &base) {
  StressSet set;
  std::vector<Vec3d> directions;
  for (double theta : stressPolarAngles())
    for (double phi : kAzimuths) {
      directions.push_back(directionAt(theta, phi));
      if (theta == 0)
        break; // one direction at the pole
    }
  for (const Vec3d &wi : directions)
    for (const Vec3d &wo : directions)
      set.pairs.push_back({wi, wo});
  for (const Vec3d &wi : directions)
    set.pairs.push_back({wi, {-wi[0], -wi[1], -wi[2]}}); // I = -O: H undefined

  set.configurations.push_back({"defaults", base});
  std::vector<Vec3d> allMin = base, allMax = base;
  bool anyRange = false;
  for (size_t i = 0; i < f.params.size(); ++i) {
    const Parameter &p = f.params[i];
    std::pair<double, double> range;
    if (p.kind == ParamKind::Bool)
      range = {0, 1};
    else if (p.range)
      range = *p.range;
    else
      continue;
    anyRange = true;
    for (auto [which, value] : {std::pair{"min", range.first}, std::pair{"max", range.second}}) {
      std::vector<Vec3d> values = base;
      values[i] = {value, value, value};
      set.configurations.push_back({p.name + "=" + which, values});
    }
    allMin[i] = {range.first, range.first, range.first};
    allMax[i] = {range.second, range.second, range.second};
  }
  if (anyRange) {
    set.configurations.push_back({"all at min", allMin});
    set.configurations.push_back({"all at max", allMax});
  }
  return set;
}

} // namespace brdf
