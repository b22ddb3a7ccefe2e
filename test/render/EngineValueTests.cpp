// The Unity and Unreal targets' values, as an engine would compute them:
// the generated HLSL, called from a small pixel shader, goes through
// glslang's HLSL front end to SPIR-V, spirv-cross turns that into GLSL
// 3.30, and Mesa runs it. Each pixel evaluates the BRDF at its own
// directions, read from a float texture in world space under a random
// frame, and writes the raw value to a float target; the interpreter
// evaluates the same (float) directions in double. No picture, no tone
// curve: the numbers themselves are compared.
#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h> // before osmesa.h: the core profile's prototypes
#include <GL/osmesa.h>
#include "../unit/TestHelpers.h"
#include "ShaderValidation.h"
#include "brdf/Frontend.h"
#include "brdf/Interpreter.h"
#include "brdf/NumericCheck.h"
#include "brdf/PassManager.h"
#include "brdf/Target.h"
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

using namespace brdf;

namespace {

constexpr unsigned kSide = 48; // 2304 evaluations per program
constexpr unsigned kColumns = 5; // I, O, N, T, B per pixel

struct Sample {
  Vec3<float> world[kColumns]; // I, O, N, T, B as the shader reads them
  Vec3d wi, wo;                // the same I and O in the local frame, in double
};

double dot(const Vec3<float> &a, const Vec3<float> &b) {
  return double(a[0]) * b[0] + double(a[1]) * b[1] + double(a[2]) * b[2];
}

// Non-degenerate configurations (the bound of docs/numerics.md: θ <= 85°,
// |I + O| > 1e-3), each under its own random rotation, a quarter of them on
// the mirror direction where a highlight peaks.
std::vector<Sample> makeSamples() {
  std::mt19937 random(2026);
  std::uniform_real_distribution<double> unit(0, 1);
  auto hemisphere = [&](double maxTheta) {
    double cosTheta = 1 - unit(random) * (1 - std::cos(maxTheta)), phi = 2 * M_PI * unit(random);
    double sinTheta = std::sqrt(1 - cosTheta * cosTheta);
    return Vec3d{sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta};
  };
  std::vector<Sample> samples;
  while (samples.size() < kSide * kSide) {
    Vec3d wi = hemisphere(85 * M_PI / 180), wo = hemisphere(85 * M_PI / 180);
    if (samples.size() % 4 == 0)
      wo = {-wi[0], -wi[1], wi[2]};
    Vec3d h{wi[0] + wo[0], wi[1] + wo[1], wi[2] + wo[2]};
    if (std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]) <= 1e-3)
      continue;
    // A random rotation: the columns of an orthonormalised random matrix.
    Vec3d n = hemisphere(M_PI), a = hemisphere(M_PI);
    double an = a[0] * n[0] + a[1] * n[1] + a[2] * n[2];
    Vec3d t{a[0] - an * n[0], a[1] - an * n[1], a[2] - an * n[2]};
    double tl = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    if (tl < 0.1)
      continue;
    t = {t[0] / tl, t[1] / tl, t[2] / tl};
    Vec3d b{n[1] * t[2] - n[2] * t[1], n[2] * t[0] - n[0] * t[2], n[0] * t[1] - n[1] * t[0]};
    auto toWorld = [&](const Vec3d &v) {
      return Vec3<float>{float(v[0] * t[0] + v[1] * b[0] + v[2] * n[0]), float(v[0] * t[1] + v[1] * b[1] + v[2] * n[1]),
                         float(v[0] * t[2] + v[1] * b[2] + v[2] * n[2])};
    };
    Sample s;
    s.world[0] = toWorld(wi);
    s.world[1] = toWorld(wo);
    s.world[2] = {float(n[0]), float(n[1]), float(n[2])};
    s.world[3] = {float(t[0]), float(t[1]), float(t[2])};
    s.world[4] = {float(b[0]), float(b[1]), float(b[2])};
    // The shader sees the rounded vectors; so does the reference.
    for (int k = 0; k < 2; ++k) {
      Vec3d &local = k == 0 ? s.wi : s.wo;
      local = {dot(s.world[k], s.world[3]), dot(s.world[k], s.world[4]), dot(s.world[k], s.world[2])};
    }
    samples.push_back(s);
  }
  return samples;
}

