// --params=ubo on Mesa: the GLSL target's std140 uniform block, filled only
// from the reflection's offsets (no glGetUniformIndices, no GL reflection),
// draws what the interpreter computes at those values. A wrong offset reads
// another parameter's bytes or std140 padding, and the picture changes.
#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h> // before osmesa.h: the core profile's prototypes
#include <GL/osmesa.h>
#include "brdf/Frontend.h"
#include "brdf/GlScene.h"
#include "brdf/PassManager.h"
#include "brdf/Render.h"
#include "brdf/Target.h"
#include <catch2/catch.hpp>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

using namespace brdf;

namespace {

std::string emitUbo(const Function &f, EmitKind kind, ShaderStage stage) {
  TargetOptions options;
  options.emit = kind;
  options.stage = stage;
  options.parameters = ParameterPassing::UniformBlock;
  Expected<std::string> text = createTarget("glsl")->emit(f, options);
  INFO(text.error());
  REQUIRE(text);
  return *text;
}

// The largest 8-bit difference over pixels that both images cover with
// their whole 3x3 neighbourhood (the rasterisers may differ on an edge).
int interiorDifference(const LinearImage &a, const LinearImage &b, const RenderSettings &s, unsigned &compared) {
  std::vector<unsigned char> ta = toneMap(a, s), tb = toneMap(b, s);
  auto inside = [&](unsigned x, unsigned y) {
    for (unsigned v = y - 1; v <= y + 1; ++v)
      for (unsigned u = x - 1; u <= x + 1; ++u) {
        size_t p = (size_t(v) * s.width + u) * 4 + 3;
        if (a.rgba[p] < 0.5f || b.rgba[p] < 0.5f)
          return false;
      }
    return true;
  };
  int worst = 0;
  compared = 0;
  for (unsigned y = 1; y + 1 < s.height; ++y)
    for (unsigned x = 1; x + 1 < s.width; ++x) {
      if (!inside(x, y))
        continue;
      ++compared;
      for (size_t k = 0; k < 3; ++k) {
        size_t p = (size_t(y) * s.width + x) * 4 + k;
        worst = std::max(worst, std::abs(int(ta[p]) - int(tb[p])));
      }
    }
  return worst;
}

struct ContextDeleter {
  void operator()(osmesa_context *c) const { OSMesaDestroyContext(c); }
};

} // namespace

