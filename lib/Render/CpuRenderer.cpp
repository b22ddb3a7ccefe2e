// The CPU backend: the same camera, the same per-vertex work as the
// generated vertex shader, perspective-correct interpolation at pixel
// centres, and the interpreter (double precision) for the BRDF in the
// local frame built from the interpolated normal and tangent.
#include "brdf/Camera.h"
#include "brdf/Render.h"
#include <algorithm>
#include <cmath>

namespace brdf {
namespace {
using V = std::array<double, 3>;
V sub(V a, V b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(V a, V b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V cross(V a, V b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
V normalize(V a) {
  double l = std::sqrt(dot(a, a));
  return l > 0 ? V{a[0] / l, a[1] / l, a[2] / l} : a;
}
V of(const std::array<float, 3> &a) { return {a[0], a[1], a[2]}; }

// The mesh in world space: the model rotation applied to positions,
// normals and tangents, as the vertex shader does.
Mesh rotated(const Mesh &mesh, const RenderSettings &s) {
  std::array<float, 9> r = normalMatrix(s);
  auto apply = [&](float x, float y, float z) {
    return std::array<float, 3>{r[0] * x + r[3] * y + r[6] * z, r[1] * x + r[4] * y + r[7] * z,
                                r[2] * x + r[5] * y + r[8] * z};
  };
  Mesh m = mesh;
  for (auto &p : m.positions)
    p = apply(p[0], p[1], p[2]);
  for (auto &n : m.normals)
    n = apply(n[0], n[1], n[2]);
  for (auto &t : m.tangents) {
    auto v = apply(t[0], t[1], t[2]);
    t = {v[0], v[1], v[2], t[3]};
  }
  return m;
}
} // namespace

Status renderWithCpu(const Function &f, const Mesh &mesh, const RenderSettings &s, LinearImage &out) {
  Interpreter<double> interpreter(f);
  return renderShadedWithCpu([&](const Vec3d &wi, const Vec3d &wo) { return interpreter.evaluate(wi, wo, s.params); },
                             f.cosineIncluded, mesh, s, out);
}

Status renderShadedWithCpu(const ShadeFunction &shade, bool cosineIncluded, const Mesh &objectMesh,
                           const RenderSettings &s, LinearImage &out) {
  const Mesh mesh = rotated(objectMesh, s);
  Matrix4 vp = viewProjection(s);
  size_t n = mesh.positions.size();
  std::vector<std::array<float, 4>> clip(n);
  std::vector<V> bitangent(n);
  for (size_t i = 0; i < n; ++i) {
    clip[i] = transformPoint(vp, mesh.positions[i]);
    // As the vertex shader: B = cross(N, T) * w, per vertex.
    V t = of({mesh.tangents[i][0], mesh.tangents[i][1], mesh.tangents[i][2]});
    V b = cross(normalize(of(mesh.normals[i])), normalize(t));
    bitangent[i] = {b[0] * mesh.tangents[i][3], b[1] * mesh.tangents[i][3], b[2] * mesh.tangents[i][3]};
  }
  out.width = s.width;
  out.height = s.height;
  out.rgba.assign(size_t(s.width) * s.height * 4, 0.0f);
  std::vector<float> depth(size_t(s.width) * s.height, 2.0f);
  size_t triangles = mesh.indices.size() / 3, reported = 0;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    if (s.progress && (t / 3) * 20 / std::max<size_t>(1, triangles) > reported)
      s.progress(double(++reported) / 20);
    unsigned idx[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    double sx[3], sy[3], sz[3], invW[3];
    bool behind = false;
    for (int k = 0; k < 3; ++k) {
      const auto &c = clip[idx[k]];
      if (c[3] <= 1e-6)
        behind = true;
      invW[k] = 1.0 / c[3];
      // Window coordinates snapped to 1/256 pixel, as GL rasterisers do
      // (llvmpipe's 8 sub-pixel bits), so both cover the same pixels.
      sx[k] = std::round((c[0] * invW[k] * 0.5 + 0.5) * s.width * 256) / 256;
      sy[k] = std::round((1 - (c[1] * invW[k] * 0.5 + 0.5)) * s.height * 256) / 256;
      sz[k] = c[2] * invW[k];
      // A vertex whose clip coordinates overflowed float (an OBJ's 2e38:
      // found by fuzz-obj) has no place on the screen: its triangle is not
      // drawn, rather than drawn with NaN weights.
      if (!std::isfinite(sx[k]) || !std::isfinite(sy[k]) || !std::isfinite(sz[k]))
        behind = true;
    }
    if (behind)
      continue;
    double area = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (sy[1] - sy[0]);
    if (area == 0)
      continue;
    // Clamped to the image before the conversion to int: a vertex far
    // outside the view (an OBJ's 1e10) projects past int's range, where the
    // conversion is undefined (found by fuzz-obj under UBSan).
    // (NaN, from a projection of inf, goes to -1: no pixel.)
    auto inRange = [](double v, double end) { return !(v > -1) ? -1 : !(v < end) ? int(end) : int(v); };
    auto column = [&](double v) { return inRange(v, double(s.width)); };
    auto row = [&](double v) { return inRange(v, double(s.height)); };
    int x0 = std::max(0, column(std::floor(std::min({sx[0], sx[1], sx[2]})))),
        x1 = std::min(int(s.width) - 1, column(std::ceil(std::max({sx[0], sx[1], sx[2]})))),
        y0 = std::max(0, row(std::floor(std::min({sy[0], sy[1], sy[2]})))),
        y1 = std::min(int(s.height) - 1, row(std::ceil(std::max({sy[0], sy[1], sy[2]}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        double px = x + 0.5, py = y + 0.5;
        double w[3];
        bool inside = true;
        for (int k = 0; k < 3; ++k) {
          int a = (k + 1) % 3, b = (k + 2) % 3;
          double e = ((sx[b] - sx[a]) * (py - sy[a]) - (sy[b] - sy[a]) * (px - sx[a])) / area;
          w[k] = e;
          if (e < 0)
            inside = false;
          else if (e == 0) {
            // A centre exactly on an edge belongs to one triangle: GL's
            // top-left rule, in GL's window coordinates (y up).
            double dx = (sx[b] - sx[a]) * (area > 0 ? 1 : -1), dy = -(sy[b] - sy[a]) * (area > 0 ? 1 : -1);
            bool topLeft = (dy == 0 && dx < 0) || dy > 0;
            inside &= topLeft;
          }
        }
        if (!inside)
          continue;
        double z = w[0] * sz[0] + w[1] * sz[1] + w[2] * sz[2];
        size_t pixel = size_t(y) * s.width + size_t(x);
        if (z < -1 || z > 1 || z >= depth[pixel])
          continue;
        depth[pixel] = float(z);
        // Perspective-correct weights, as GL interpolates varyings.
        double pw[3], sum = 0;
        for (int k = 0; k < 3; ++k)
          sum += pw[k] = w[k] * invW[k];
        V position{}, normal{}, tangent{}, bit{};
        for (int k = 0; k < 3; ++k) {
          double wk = pw[k] / sum;
          for (int c = 0; c < 3; ++c) {
            position[c] += wk * mesh.positions[idx[k]][c];
            normal[c] += wk * mesh.normals[idx[k]][c];
            tangent[c] += wk * mesh.tangents[idx[k]][c];
            bit[c] += wk * bitangent[idx[k]][c];
          }
        }
        V N = normalize(normal), I = normalize(sub(of(s.light), position)), O = normalize(sub(of(s.camera), position));
        // The local frame: N, and the tangent made orthogonal to it.
        V T = normalize(sub(tangent, {N[0] * dot(N, tangent), N[1] * dot(N, tangent), N[2] * dot(N, tangent)}));
        V B = cross(N, T);
        if (dot(B, bit) < 0)
          B = {-B[0], -B[1], -B[2]};
        Vec3d wi{dot(I, T), dot(I, B), dot(I, N)}, wo{dot(O, T), dot(O, B), dot(O, N)};
        if (s.probe && s.probePixel && (*s.probePixel)[0] == unsigned(x) && (*s.probePixel)[1] == unsigned(y))
          s.probe(wi, wo);
        Vec3d value = shade(wi, wo);
        double cosine = cosineIncluded ? 1.0 : std::max(dot(N, I), 0.0);
        for (int c = 0; c < 3; ++c)
          out.rgba[pixel * 4 + size_t(c)] = float(value[size_t(c)] * cosine * s.lightIntensity);
        out.rgba[pixel * 4 + 3] = 1.0f;
      }
  }
  if (s.progress)
    s.progress(1.0);
  return {};
}

} // namespace brdf