std::string literal(const Parameter &p, const Vec3d &v) {
  if (p.kind == ParamKind::Color)
    return fmt::format("float3({:.9g}, {:.9g}, {:.9g})", v[0], v[1], v[2]);
  return fmt::format("{:.9g}", v[0]);
}

// The pixel shader an engine's material would be: the generated file,
// then a call with the directions of this pixel and the parameters as
// literals. `call` is the generated entry's name and whether it returns
// the value (Unreal) or writes an `out` argument (Unity).
// `swapFrame` passes B for T and T for B: the control that shows the
// comparison sees the frame.
std::string pixelShader(const Function &f, const std::string &generated, const std::string &call, bool returnsValue,
                        const std::vector<Vec3d> &params, bool swapFrame = false) {
  std::string arguments = !f.tangentFrame ? "I, O, N" : swapFrame ? "I, O, N, B, T" : "I, O, N, T, B";
  for (size_t i = 0; i < f.params.size(); ++i)
    arguments += ", " + literal(f.params[i], params[i]);
  std::string out = generated;
  out += "\nTexture2D<float4> brdf_directions : register(t0);\n"
         "float4 main(float4 position : SV_Position) : SV_Target {\n"
         "  int2 p = int2(position.xy);\n";
  const char *names[kColumns] = {"I", "O", "N", "T", "B"};
  for (unsigned k = 0; k < kColumns; ++k)
    out += fmt::format("  float3 {} = brdf_directions.Load(int3({} * p.x + {}, p.y, 0)).xyz;\n", names[k], kColumns, k);
  if (returnsValue)
    out += fmt::format("  float3 Out = {}({});\n", call, arguments);
  else
    out += fmt::format("  float3 Out;\n  {}({}, Out);\n", call, arguments);
  out += "  return float4(Out, 1.0);\n}\n";
  return out;
}

// SPIR-V to GLSL 3.30 through the spirv-cross program.
std::string crossCompile(const std::vector<unsigned> &spirv, std::string &error) {
  auto dir = std::filesystem::temp_directory_path();
  std::string base = (dir / fmt::format("brdf-engine-{}", ::getpid())).string();
  {
    std::ofstream out(base + ".spv", std::ios::binary);
    out.write(reinterpret_cast<const char *>(spirv.data()), std::streamsize(spirv.size() * sizeof(unsigned)));
  }
  std::string command = fmt::format("spirv-cross --version 330 --no-es '{0}.spv' --output '{0}.glsl' 2>&1", base);
  FILE *pipe = popen(command.c_str(), "r");
  std::string log;
  char chunk[256];
  while (pipe && fgets(chunk, sizeof chunk, pipe))
    log += chunk;
  int status = pipe ? pclose(pipe) : -1;
  std::ifstream in(base + ".glsl");
  std::stringstream text;
  text << in.rdbuf();
  std::filesystem::remove(base + ".spv");
  std::filesystem::remove(base + ".glsl");
  if (status != 0)
    error = "spirv-cross failed: " + log;
  return text.str();
}

struct ContextDeleter {
  void operator()(osmesa_context *c) const { OSMesaDestroyContext(c); }
};

class FloatProbe {
public:
  FloatProbe() {
    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    context_.reset(OSMesaCreateContextAttribs(attributes, nullptr));
    REQUIRE(context_);
    window_.resize(size_t(kSide) * kSide * 4);
    REQUIRE(OSMesaMakeCurrent(context_.get(), window_.data(), GL_UNSIGNED_BYTE, GLsizei(kSide), GLsizei(kSide)));
  }

