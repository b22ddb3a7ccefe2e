#include "brdf/Render.h"
#include <cmath>
#include <numbers>
#include <tiny_obj_loader.h>

namespace brdf {

Mesh makeSphere(unsigned slices, unsigned stacks) {
  Mesh m;
  for (unsigned j = 0; j <= stacks; ++j) {
    double theta = std::numbers::pi * j / stacks;
    for (unsigned i = 0; i <= slices; ++i) {
      double phi = 2 * std::numbers::pi * i / slices;
      float x = float(std::sin(theta) * std::cos(phi)), y = float(std::cos(theta)),
            z = float(std::sin(theta) * std::sin(phi));
      m.positions.push_back({x, y, z});
      m.normals.push_back({x, y, z});
      // d/dphi of the position: the tangent; at the poles any unit vector
      // orthogonal to the normal.
      float tx = float(-std::sin(phi)), tz = float(std::cos(phi));
      m.tangents.push_back({tx, 0.0f, tz, 1.0f});
    }
  }
  for (unsigned j = 0; j < stacks; ++j)
    for (unsigned i = 0; i < slices; ++i) {
      unsigned a = j * (slices + 1) + i, b = a + slices + 1;
      m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  return m;
}

Mesh makeTorus(unsigned rings, unsigned sides) {
  Mesh m;
  const double big = 0.7, small = 0.3;
  for (unsigned j = 0; j <= sides; ++j) {
    double v = 2 * std::numbers::pi * j / sides;
    for (unsigned i = 0; i <= rings; ++i) {
      double u = 2 * std::numbers::pi * i / rings;
      double nx = std::cos(v) * std::cos(u), ny = std::sin(v), nz = std::cos(v) * std::sin(u);
      m.positions.push_back({float(big * std::cos(u) + small * nx), float(small * ny), float(big * std::sin(u) + small * nz)});
      m.normals.push_back({float(nx), float(ny), float(nz)});
      m.tangents.push_back({float(-std::sin(u)), 0.0f, float(std::cos(u)), 1.0f});
    }
  }
  for (unsigned j = 0; j < sides; ++j)
    for (unsigned i = 0; i < rings; ++i) {
      unsigned a = j * (rings + 1) + i, b = a + rings + 1;
      m.indices.insert(m.indices.end(), {a, a + 1, b, a + 1, b + 1, b});
    }
  return m;
}

Status loadObj(const std::string &path, Mesh &mesh) {
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path))
    return failure("cannot read the OBJ file '" + path + "': " + (reader.Error().empty() ? "unreadable" : reader.Error()));
  const auto &attrib = reader.GetAttrib();
  mesh = Mesh();
  // Every index is checked against what the file declares (tinyobjloader
  // has already turned relative, negative ones into absolute ones, and
  // leaves an index it could not resolve out of range), and every number
  // must be finite: a face may not send the renderer outside the arrays.
  size_t vertices = attrib.vertices.size() / 3, normals = attrib.normals.size() / 3, corner = 0;
  auto finite = [](const float *v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); };
  for (const auto &shape : reader.GetShapes())
    for (const auto &index : shape.mesh.indices) {
      size_t face = corner++ / 3 + 1;
      if (index.vertex_index < 0 || size_t(index.vertex_index) >= vertices)
        return failure("'" + path + "': face " + std::to_string(face) + " refers to vertex " +
                       std::to_string(long(index.vertex_index) + 1) + ", but the file has " + std::to_string(vertices) +
                       (vertices == 1 ? " vertex" : " vertices"));
      const float *p = &attrib.vertices[size_t(3 * index.vertex_index)];
      if (!finite(p))
        return failure("'" + path + "': vertex " + std::to_string(index.vertex_index + 1) +
                       " has a coordinate that is not a finite number");
      mesh.positions.push_back({p[0], p[1], p[2]});
      if (index.normal_index >= 0) {
        if (size_t(index.normal_index) >= normals)
          return failure("'" + path + "': face " + std::to_string(face) + " refers to normal " +
                         std::to_string(index.normal_index + 1) + ", but the file has " + std::to_string(normals));
        const float *n = &attrib.normals[size_t(3 * index.normal_index)];
        if (!finite(n))
          return failure("'" + path + "': normal " + std::to_string(index.normal_index + 1) +
                         " has a component that is not a finite number");
        mesh.normals.push_back({n[0], n[1], n[2]});
      }
      mesh.indices.push_back(unsigned(mesh.indices.size()));
    }
  if (mesh.indices.empty())
    return failure("'" + path + "' has no triangles");
  // OBJ's normals need not be of unit length (found by fuzz-obj: a `vn 0 0
  // 31` outweighed its neighbours in the interpolation, a `vn 0 0 0` made
  // the shading NaN). Each is scaled to length 1, as other importers do; a
  // zero one, a corner without one, and every corner of a file without
  // normals take the face's own normal; a face of no area takes +z.
  if (mesh.normals.size() != mesh.positions.size()) // some corners without: none from the file
    mesh.normals.assign(mesh.positions.size(), {0, 0, 0});
  auto unit = [](std::array<float, 3> &n) {
    double l = std::sqrt(double(n[0]) * n[0] + double(n[1]) * n[1] + double(n[2]) * n[2]);
    if (!(l > 0) || !std::isfinite(l))
      return false;
    n = {float(n[0] / l), float(n[1] / l), float(n[2] / l)};
    return true;
  };
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    auto &a = mesh.positions[t], &b = mesh.positions[t + 1], &c = mesh.positions[t + 2];
    double u[3] = {double(b[0]) - a[0], double(b[1]) - a[1], double(b[2]) - a[2]},
           v[3] = {double(c[0]) - a[0], double(c[1]) - a[1], double(c[2]) - a[2]};
    std::array<float, 3> face = {float(u[1] * v[2] - u[2] * v[1]), float(u[2] * v[0] - u[0] * v[2]),
                                 float(u[0] * v[1] - u[1] * v[0])};
    if (!unit(face))
      face = {0, 0, 1};
    for (size_t k = t; k < t + 3; ++k)
      if (!unit(mesh.normals[k]))
        mesh.normals[k] = face;
  }
  for (const auto &n : mesh.normals) { // a tangent orthogonal to the normal
    std::array<float, 3> up = std::fabs(n[1]) < 0.99f ? std::array<float, 3>{0, 1, 0} : std::array<float, 3>{1, 0, 0};
    std::array<float, 3> t = {up[1] * n[2] - up[2] * n[1], up[2] * n[0] - up[0] * n[2], up[0] * n[1] - up[1] * n[0]};
    float l = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    mesh.tangents.push_back({t[0] / l, t[1] / l, t[2] / l, 1.0f});
  }
  return {};
}

} // namespace brdf
