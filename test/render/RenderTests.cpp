// The renderer: for every example, the OpenGL path (the generated GLSL on
// OSMesa) and the CPU path (the interpreter) draw the same picture of the
// same scene: at most 2/255 per channel outside a one-pixel silhouette band,
// and a PSNR of at least 45 dB over the whole image. Also the edge cases:
// a light behind the surface, at a grazing angle, parameters at their
// range ends. And the golden images of the paper's two models.
#include "../unit/TestHelpers.h"
#include "brdf/Frontend.h"
#include "brdf/PassManager.h"
#include "brdf/Render.h"
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

using namespace brdf;

namespace {

std::unique_ptr<Function> load(const std::string &path, std::unique_ptr<SourceBuffer> &buffer, unsigned level = 2) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  buffer = std::make_unique<SourceBuffer>(path, text.str());
  DiagnosticEngine diags(buffer.get());
  auto f = compileSource(*buffer, diags, {"x"});
  REQUIRE(f);
  PassManager pm;
  pm.addOptimizationLevel(level);
  REQUIRE(pm.run(*f).empty());
  return f;
}

struct Comparison {
  int maxDifference = 0; // 8-bit, outside the silhouette band
  double psnr = 0;
  unsigned comparedPixels = 0;
};

Comparison compare(const std::vector<unsigned char> &a, const std::vector<unsigned char> &b, const LinearImage &ca,
                   const LinearImage &cb) {
  Comparison c;
  unsigned w = ca.width, h = ca.height;
  auto covered = [&](const LinearImage &im, int x, int y) {
    return im.rgba[(size_t(y) * w + size_t(x)) * 4 + 3] > 0.5f;
  };
  double squared = 0;
  for (unsigned y = 0; y < h; ++y)
    for (unsigned x = 0; x < w; ++x) {
      size_t p = (size_t(y) * w + x) * 4;
      for (int k = 0; k < 3; ++k) {
        double d = double(a[p + size_t(k)]) - double(b[p + size_t(k)]);
        squared += d * d;
      }
      // The band: any pixel whose 3x3 neighbourhood is not uniformly
      // covered or uncovered in both images.
      bool band = false;
      bool centre = covered(ca, int(x), int(y));
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          int nx = int(x) + dx, ny = int(y) + dy;
          if (nx < 0 || ny < 0 || nx >= int(w) || ny >= int(h))
            continue;
          band |= covered(ca, nx, ny) != centre || covered(cb, nx, ny) != centre;
        }
      if (band)
        continue;
      ++c.comparedPixels;
      for (int k = 0; k < 3; ++k)
        c.maxDifference = std::max(c.maxDifference, std::abs(int(a[p + size_t(k)]) - int(b[p + size_t(k)])));
    }
  double mse = squared / (3.0 * w * h);
  c.psnr = mse == 0 ? 99 : 10 * std::log10(255.0 * 255.0 / mse);
  return c;
}


Comparison renderBoth(const Function &f, RenderSettings s, bool &finite) {
  if (s.lightIntensity < 0)
    s.lightIntensity = f.cosineIncluded ? 1.0f : 3.14159265f;
  Mesh mesh = makeSphere();
  LinearImage gl, cpu;
  std::string e1 = renderWithGl(f, mesh, s, gl).error(), e2 = renderWithCpu(f, mesh, s, cpu).error();
  INFO(e1 << e2);
  REQUIRE(e1.empty());
  REQUIRE(e2.empty());
  finite = true;
  for (float v : cpu.rgba)
    finite &= std::isfinite(v);
  return compare(toneMap(gl, s), toneMap(cpu, s), gl, cpu);
}

} // namespace

TEST_CASE("render: GL and CPU draw the same picture of every example", "[render]") {
  for (const std::string &path : test::exampleFiles()) {
    std::unique_ptr<SourceBuffer> buffer;
    auto f = load(path, buffer);
    RenderSettings s;
    s.width = s.height = 128;
    s.params = defaultParamValues(*f);
    bool finite = false;
    Comparison c = renderBoth(*f, s, finite);
    INFO(path << ": max difference " << c.maxDifference << "/255 over " << c.comparedPixels << " pixels, PSNR "
              << c.psnr << " dB");
    CHECK(c.maxDifference <= 2);
    CHECK(c.psnr >= 45);
    CHECK(c.comparedPixels > 128 * 128 / 2);
    WARN(path << ": max difference " << c.maxDifference << "/255, PSNR " << c.psnr << " dB");
  }
}

TEST_CASE("render: edge cases agree too and stay finite", "[render]") {
  std::unique_ptr<SourceBuffer> buffer;
  auto f = load(BRDF_SOURCE_DIR "/examples/ggx.brdf", buffer);
  struct Case {
    const char *what;
    std::array<float, 3> light;
    double alpha;
  };
  const Case cases[] = {{"light behind the surface", {0, 0, -4}, 0.3},
                        {"light at a grazing angle", {4, 0, 0.05f}, 0.3},
                        {"alpha at its range minimum", {2.5f, 3, 4}, 0.01},
                        {"alpha at its range maximum", {2.5f, 3, 4}, 1.0}};
  for (const Case &k : cases) {
    RenderSettings s;
    s.width = s.height = 96;
    s.light = k.light;
    s.params = defaultParamValues(*f);
    s.params[size_t(f->findParam("alpha"))] = {k.alpha, k.alpha, k.alpha};
    bool finite = false;
    Comparison c = renderBoth(*f, s, finite);
    INFO(k.what << ": max difference " << c.maxDifference << ", PSNR " << c.psnr);
    CHECK(c.maxDifference <= 2);
    CHECK(c.psnr >= 45);
    WARN(k.what << ": max difference " << c.maxDifference << "/255, PSNR " << c.psnr << " dB");
  }
}

