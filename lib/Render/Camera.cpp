#include "brdf/Camera.h"
#include <cmath>
#include <numbers>

namespace brdf {

static Matrix4 multiply(const Matrix4 &a, const Matrix4 &b) {
  Matrix4 r{};
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row)
      for (int k = 0; k < 4; ++k)
        r[size_t(c * 4 + row)] += a[size_t(k * 4 + row)] * b[size_t(c * 4 + k)];
  return r;
}

Matrix4 viewProjection(const RenderSettings &s) {
  // View: look from the camera at the origin, +y up.
  std::array<float, 3> eye = s.camera, f = {-eye[0], -eye[1], -eye[2]};
  auto normalize = [](std::array<float, 3> v) {
    float l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return std::array<float, 3>{v[0] / l, v[1] / l, v[2] / l};
  };
  auto cross = [](std::array<float, 3> a, std::array<float, 3> b) {
    return std::array<float, 3>{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  f = normalize(f);
  std::array<float, 3> up = std::fabs(f[1]) > 0.999f ? std::array<float, 3>{0, 0, -1} : std::array<float, 3>{0, 1, 0};
  std::array<float, 3> side = normalize(cross(f, up)), u = cross(side, f);
  auto dot = [](std::array<float, 3> a, std::array<float, 3> b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  Matrix4 view = {side[0], u[0], -f[0], 0, side[1], u[1], -f[1], 0, side[2], u[2], -f[2], 0,
                  -dot(side, eye), -dot(u, eye), dot(f, eye), 1};
  float aspect = float(s.width) / float(s.height), nearPlane = 0.1f, farPlane = 100.0f;
  float t = 1.0f / std::tan(s.fovDegrees * float(std::numbers::pi) / 360.0f);
  Matrix4 projection = {t / aspect, 0, 0, 0, 0, t, 0, 0, 0, 0, (farPlane + nearPlane) / (nearPlane - farPlane), -1,
                        0, 0, 2 * farPlane * nearPlane / (nearPlane - farPlane), 0};
  return multiply(projection, view);
}

std::array<float, 9> normalMatrix(const RenderSettings &s) {
  // Normalised first, so a quaternion typed by hand still rotates.
  auto [w0, x0, y0, z0] = s.rotation;
  float l = std::sqrt(w0 * w0 + x0 * x0 + y0 * y0 + z0 * z0);
  float w = l > 0 ? w0 / l : 1, x = l > 0 ? x0 / l : 0, y = l > 0 ? y0 / l : 0, z = l > 0 ? z0 / l : 0;
  return {1 - 2 * (y * y + z * z), 2 * (x * y + w * z),     2 * (x * z - w * y),
          2 * (x * y - w * z),     1 - 2 * (x * x + z * z), 2 * (y * z + w * x),
          2 * (x * z + w * y),     2 * (y * z - w * x),     1 - 2 * (x * x + y * y)}; // column-major
}

Matrix4 modelMatrix(const RenderSettings &s) {
  std::array<float, 9> r = normalMatrix(s);
  return {r[0], r[1], r[2], 0, r[3], r[4], r[5], 0, r[6], r[7], r[8], 0, 0, 0, 0, 1};
}

std::array<float, 4> transformPoint(const Matrix4 &m, const std::array<float, 3> &p) {
  std::array<float, 4> r{};
  for (int row = 0; row < 4; ++row)
    r[size_t(row)] = m[size_t(row)] * p[0] + m[size_t(4 + row)] * p[1] + m[size_t(8 + row)] * p[2] + m[size_t(12 + row)];
  return r;
}

} // namespace brdf
