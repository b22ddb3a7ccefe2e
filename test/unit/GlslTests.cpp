// The GLSL target: every example's shader pair, function and reflection,
// validated by glslang through its C++ API at -O0 and -O2.
#include "ShaderValidation.h"
#include "TestHelpers.h"
#include "brdf/PassManager.h"
#include "brdf/Target.h"
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <regex>

using namespace brdf;
using namespace brdf::test;

static std::string emit(const Function &f, EmitKind kind, ShaderStage stage, const std::string &profile = "") {
  return emitWith(f, "glsl", kind, stage, profile);
}

static std::vector<std::string> glslCorpus() {
  std::vector<std::string> files = exampleFiles();
  for (const auto &entry : std::filesystem::directory_iterator(BRDF_SOURCE_DIR "/test/Targets/GLSL/Inputs"))
    if (entry.path().extension() == ".brdf")
      files.push_back(entry.path().string());
  return files;
}

TEST_CASE("glsl: every example's shader pair is accepted by glslang and links", "[glsl][glslang]") {
  for (const std::string &path : glslCorpus()) {
    for (unsigned level : {0u, 2u}) {
      for (const char *profile : {"330", "450"}) {
        INFO(path << " -O" << level << " profile " << profile);
        Compiled c = compile(readFile(path), path);
        REQUIRE(c.function);
        PassManager pm;
        pm.addOptimizationLevel(level);
        REQUIRE(pm.run(*c.function).empty());
        std::string fragment = emit(*c.function, EmitKind::Shader, ShaderStage::Fragment, profile);
        std::string vertex = emit(*c.function, EmitKind::Shader, ShaderStage::Vertex, profile);
        ValidationResult fs = validateShader(fragment, ShaderLanguage::GLSL, ShaderKind::Fragment);
        INFO(fragment << fs.log);
        CHECK(fs.ok);
        ValidationResult vs = validateShader(vertex, ShaderLanguage::GLSL, ShaderKind::Vertex);
        INFO(vertex << vs.log);
        CHECK(vs.ok);
        ValidationResult program = validateProgram(vertex, fragment);
        INFO(program.log);
        CHECK(program.ok);
      }
    }
  }
}

TEST_CASE("glsl: --emit=function compiles inside a host shader", "[glsl][glslang]") {
  for (const std::string &path : glslCorpus()) {
    INFO(path);
    Compiled c = compile(readFile(path), path);
    REQUIRE(c.function);
    std::string function = emit(*c.function, EmitKind::Function, ShaderStage::Fragment);
    std::string host = "#version 330 core\n" + function + "out vec4 color;\nvoid main() { color = vec4(1.0); }\n";
    ValidationResult r = validateShader(host, ShaderLanguage::GLSL, ShaderKind::Fragment);
    INFO(host << r.log);
    CHECK(r.ok);
  }
}

TEST_CASE("glsl: float literals are always written as floats", "[glsl]") {
  Compiled c = compile("param k = 2\nx = 2 * dot(N, I) + 3\nmax(0, x) / 4 * k\n");
  REQUIRE(c.function);
  std::string function = emit(*c.function, EmitKind::Function, ShaderStage::Fragment);
  std::string body = std::regex_replace(function.substr(function.find("vec3 brdf_")), std::regex("//[^\n]*"), "");
  // An integer literal is a digit run not touching '.', 'e', a letter or '_'.
  std::regex integer(R"((^|[^.\w])[0-9]+([^.\w]|$))");
  CHECK(!std::regex_search(body, integer));
  CHECK(function.find("uniform float k = 2.0;") != std::string::npos);
}

TEST_CASE("glsl: the vertex shader passes the interface: the tangent frame only when taken", "[glsl]") {
  // Position and normal always (the function takes I, O, N at every -O
  // level); the tangent frame only for a function that takes it.
  Compiled lambert = compile("@cosine\ndot(N, I)\n");
  std::string vs = emit(*lambert.function, EmitKind::Shader, ShaderStage::Vertex);
  CHECK(vs.find("brdf_vNormal") != std::string::npos);
  CHECK(vs.find("brdf_vWorldPosition") != std::string::npos);
  CHECK(vs.find("brdf_Tangent") == std::string::npos);
  Compiled constant = compile("@cosine\n0.5\n");
  std::string vs2 = emit(*constant.function, EmitKind::Shader, ShaderStage::Vertex);
  CHECK(vs2.find("brdf_vNormal") != std::string::npos);
  CHECK(vs2.find("brdf_Tangent") == std::string::npos);
  Compiled ward = compile("dot(H, T) * dot(H, B)\n");
  std::string vs3 = emit(*ward.function, EmitKind::Shader, ShaderStage::Vertex);
  CHECK(vs3.find("brdf_vTangent") != std::string::npos);
  CHECK(vs3.find("brdf_vBitangent") != std::string::npos);
}

TEST_CASE("glsl: reflection lists parameters and builtins", "[glsl][reflection]") {
  Compiled c = compile("@name \"Test Material\"\nparam kd: color = rgb(0.8, 0.3, 0.2)\nparam ks = 0.5 in [0, 1]\n"
                       "param on: bool = false\nkd * dot(N, I) + ks * on * ks2\n");
  REQUIRE(c.function);
  auto j = nlohmann::json::parse(emit(*c.function, EmitKind::Reflection, ShaderStage::Fragment));
  CHECK(j["name"] == "Test Material");
  CHECK(j["function"] == "brdf_test_material");
  REQUIRE(j["parameters"].size() == 4);
  CHECK(j["parameters"][0]["type"] == "color");
  CHECK(j["parameters"][0]["default"] == nlohmann::json::array({0.8, 0.3, 0.2}));
  CHECK(j["parameters"][1]["range"] == nlohmann::json::array({0.0, 1.0}));
  CHECK(j["parameters"][2]["default"] == false);
  CHECK(j["parameters"][3]["implicit"] == true);
  CHECK(j["builtins"] == nlohmann::json::array({"I", "O", "N"})); // the function's direction arguments
}

TEST_CASE("glsl: parameters named like GLSL keywords get a legal uniform name", "[glsl]") {
  Compiled c = compile("param sample = 1\nparam gl_x = 2\nparam brdf_LightPosition = 3\nsample * gl_x * brdf_LightPosition\n");
  REQUIRE(c.function);
  std::string fs = emit(*c.function, EmitKind::Shader, ShaderStage::Fragment);
  ValidationResult r = validateShader(fs, ShaderLanguage::GLSL, ShaderKind::Fragment);
  INFO(fs << r.log);
  CHECK(r.ok);
  auto j = nlohmann::json::parse(emit(*c.function, EmitKind::Reflection, ShaderStage::Fragment));
  CHECK(j["parameters"][0]["uniform"] == "sample_");
  CHECK(j["parameters"][1]["uniform"] != "gl_x");
}