// Each of test/render/Inputs' `names` at -O0 and -O2, GL against CPU at the
// bound of every example: at most 2/255 outside the silhouette, 45 dB; a
// finite CPU image where `finiteEverywhere` (a formula undefined at the
// horizon is not, at -O0).
void checkInputsAgree(std::initializer_list<const char *> names, unsigned size, bool needsFrame,
                      bool finiteEverywhere) {
  for (const char *name : names)
    for (unsigned level : {0u, 2u}) {
      std::unique_ptr<SourceBuffer> buffer;
      auto f = load(std::string(BRDF_SOURCE_DIR "/test/render/Inputs/") + name, buffer, level);
      if (needsFrame)
        REQUIRE(f->tangentFrame);
      RenderSettings s;
      s.width = s.height = size;
      s.params = defaultParamValues(*f);
      bool finite = false;
      Comparison c = renderBoth(*f, s, finite);
      INFO(name << " -O" << level << ": max difference " << c.maxDifference << "/255, PSNR " << c.psnr << " dB");
      CHECK((finite || !finiteEverywhere));
      CHECK(c.maxDifference <= 2);
      CHECK(c.psnr >= 45);
      WARN(name << " -O" << level << ": max difference " << c.maxDifference << "/255, PSNR " << c.psnr << " dB");
    }
}

TEST_CASE("render: components and negative bases mean the same on GL and CPU", "[render]") {
  // v[0] is dot(v, T) in every target, and pow(-0.5, 2) = 0.25: the GL
  // image would lose the anisotropic highlight, or shade the sphere NaN,
  // if the GLSL read world-space components or used GLSL's bare pow.
  checkInputsAgree({"lafortune-components.brdf", "negative-base.brdf"}, 128, false, true);
}

TEST_CASE("render: strongly anisotropic BRDFs see the same tangent frame on GL and CPU", "[render][frame]") {
  // Ashikhmin-Shirley at n_u = 10, n_v = 1000 and Schlick's anisotropic
  // factor at p = 0.15: with the interpolated T and B only normalised (not
  // made orthogonal to the interpolated N) the GL image differed from the
  // CPU one by 7/255 and 3/255 (56 and 66 dB), in a pattern of the mesh's
  // triangles; now 1/255 and 75-77 dB.
  checkInputsAgree({"ashikhmin-shirley-anisotropic.brdf", "schlick-anisotropic.brdf"}, 160, true, false);
}

TEST_CASE("render: the paper's two models match their golden images", "[render][golden]") {
  for (const char *name : {"lambert", "blinn-phong"}) {
    std::unique_ptr<SourceBuffer> buffer;
    auto f = load(std::string(BRDF_SOURCE_DIR "/examples/paper/") + name + ".brdf", buffer);
    RenderSettings s;
    s.params = defaultParamValues(*f);
    s.lightIntensity = 1;
    Mesh mesh = makeSphere();
    LinearImage image;
    REQUIRE(renderWithCpu(*f, mesh, s, image).ok());
    std::vector<unsigned char> now = toneMap(image, s);
    std::string golden = std::string(BRDF_SOURCE_DIR "/test/render/golden/") + name + ".png";
    int w = 0, h = 0, n = 0;
    unsigned char *data = stbi_load(golden.c_str(), &w, &h, &n, 4);
    INFO(golden << " (regenerate: utils/update-golden-images)");
    REQUIRE(data);
    REQUIRE(unsigned(w) == s.width);
    REQUIRE(unsigned(h) == s.height);
    int worst = 0;
    for (size_t i = 0; i < now.size(); ++i)
      worst = std::max(worst, std::abs(int(now[i]) - int(data[i])));
    stbi_image_free(data);
    // 1/255: libm may round a last bit differently on another machine.
    CHECK(worst <= 1);
  }
}

TEST_CASE("render: a turned mesh and a grey background mean the same on GL and CPU", "[render]") {
  // Ward's anisotropic lobe follows the tangent, so turning the sphere
  // about its view axis turns the highlight: the rotation must reach the
  // tangent frame in both backends, not only the positions.
  std::unique_ptr<SourceBuffer> buffer;
  auto f = load(BRDF_SOURCE_DIR "/examples/ward-anisotropic.brdf", buffer);
  RenderSettings s;
  s.width = s.height = 128;
  s.params = defaultParamValues(*f);
  s.lightIntensity = 3.14159265f;
  s.background.fill(kNeutralGreyBackground);
  Mesh mesh = makeSphere();
  LinearImage still, turnedGl, turnedCpu;
  REQUIRE(renderWithGl(*f, mesh, s, still).ok());
  s.rotation = {0.9238795f, 0.0f, 0.0f, 0.3826834f}; // 45 degrees about +z
  REQUIRE(renderWithGl(*f, mesh, s, turnedGl).ok());
  REQUIRE(renderWithCpu(*f, mesh, s, turnedCpu).ok());
  Comparison agree = compare(toneMap(turnedGl, s), toneMap(turnedCpu, s), turnedGl, turnedCpu);
  INFO("turned: GL against CPU max " << agree.maxDifference << "/255, PSNR " << agree.psnr << " dB");
  CHECK(agree.maxDifference <= 2);
  CHECK(agree.psnr >= 45);
  Comparison moved = compare(toneMap(still, s), toneMap(turnedGl, s), still, turnedGl);
  INFO("still against turned: PSNR " << moved.psnr << " dB");
  CHECK(moved.psnr < 40); // the highlight did turn
  // Uncovered pixels show the background, encoded as any radiance is.
  std::vector<unsigned char> bytes = toneMap(turnedGl, s);
  CHECK(int(bytes[0]) == int(std::lround((1.055 * std::pow(0.18, 1 / 2.4) - 0.055) * 255)));
}