  // Runs `fragment` once per pixel over the direction texture; the value
  // each pixel wrote, in pixel order.
  std::vector<float> run(const std::string &fragment, const std::vector<Sample> &samples, std::string &error) {
    const char *vertex = "#version 330 core\n"
                         "void main() {\n"
                         "  vec2 p = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);\n"
                         "  gl_Position = vec4(p, 0.0, 1.0);\n"
                         "}\n";
    GLuint program = glCreateProgram();
    for (auto [stage, text] : {std::pair{GL_VERTEX_SHADER, vertex}, std::pair{GL_FRAGMENT_SHADER, fragment.c_str()}}) {
      GLuint shader = glCreateShader(GLenum(stage));
      glShaderSource(shader, 1, &text, nullptr);
      glCompileShader(shader);
      GLint ok = 0;
      glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
      if (!ok) {
        char log[4096];
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        error = std::string("Mesa rejects the shader: ") + log;
      }
      glAttachShader(program, shader);
      glDeleteShader(shader);
    }
    glLinkProgram(program);
    GLint linked = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &linked);
    if (!linked && error.empty())
      error = "Mesa does not link the program";
    std::vector<float> texels;
    for (const Sample &s : samples)
      for (const auto &v : s.world)
        texels.insert(texels.end(), {v[0], v[1], v[2], 0.0f});
    GLuint texture = 0, target = 0, framebuffer = 0, vao = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, GLsizei(kSide * kColumns), GLsizei(kSide), 0, GL_RGBA, GL_FLOAT,
                 texels.data());
    glGenRenderbuffers(1, &target);
    glBindRenderbuffer(GL_RENDERBUFFER, target);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, GLsizei(kSide), GLsizei(kSide));
    glGenFramebuffers(1, &framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, target);
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glViewport(0, 0, GLsizei(kSide), GLsizei(kSide));
    std::vector<float> pixels(size_t(kSide) * kSide * 4, std::nanf(""));
    if (error.empty()) {
      glUseProgram(program); // the one sampler reads texture unit 0, its default
      glDrawArrays(GL_TRIANGLES, 0, 3);
      glReadPixels(0, 0, GLsizei(kSide), GLsizei(kSide), GL_RGBA, GL_FLOAT, pixels.data());
    }
    glDeleteVertexArrays(1, &vao);
    glDeleteFramebuffers(1, &framebuffer);
    glDeleteRenderbuffers(1, &target);
    glDeleteTextures(1, &texture);
    glDeleteProgram(program);
    return pixels;
  }

private:
  std::unique_ptr<osmesa_context, ContextDeleter> context_;
  std::vector<unsigned char> window_;
};

struct Measured {
  double worst = 0;  // the largest relative error over the samples
  std::string where; // the sample it was at, with both values
};

// Every pixel's value against the interpreter (double) at its sample. The
// bound is float against double where the BRDF is defined, as
// docs/numerics.md measures it (at most 3.3e-4 on the corpus), floored at
// 1e-6 of the program's peak over these samples.
Measured comparePixels(const Function &f, const std::vector<float> &pixels, const std::vector<Sample> &samples) {
  std::vector<Vec3d> params = defaultParamValues(f);
  Interpreter<double> reference(f);
  std::vector<Vec3d> expected;
  double peak = 0;
  for (const Sample &s : samples) {
    expected.push_back(reference.evaluate(s.wi, s.wo, params));
    for (double v : expected.back())
      peak = std::max(peak, std::abs(v));
  }
  Measured m;
  size_t worstAt = 0;
  for (size_t i = 0; i < samples.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      double got = pixels[i * 4 + size_t(k)], want = expected[i][size_t(k)];
      double e = std::isfinite(got) ? std::abs(got - want) / std::max(std::abs(want), 1e-6 * peak) : INFINITY;
      if (e > m.worst)
        m.worst = e, worstAt = i;
    }
  const float *got = &pixels[worstAt * 4];
  m.where = fmt::format("worst relative error {:.3g} at I = ({}), O = ({}): got {} {} {}, the interpreter {}", m.worst,
                        fmt::join(samples[worstAt].wi, ", "), fmt::join(samples[worstAt].wo, ", "), got[0], got[1],
                        got[2], fmt::join(expected[worstAt], " "));
  return m;
}

