// Every target on every example at every -O level: the output is accepted
// by its reference front end (glslang for GLSL and HLSL, then spirv-val on
// the SPIR-V), the reflection agrees across targets, and the output is
// deterministic. The C++ target's numbers are checked in CppAgreementTests.
#include "OperationTable.h"
#include "ShaderValidation.h"
#include "TestHelpers.h"
#include "brdf/PassManager.h"
#include "brdf/Target.h"
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <regex>

using namespace brdf;
using namespace brdf::test;

namespace {

std::vector<std::string> corpus() {
  std::vector<std::string> files = exampleFiles();
  files.push_back(BRDF_SOURCE_DIR "/test/Targets/GLSL/Inputs/every-operation.brdf");
  return files;
}

std::unique_ptr<Function> compiled(const std::string &path, unsigned level) {
  Compiled c = compile(readFile(path), path);
  REQUIRE(c.function);
  c.function->sourceFile = std::filesystem::path(path).filename().string();
  PassManager pm;
  pm.addOptimizationLevel(level);
  REQUIRE(pm.run(*c.function).empty());
  return std::move(c.function);
}

// The shader section of a BRDF Explorer file inside a GLSL host that
// declares what BRDF Explorer declares: its uniforms and the parameters.
std::string explorerHost(const std::string &file) {
  std::string shader = file.substr(file.find("::begin shader") + 14);
  shader = shader.substr(0, shader.find("::end shader"));
  std::string host = "#version 330 core\nuniform vec3 incidentVector;\nuniform float incidentTheta;\n"
                     "uniform float incidentPhi;\nuniform float brightness;\nuniform float gamma;\n"
                     "uniform float exposure;\nuniform bool useNDotL;\n";
  std::smatch m;
  std::string parameters = file.substr(0, file.find("::end parameters"));
  std::regex line(R"((float|color|bool) (\w+) )");
  for (auto it = std::sregex_iterator(parameters.begin(), parameters.end(), line); it != std::sregex_iterator(); ++it)
    host += std::string("uniform ") + ((*it)[1] == "color" ? "vec3 " : (*it)[1] == "bool" ? "bool " : "float ") +
            (*it)[2].str() + ";\n";
  return host + shader +
         "out vec4 color;\nvoid main() { color = vec4(BRDF(vec3(0.0, 0.0, 1.0), normalize(vec3(1.0, 0.0, 1.0)), "
         "vec3(0.0, 0.0, 1.0), vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0)), 1.0); }\n";
}

} // namespace

TEST_CASE("targets: every call-like operation has a spelling in every target", "[targets]") {
  for (unsigned i = 0; i <= unsigned(Opcode::Fresnel); ++i) {
    Opcode op = Opcode(i);
    INFO(opcodeName(op));
    if (isStructuralOpcode(op))
      continue;
    for (TargetSyntax syntax : {TargetSyntax::GLSL, TargetSyntax::HLSL, TargetSyntax::CPP})
      CHECK(!operationForm(op, syntax).empty());
  }
}

TEST_CASE("targets: the four targets are registered", "[targets]") {
  for (const char *name : {"glsl", "hlsl", "cpp", "brdf-explorer"})
    CHECK(createTarget(name));
}

TEST_CASE("glsl: every profile and stage, through glslang and spirv-val", "[targets][glsl][spirv]") {
  for (const std::string &path : corpus())
    for (unsigned level = 0; level <= 3; ++level) {
      auto f = compiled(path, level);
      for (const char *profile : {"330", "450", "es300"}) {
        INFO(path << " -O" << level << " --profile=" << profile);
        std::string fs = emitWith(*f, "glsl", EmitKind::Shader, ShaderStage::Fragment, profile);
        std::string vs = emitWith(*f, "glsl", EmitKind::Shader, ShaderStage::Vertex, profile);
        ValidationResult a = validateShader(fs, ShaderLanguage::GLSL, ShaderKind::Fragment);
        ValidationResult b = validateShader(vs, ShaderLanguage::GLSL, ShaderKind::Vertex);
        INFO(fs << a.log << vs << b.log);
        CHECK(a.ok);
        CHECK(b.ok);
        if (std::string(profile) != "es300") { // SPIR-V for OpenGL is desktop GLSL
          ValidationResult sa = validateSpirv(fs, ShaderLanguage::GLSL, ShaderKind::Fragment);
          ValidationResult sb = validateSpirv(vs, ShaderLanguage::GLSL, ShaderKind::Vertex);
          INFO(sa.log << sb.log);
          CHECK(sa.ok);
          CHECK(sb.ok);
        }
      }
    }
}

