// Rendering a BRDF the way the seed paper's Figure 2 does: a lit mesh with
// a point light, on OpenGL (OSMesa, the GLSL target's shaders as
// brdf-emit writes them) or on the CPU (a rasteriser with the same camera,
// interpolation and tone mapping, shading with the interpreter).
#pragma once
#include "brdf/Expected.h"
#include "brdf/Function.h"
#include "brdf/Interpreter.h"
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace brdf {

struct Mesh {
  std::vector<std::array<float, 3>> positions, normals;
  std::vector<std::array<float, 4>> tangents; // xyz tangent, w bitangent sign
  std::vector<unsigned> indices;              // triangles
};

// A UV sphere of radius 1 with normals and tangents (T along +phi).
Mesh makeSphere(unsigned slices = 64, unsigned stacks = 32);
// A torus about +y, radii 0.7 (to the tube's centre) and 0.3, with normals
// and tangents (T along the big circle): a mesh whose curvature changes
// sign, so a BRDF shows on concave and convex parts.
Mesh makeTorus(unsigned rings = 96, unsigned sides = 48);
// An OBJ file (tinyobjloader); normals computed where the file has none,
// tangents from the normal and the world up axis. Fails with an error.
Status loadObj(const std::string &path, Mesh &mesh);

// brdf-studio's background (and brdf-render --background=grey): linear
// mid grey, so the unlit side of the mesh stands out.
inline constexpr float kNeutralGreyBackground = 0.18f;

struct RenderSettings {
  unsigned width = 256, height = 256;
  std::array<float, 3> light{2.5f, 3.0f, 4.0f};  // world-space point light
  std::array<float, 3> camera{0.0f, 0.0f, 3.2f}; // looking at the origin, +y up
  float fovDegrees = 45;
  // The mesh's rotation about the origin, a unit quaternion (w, x, y, z):
  // what brdf-studio's arcball turns.
  std::array<float, 4> rotation{1.0f, 0.0f, 0.0f, 0.0f};
  // Linear radiance where no triangle covers a pixel (toneMap fills it in):
  // black by default; brdf-studio's neutral grey shows the unlit side.
  std::array<float, 3> background{0.0f, 0.0f, 0.0f};
  // The light's intensity (no falloff: the shaders' brdf_LightIntensity).
  // Unset (< 0): pi for an f_r file, so a white Lambertian shows its
  // albedo, and 1 for an @cosine file, whose formula is the shading value.
  float lightIntensity = -1;
  float exposure = 1;
  float gamma = 0; // 0: the sRGB curve (the default); otherwise encode with 1/gamma
  // Called now and then by the CPU backend with the fraction done.
  void (*progress)(double fraction) = nullptr;
  std::vector<Vec3d> params; // values per parameter of the BRDF
  // The CPU backend calls `probe` with the local-frame directions (I, O) it
  // shades pixel `probePixel` (x, y; row 0 at the top) with, if it covers it:
  // what brdf-render reports for a NaN pixel.
  std::optional<std::array<unsigned, 2>> probePixel;
  std::function<void(const Vec3d &wi, const Vec3d &wo)> probe;
};


// Linear radiance per pixel, RGB, row 0 at the top; alpha 0 where no
// triangle covers the pixel.
struct LinearImage {
  unsigned width = 0, height = 0;
  std::vector<float> rgba;
};

// The covered pixels whose radiance is NaN or infinite, and the first of
// them in reading order.
struct NonFinitePixels {
  size_t count = 0;
  unsigned x = 0, y = 0;
};
NonFinitePixels findNonFinitePixels(const LinearImage &image);

// Fails with an error (no GL context, a shader that fails with its log).
Status renderWithGl(const Function &f, const Mesh &mesh, const RenderSettings &s, LinearImage &out);
Status renderWithCpu(const Function &f, const Mesh &mesh, const RenderSettings &s, LinearImage &out);
// The CPU backend with any reflectance in the local frame: f_r(wi, wo), or
// the shading value when `cosineIncluded` (a measured table: brdf-render
// --measured).
using ShadeFunction = std::function<Vec3d(const Vec3d &wi, const Vec3d &wo)>;
Status renderShadedWithCpu(const ShadeFunction &shade, bool cosineIncluded, const Mesh &mesh, const RenderSettings &s,
                           LinearImage &out);

// Exposure, then gamma (or sRGB), to 8-bit RGBA; uncovered pixels get the
// background.
std::vector<unsigned char> toneMap(const LinearImage &image, const RenderSettings &s);
// Writes the linear radiance as a PFM (float RGB, for tests and
// compositing); fails with an error. Atomic.
Status writePfm(const std::string &path, const LinearImage &image, const RenderSettings &s);
// Writes a PNG (stb_image_write); fails with an error. Atomic.
Status writePng(const std::string &path, unsigned width, unsigned height, const std::vector<unsigned char> &rgba);

} // namespace brdf