// Runs `hlsl` on Mesa (glslang → SPIR-V → spirv-cross → GLSL) and
// compares every pixel with the interpreter at its sample.
Measured measure(const Function &f, const std::string &hlsl, const std::vector<Sample> &samples, FloatProbe &probe) {
  std::vector<unsigned> spirv;
  test::ValidationResult compiled =
      test::compileToSpirv(hlsl, test::ShaderLanguage::HLSL, test::ShaderKind::Fragment, "main", spirv);
  INFO(hlsl << compiled.log);
  REQUIRE(compiled.ok);
  std::string error;
  std::string glsl = crossCompile(spirv, error);
  INFO(error);
  REQUIRE(error.empty());
  std::vector<float> pixels = probe.run(glsl, samples, error);
  INFO(glsl << error);
  REQUIRE(error.empty());
  return comparePixels(f, pixels, samples);
}

// The GLSL target's --emit=function text, called once per pixel with the
// directions of its sample, run by Mesa itself.
Measured measureGlsl(const Function &f, const Function &reference, const std::vector<Sample> &samples,
                     FloatProbe &probe) {
  TargetOptions options;
  options.emit = EmitKind::Function;
  Expected<std::string> emitted = createTarget("glsl")->emit(f, options);
  REQUIRE(emitted);
  std::smatch match;
  REQUIRE(std::regex_search(*emitted, match, std::regex(R"(vec3 (\w+)\(vec3 I, vec3 O, vec3 N)")));
  std::string shader = "#version 330 core\n" + *emitted +
                       "\nuniform sampler2D brdf_directions;\nout vec4 brdf_value;\nvoid main() {\n"
                       "  ivec2 p = ivec2(gl_FragCoord.xy);\n";
  const char *names[kColumns] = {"I", "O", "N", "T", "B"};
  for (unsigned k = 0; k < kColumns; ++k)
    shader += fmt::format("  vec3 {} = texelFetch(brdf_directions, ivec2({} * p.x + {}, p.y), 0).xyz;\n", names[k],
                          kColumns, k);
  shader += fmt::format("  brdf_value = vec4({}(I, O, N{}), 1.0);\n}}\n", match[1].str(), f.tangentFrame ? ", T, B" : "");
  std::string error;
  std::vector<float> pixels = probe.run(shader, samples, error);
  INFO(shader << error);
  REQUIRE(error.empty());
  return comparePixels(reference, pixels, samples);
}

struct Engine {
  const char *target;
  EmitKind emit;
  std::regex entry; // finds the function the engine calls
  bool returnsValue;
};

} // namespace

TEST_CASE("render: the Unity and Unreal HLSL, run through glslang, spirv-cross and Mesa, gives the interpreter's values",
          "[render][engines]") {
  // utils/install-dependencies.sh installs spirv-cross with glslang.
  if (std::system("spirv-cross --help > /dev/null 2>&1") != 0)
    FAIL("spirv-cross not found (apt-get install spirv-cross)");
  const std::vector<Engine> engines = {
      {"unity", EmitKind::Shader, std::regex(R"(void (\w+_float)\(in float3 I)"), false},
      {"unreal", EmitKind::Function, std::regex(R"(float3 (\w+)\(float3 I)"), true},
  };
  std::vector<Sample> samples = makeSamples();
  FloatProbe probe;
  double overall = 0;
  unsigned programs = 0;
  for (const Engine &engine : engines)
    for (unsigned level : {0u, 2u})
      for (const std::string &path : test::exampleFiles()) {
        SourceBuffer buffer(path, test::readFile(path));
        DiagnosticEngine diags(&buffer);
        auto f = compileSource(buffer, diags, {"x"});
        REQUIRE(f);
        PassManager pm;
        pm.addOptimizationLevel(level);
        REQUIRE(pm.run(*f).empty());
        std::string where = fmt::format("{} -O{} --target={}", path, level, engine.target);
        INFO(where);

        TargetOptions options;
        options.emit = engine.emit;
        Expected<std::string> emitted = createTarget(engine.target)->emit(*f, options);
        REQUIRE(emitted);
        std::string generated = *emitted;
        std::smatch match;
        REQUIRE(std::regex_search(generated, match, engine.entry));
        Measured m = measure(*f, pixelShader(*f, generated, match[1], engine.returnsValue, defaultParamValues(*f)), samples,
                             probe);
        INFO(m.where);
        CHECK(m.worst <= 5e-4);
        overall = std::max(overall, m.worst);
        ++programs;

        // The control: the anisotropic Ward with its frame swapped is caught.
        if (f->tangentFrame && level == 2) {
          Measured swapped = measure(
              *f, pixelShader(*f, generated, match[1], engine.returnsValue, defaultParamValues(*f), true), samples, probe);
          CHECK(swapped.worst > 1e-2);
        }
      }
  WARN(fmt::format("Unity and Unreal on Mesa: {} programs, max relative error {:.2g} over {} evaluations each",
                   programs, overall, samples.size()));
}