TEST_CASE("hlsl: pixel and vertex shaders through glslang's HLSL front end and spirv-val", "[targets][hlsl][spirv]") {
  for (const std::string &path : corpus())
    for (unsigned level = 0; level <= 3; ++level) {
      INFO(path << " -O" << level);
      auto f = compiled(path, level);
      std::string ps = emitWith(*f, "hlsl", EmitKind::Shader, ShaderStage::Fragment);
      std::string vs = emitWith(*f, "hlsl", EmitKind::Shader, ShaderStage::Vertex);
      for (auto [text, kind] : {std::pair{ps, ShaderKind::Fragment}, std::pair{vs, ShaderKind::Vertex}}) {
        ValidationResult r = validateShader(text, ShaderLanguage::HLSL, kind);
        ValidationResult s = validateSpirv(text, ShaderLanguage::HLSL, kind);
        INFO(text << r.log << s.log);
        CHECK(r.ok);
        CHECK(s.ok);
      }
      std::string function = emitWith(*f, "hlsl", EmitKind::Function, ShaderStage::Fragment);
      std::string host = function + "float4 main() : SV_Target { return float4(1.0, 1.0, 1.0, 1.0); }\n";
      ValidationResult h = validateShader(host, ShaderLanguage::HLSL, ShaderKind::Fragment);
      INFO(host << h.log);
      CHECK(h.ok);
    }
}

TEST_CASE("brdf-explorer: the shader section is GLSL with no '#' line", "[targets][explorer]") {
  for (const std::string &path : corpus())
    for (unsigned level : {0u, 2u}) {
      INFO(path << " -O" << level);
      auto f = compiled(path, level);
      std::string file = emitWith(*f, "brdf-explorer", EmitKind::Shader, ShaderStage::Fragment);
      CHECK(file.rfind("analytic\n", 0) == 0);
      std::string shader = file.substr(file.find("::begin shader"));
      CHECK(!std::regex_search(shader, std::regex(R"((^|\n)[ \t]*#)")));
      CHECK(shader.find("vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)") != std::string::npos);
      std::string host = explorerHost(file);
      ValidationResult r = validateShader(host, ShaderLanguage::GLSL, ShaderKind::Fragment);
      INFO(host << r.log);
      CHECK(r.ok);
    }
}

// BRDF Explorer declares a `bool` parameter as `uniform bool` (its
// loader's `bool NAME DEFAULT`, a checkbox): the shader must read it as a
// number, or GLSL rejects `on * x`.
TEST_CASE("brdf-explorer: a bool parameter is a bool uniform the shader reads as a number", "[targets][explorer]") {
  Compiled c = compile("param on: bool = true\nparam off: bool = false\non * dot(N, I) + (off ? 1 : 0.5) * dot(N, O)\n");
  REQUIRE(c.function);
  std::string file = emitWith(*c.function, "brdf-explorer", EmitKind::Shader, ShaderStage::Fragment);
  CHECK(file.find("bool on 1\n") != std::string::npos);
  CHECK(file.find("bool off 0\n") != std::string::npos);
  std::string host = explorerHost(file);
  CHECK(host.find("uniform bool on;") != std::string::npos);
  ValidationResult r = validateShader(host, ShaderLanguage::GLSL, ShaderKind::Fragment);
  INFO(host << r.log);
  CHECK(r.ok);
}

TEST_CASE("targets: reflection has the same content in every target", "[targets][reflection]") {
  for (const std::string &path : corpus()) {
    INFO(path);
    auto f = compiled(path, 2);
    nlohmann::json reference;
    for (const char *target : {"glsl", "hlsl", "cpp", "brdf-explorer"}) {
      auto j = nlohmann::json::parse(emitWith(*f, target, EmitKind::Reflection, ShaderStage::Fragment));
      CHECK(j["target"] == target);
      for (auto &p : j["parameters"])
        p.erase("uniform"); // each target's own name for it
      nlohmann::json content = {{"name", j["name"]}, {"parameters", j["parameters"]}, {"builtins", j["builtins"]},
                                {"cosine_included", j["cosine_included"]}};
      if (reference.is_null())
        reference = content;
      CHECK(content == reference);
    }
  }
}

TEST_CASE("targets: the same input gives byte-identical output", "[targets]") {
  for (const std::string &path : corpus())
    for (const char *target : {"glsl", "hlsl", "cpp", "brdf-explorer"}) {
      INFO(path << " " << target);
      std::string a = emitWith(*compiled(path, 2), target, EmitKind::Shader, ShaderStage::Fragment);
      std::string b = emitWith(*compiled(path, 2), target, EmitKind::Shader, ShaderStage::Fragment);
      CHECK(a == b);
    }
}

TEST_CASE("validators: reject what is wrong", "[targets][spirv]") {
  std::string badGlsl = "#version 330 core\nout vec4 c;\nvoid main() { c = vec3(1.0); }\n";
  CHECK(!validateShader(badGlsl, ShaderLanguage::GLSL, ShaderKind::Fragment).ok);
  CHECK(!validateSpirv(badGlsl, ShaderLanguage::GLSL, ShaderKind::Fragment).ok);
  std::string badHlsl = "float4 main() : SV_Target { return lerp(1.0); }\n";
  CHECK(!validateShader(badHlsl, ShaderLanguage::HLSL, ShaderKind::Fragment).ok);
  CHECK(!validateSpirv(badHlsl, ShaderLanguage::HLSL, ShaderKind::Fragment).ok);
  std::string goodGlsl = "#version 330 core\nuniform float k = 2.0;\nout vec4 c;\nvoid main() { c = vec4(k); }\n";
  ValidationResult ok = validateSpirv(goodGlsl, ShaderLanguage::GLSL, ShaderKind::Fragment);
  INFO(ok.log);
  CHECK(ok.ok);
}
