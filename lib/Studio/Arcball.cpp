#include "brdf/Arcball.h"
#include <algorithm>
#include <cmath>
#include <numbers>

namespace brdf {
namespace {
using V = std::array<float, 3>;
V cross(V a, V b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
float dot(V a, V b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V normalize(V v) {
  float l = std::sqrt(dot(v, v));
  return l > 0 ? V{v[0] / l, v[1] / l, v[2] / l} : v;
}
// A window point on the unit ball (Shoemake), outside it on the rim.
V onBall(float x, float y) {
  float r2 = x * x + y * y;
  if (r2 > 1) {
    float r = std::sqrt(r2);
    return {x / r, y / r, 0};
  }
  return {x, y, std::sqrt(1 - r2)};
}
} // namespace

Quaternion arcballRotation(float x0, float y0, float x1, float y1, const std::array<float, 3> &camera) {
  V a = onBall(x0, y0), b = onBall(x1, y1);
  V axisView = cross(a, b);
  float c = std::clamp(dot(a, b), -1.0f, 1.0f);
  if (dot(axisView, axisView) < 1e-12f)
    return {1, 0, 0, 0};
  // The view's basis in world space, as viewProjection builds it.
  V back = normalize(camera), f = {-back[0], -back[1], -back[2]};
  V up = std::fabs(f[1]) > 0.999f ? V{0, 0, -1} : V{0, 1, 0};
  V side = normalize(cross(f, up)), u = cross(side, f);
  V axis = normalize({side[0] * axisView[0] + u[0] * axisView[1] + back[0] * axisView[2],
                      side[1] * axisView[0] + u[1] * axisView[1] + back[1] * axisView[2],
                      side[2] * axisView[0] + u[2] * axisView[1] + back[2] * axisView[2]});
  float angle = std::acos(c), s = std::sin(angle / 2);
  return {std::cos(angle / 2), axis[0] * s, axis[1] * s, axis[2] * s};
}

Quaternion compose(const Quaternion &a, const Quaternion &b) {
  Quaternion r = {b[0] * a[0] - b[1] * a[1] - b[2] * a[2] - b[3] * a[3],
                  b[0] * a[1] + b[1] * a[0] + b[2] * a[3] - b[3] * a[2],
                  b[0] * a[2] - b[1] * a[3] + b[2] * a[0] + b[3] * a[1],
                  b[0] * a[3] + b[1] * a[2] - b[2] * a[1] + b[3] * a[0]};
  float l = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
  return l > 0 ? Quaternion{r[0] / l, r[1] / l, r[2] / l, r[3] / l} : Quaternion{1, 0, 0, 0};
}

std::array<float, 3> dragLight(const std::array<float, 3> &light, float dx, float dy) {
  float distance = std::sqrt(dot(light, light));
  if (!(distance > 0))
    return light;
  const float pi = std::numbers::pi_v<float>, limit = pi / 2 - pi / 180;
  float azimuth = std::atan2(light[0], light[2]) + dx * pi / 2;
  float elevation = std::clamp(std::asin(std::clamp(light[1] / distance, -1.0f, 1.0f)) + dy * pi / 4, -limit, limit);
  return {distance * std::cos(elevation) * std::sin(azimuth), distance * std::sin(elevation),
          distance * std::cos(elevation) * std::cos(azimuth)};
}

} // namespace brdf