// brdf-check --precision=gpu against a real GPU driver, and --precise-math:
// the full Oren-Nayar model takes its angles by acos, which GPUs may compute
// 4096 ulp off (Mesa's is 2e-4 off at some arguments). The GPU simulation's
// worst case must not be below what Mesa does, and with --precise-math the
// shader must be within 1e-4 of the interpreter (the reference is the
// program without precise-math: the expansion is held to the formula).
TEST_CASE("render: GPU builtins on Mesa stay within brdf-check's GPU bound; --precise-math within 1e-4",
          "[render][precision]") {
  const std::string path = BRDF_SOURCE_DIR "/test/render/Inputs/oren-nayar-full.brdf";
  auto load = [&](bool precise) {
    SourceBuffer buffer(path, test::readFile(path));
    DiagnosticEngine diags(&buffer);
    FrontendOptions frontend;
    frontend.defaultName = "oren-nayar-full";
    auto f = compileSource(buffer, diags, frontend);
    REQUIRE(f);
    PassManager pm;
    pm.addOptimizationLevel(2);
    if (precise)
      REQUIRE(pm.addPipeline("precise-math,cse,dce"));
    REQUIRE(pm.run(*f).empty());
    return f;
  };
  std::unique_ptr<Function> plain = load(false), precise = load(true);
  std::vector<Sample> samples = makeSamples();
  FloatProbe probe;
  Measured mesa = measureGlsl(*plain, *plain, samples, probe);
  Measured mesaPrecise = measureGlsl(*precise, *plain, samples, probe);

  CheckOptions options;
  options.halfPrecision = false;
  options.gpuPrecision = true;
  options.albedoSamples = 16;
  CheckReport bound = runNumericCheck(*plain, defaultParamValues(*plain), options);
  CheckReport boundPrecise = runNumericCheck(*precise, defaultParamValues(*precise), options);
  INFO("Mesa: " << mesa.where << "; with --precise-math: " << mesaPrecise.where << "; brdf-check's GPU worst case "
                << bound.gpu.maxRelative << ", with --precise-math " << boundPrecise.gpu.maxRelative);
  CHECK(bound.gpuCoarseBuiltins);
  CHECK_FALSE(boundPrecise.gpuCoarseBuiltins);
  CHECK(mesa.worst <= bound.gpu.maxRelative);
  CHECK(mesaPrecise.worst <= boundPrecise.gpu.maxRelative);
  CHECK(mesaPrecise.worst <= 1e-4);
  WARN(fmt::format("full Oren-Nayar on Mesa: {:.3g} ({:.3g} with --precise-math); brdf-check --precision=gpu's "
                   "worst case {:.3g} ({:.3g})",
                   mesa.worst, mesaPrecise.worst, bound.gpu.maxRelative, boundPrecise.gpu.maxRelative));
}
