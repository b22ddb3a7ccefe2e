// libFuzzer harness: any bytes as an OBJ file (brdf-render --mesh,
// brdf-studio --mesh). loadObj fails with an error or gives a mesh the
// renderer can draw: every index in range, every number finite, unit
// normals and tangents; the CPU renderer then draws it (a small image,
// a Lambertian BRDF) without reading outside the mesh, and every covered
// pixel is finite.
#include "FuzzOracles.h"
#include "brdf/Frontend.h"
#include "brdf/Render.h"
#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

using namespace brdf;

bool unitLength(const float *v) {
  double l = std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]);
  return std::isfinite(l) && std::fabs(l - 1) < 1e-3;
}

void checkMesh(const Mesh &mesh) {
  if (mesh.indices.empty() || mesh.indices.size() % 3)
    fuzz::failOracle("loadObj succeeded with no whole triangle");
  if (mesh.normals.size() != mesh.positions.size() || mesh.tangents.size() != mesh.positions.size())
    fuzz::failOracle("loadObj gave attribute arrays of different sizes");
  for (unsigned index : mesh.indices)
    if (index >= mesh.positions.size())
      fuzz::failOracle("loadObj gave an index past the vertices", std::to_string(index));
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    for (float x : mesh.positions[v])
      if (!std::isfinite(x))
        fuzz::failOracle("loadObj gave a position that is not finite");
    if (!unitLength(mesh.normals[v].data()))
      fuzz::failOracle("loadObj gave a normal that is not of unit length", std::to_string(v));
    if (!unitLength(mesh.tangents[v].data()))
      fuzz::failOracle("loadObj gave a tangent that is not of unit length", std::to_string(v));
  }
}

const Function &lambert() {
  static std::unique_ptr<Function> f = [] {
    SourceBuffer source("lambert.brdf", "param kd: color = rgb(0.5, 0.5, 0.5)\nkd / pi\n");
    DiagnosticEngine diags(&source);
    return compileSource(source, diags, {});
  }();
  return *f;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (size > 8192)
    return -1;
  // tinyobjloader reads a file: one per process, rewritten each run.
  static const std::string path = "/tmp/brdf-fuzz-obj-" + std::to_string(::getpid()) + ".obj";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char *>(data), std::streamsize(size));
  }
  try {
    Mesh mesh;
    if (!loadObj(path, mesh))
      return 0;
    checkMesh(mesh);
    RenderSettings settings;
    settings.width = settings.height = 24;
    settings.params = defaultParamValues(lambert());
    LinearImage image;
    if (Status drawn = renderWithCpu(lambert(), mesh, settings, image); !drawn)
      fuzz::failOracle("the CPU renderer refused a mesh loadObj accepted", drawn.error());
    if (findNonFinitePixels(image).count)
      fuzz::failOracle("a Lambertian mesh rendered a pixel that is not finite");
  } catch (const std::exception &e) {
    fuzz::failOracle("an exception escaped loadObj or the renderer", e.what());
  }
  return 0;
}