TEST_CASE("render: a --params=ubo shader reads the values written at the reflection's offsets", "[render][ubo]") {
  std::ifstream in(BRDF_SOURCE_DIR "/test/render/Inputs/mixed-parameters.brdf");
  std::stringstream text;
  text << in.rdbuf();
  SourceBuffer buffer("mixed-parameters.brdf", text.str());
  DiagnosticEngine diags(&buffer);
  auto f = compileSource(buffer, diags, FrontendOptions{.defaultName = "x"});
  REQUIRE(f);
  PassManager pm;
  pm.addOptimizationLevel(2);
  REQUIRE(pm.run(*f).empty());

  // Distinct values, none a default: each bool flipped, each colour new.
  std::vector<Vec3d> values = {{0.7, 0.7, 0.7}, {0.2, 0.6, 0.9}, {0, 0, 0},       {0.6, 0.6, 0.6},
                               {0.9, 0.5, 0.1}, {40, 40, 40},    {1, 1, 1},       {0.5, 0.8, 1.2}};
  REQUIRE(values.size() == f->params.size());

  // The bytes of the buffer as a reflection's offsets place the values.
  auto fill = [&](const nlohmann::json &reflection) {
    unsigned size = reflection["parameter_buffer"]["size"];
    std::vector<unsigned char> bytes(size, 0xFF); // NaN in every gap: padding read by mistake shows
    for (size_t i = 0; i < f->params.size(); ++i) {
      const auto &p = reflection["parameters"][i];
      unsigned offset = p["offset"];
      unsigned count = p["type"] == "color" ? 3 : 1;
      REQUIRE(offset + 4 * count <= size);
      for (unsigned k = 0; k < count; ++k) {
        float v = float(values[i][k]);
        std::memcpy(&bytes[offset + 4 * k], &v, 4);
      }
    }
    return bytes;
  };
  auto reflection = nlohmann::json::parse(emitUbo(*f, EmitKind::Reflection, ShaderStage::Fragment));
  REQUIRE(reflection["parameter_buffer"]["layout"] == "std140");
  std::vector<unsigned char> bytes = fill(reflection);
  // The control: the same values where HLSL's packing puts them.
  TargetOptions hlslOptions;
  hlslOptions.emit = EmitKind::Reflection;
  Expected<std::string> hlslReflection = createTarget("hlsl")->emit(*f, hlslOptions);
  REQUIRE(hlslReflection);
  std::vector<unsigned char> hlslBytes = fill(nlohmann::json::parse(*hlslReflection));
  hlslBytes.resize(bytes.size(), 0);

  RenderSettings s;
  s.width = s.height = 96;
  s.lightIntensity = 3.14159265f;
  s.params = values;
  Mesh mesh = makeSphere();
  LinearImage cpu;
  REQUIRE(renderWithCpu(*f, mesh, s, cpu).ok());

  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  std::unique_ptr<osmesa_context, ContextDeleter> context(OSMesaCreateContextAttribs(attributes, nullptr));
  REQUIRE(context);
  std::vector<unsigned char> window(size_t(s.width) * s.height * 4);
  REQUIRE(OSMesaMakeCurrent(context.get(), window.data(), GL_UNSIGNED_BYTE, GLsizei(s.width), GLsizei(s.height)));
  LinearImage gl, control;
  {
    GlslProgramSources sources; // no loose uniforms: the parameters come only from the buffer
    sources.vertex = emitUbo(*f, EmitKind::Shader, ShaderStage::Vertex);
    sources.fragment = emitUbo(*f, EmitKind::Shader, ShaderStage::Fragment);
    REQUIRE(sources.fragment.find("layout(std140) uniform BrdfParameters {") != std::string::npos);
    GlScene scene;
    std::string error = scene.setProgram(sources).error();
    INFO(sources.fragment << error);
    REQUIRE(error.empty());
    scene.setMesh(mesh);
    // A block's binding point is 0 unless the program says otherwise.
    GLuint ubo = 0;
    glGenBuffers(1, &ubo);
    glBindBufferBase(GL_UNIFORM_BUFFER, 0, ubo);
    for (auto [data, image] : {std::pair{&bytes, &gl}, std::pair{&hlslBytes, &control}}) {
      glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(data->size()), data->data(), GL_STATIC_DRAW);
      error = scene.render(s, *image).error();
      INFO(error);
      REQUIRE(error.empty());
    }
    glDeleteBuffers(1, &ubo);
  }

  unsigned compared = 0;
  int worst = interiorDifference(gl, cpu, s, compared);
  INFO("max difference " << worst << "/255 over " << compared << " pixels");
  CHECK(compared > 96 * 96 / 3);
  CHECK(worst <= 2);
  WARN("--params=ubo on Mesa: max difference " << worst << "/255 over " << compared << " pixels");

  // And the picture depends on where the values lie: the interpreter at
  // the defaults differs, and so does the buffer packed by HLSL's rules.
  RenderSettings defaults = s;
  defaults.params = defaultParamValues(*f);
  LinearImage atDefaults;
  REQUIRE(renderWithCpu(*f, mesh, defaults, atDefaults).ok());
  CHECK(interiorDifference(gl, atDefaults, s, compared) > 20);
  int misplaced = interiorDifference(control, cpu, s, compared);
  CHECK(misplaced > 20);
  WARN("the same values at HLSL's offsets: max difference " << misplaced << "/255");
}
