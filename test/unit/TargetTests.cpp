// Every target on every example at every -O level: the output is accepted
// by its reference front end (glslang for GLSL and HLSL, then spirv-val on
// the SPIR-V), the reflection agrees across targets, and the output is
// deterministic. The C++ target's numbers are checked in CppAgreementTests.
#include "CppOperations.h"
#include "GlslEmitter.h"
#include "HlslEmitter.h"
#include "OperationTable.h"
#include "WgslEmitter.h"
#include "ParameterLayout.h"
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

TEST_CASE("targets: every opcode is structural or has a spelling in every target's table", "[targets]") {
  // Every registered target, through the registry: a target added later is
  // checked without a line here.
  REQUIRE(registeredTargets().size() >= 8);
  for (const TargetInfo &info : registeredTargets()) {
    INFO(info.name);
    std::unique_ptr<Target> target = info.create();
    const OperationTable &table = target->operations();
    for (unsigned i = 0; i < kOpcodeCount; ++i) {
      Opcode op = Opcode(i);
      INFO(opcodeName(op));
      // A composite may be spelled, or reach the target as its expansion
      // (Target::emit); any other opcode is exactly one of the two: a
      // structural opcode spelled as a call too would have two meanings in
      // one printer.
      if (opcodeLowering(op) == OpcodeLowering::Expand)
        CHECK(!isStructuralOpcode(op));
      else
        CHECK(isStructuralOpcode(op) == table.form(op).empty());
    }
  }
}

TEST_CASE("targets: the targets are registered", "[targets]") {
  for (const char *name : {"glsl", "hlsl", "cpp", "brdf-explorer", "unity", "unreal", "wgsl"})
    CHECK(createTarget(name));
}

// A target says which kinds it writes (Target::supports): emit() writes
// each of those for every example and refuses the others with an error,
// so a new target that leaves a kind out changes no test.
TEST_CASE("targets: each target emits the kinds it supports and refuses the others", "[targets]") {
  for (const std::string &path : corpus()) {
    auto f = compiled(path, 2);
    for (const TargetInfo &info : registeredTargets()) {
      auto target = info.create();
      unsigned supported = 0;
      for (EmitKind kind : {EmitKind::Shader, EmitKind::Function, EmitKind::Reflection, EmitKind::Material}) {
        TargetOptions options;
        options.emit = kind;
        Expected<std::string> text = target->emit(*f, options);
        INFO(path << " --target=" << info.name << " kind " << int(kind) << ": " << (text ? "" : text.error()));
        CHECK(bool(text) == target->supports(kind));
        if (text)
          CHECK(!text->empty());
        else
          CHECK(!text.error().empty());
        supported += target->supports(kind);
      }
      CHECK(supported > 0);
    }
  }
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

// A name the shading language reserves moves aside (`auto` becomes
// `auto_`): every identifier that glslang rejects as a uniform or a local,
// as a parameter's and as a local value's name (the fuzzer found `auto`
// and `bool2` reaching the HLSL constant buffer as they were).
TEST_CASE("targets: a name glslang reserves is renamed in GLSL and HLSL", "[targets][glsl][hlsl]") {
  std::istringstream list(readFile(BRDF_SOURCE_DIR "/test/unit/Inputs/shader-reserved-words.txt"));
  unsigned words = 0;
  for (std::string word; std::getline(list, word);) {
    if (word.empty() || word[0] == '#')
      continue;
    ++words;
    for (const std::string &source : {"param " + word + " = 0.5 in [0, 1]\n" + word + " * N.I\n",
                                      word + " = N.I * 0.5\n" + word + " * " + word + " + N.O\n"}) {
      Compiled c = compile(source);
      INFO(source << c.messages);
      REQUIRE(c.function);
      for (const char *profile : {"450", "es300"}) {
        std::string fs = emitWith(*c.function, "glsl", EmitKind::Shader, ShaderStage::Fragment, profile);
        ValidationResult r = validateShader(fs, ShaderLanguage::GLSL, ShaderKind::Fragment);
        INFO(fs << r.log);
        CHECK(r.ok);
      }
      std::string ps = emitWith(*c.function, "hlsl", EmitKind::Shader, ShaderStage::Fragment);
      ValidationResult r = validateShader(ps, ShaderLanguage::HLSL, ShaderKind::Fragment);
      INFO(ps << r.log);
      CHECK(r.ok);
    }
  }
  CHECK(words > 400);
}

// The reserved type families are matched by hand (std::regex took half a
// millisecond to compile at every start): the same names as the patterns,
// over every combination of the families' own pieces and near misses.
TEST_CASE("targets: the reserved type families match what their patterns match", "[targets][glsl][hlsl]") {
  const std::regex glsl("(|[biudfh]|[iu](8|16|32|64)|f(16|32|64))vec[2-4]|(|d|f(16|32|64))mat[2-4](x[2-4])?|"
                        "[iu]?(sampler|image|texture)[0-9A-Z].*");
  const std::regex hlsl("(bool|int|uint|dword|half|float|double|min16float|min10float|min16int|min12int|"
                        "min16uint)[1-4](x[1-4])?|(RW|Append|Consume)?(Structured|ByteAddress)?Buffer|"
                        "(RW)?Texture[0-9A-Z].*|sampler[0-9A-Z_].*");
  const char *prefixes[] = {"", "b", "i", "u", "d", "f", "h", "i8", "i16", "i32", "i64", "u8", "u16", "u32", "u64",
                            "f16", "f32", "f64", "f8", "x", "iu", "RW", "Append", "Consume", "RWStructured",
                            "AppendByteAddress", "bool", "int", "uint", "dword", "half", "float", "double",
                            "min16float", "min10float", "min16int", "min12int", "min16uint", "min8int"};
  const char *stems[] = {"", "vec", "mat", "sampler", "image", "texture", "Buffer", "Texture", "Structured",
                         "ByteAddress", "StructuredBuffer", "Vec"};
  const char *shapes[] = {"", "1", "2", "3", "4", "5", "0", "2x3", "4x4", "4x5", "1x1", "1x4", "x2", "2x", "2D",
                          "Cube", "_x", "A", "a", "3D_", "4x4x4"};
  unsigned glslMatches = 0, hlslMatches = 0, names = 0;
  for (const char *prefix : prefixes)
    for (const char *stem : stems)
      for (const char *shape : shapes) {
        std::string name = std::string(prefix) + stem + shape;
        INFO(name);
        bool inGlsl = std::regex_match(name, glsl), inHlsl = std::regex_match(name, hlsl);
        CHECK(isGlslTypeFamilyName(name) == inGlsl);
        CHECK(isHlslTypeFamilyName(name) == inHlsl);
        glslMatches += inGlsl;
        hlslMatches += inHlsl;
        ++names;
      }
  CHECK(glslMatches > 100);
  CHECK(hlslMatches > 100);
  CHECK(names > 9000);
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
    for (const TargetInfo &info : registeredTargets()) {
      if (!info.create()->supports(EmitKind::Reflection))
        continue;
      std::string target(info.name);
      auto j = nlohmann::json::parse(emitWith(*f, target, EmitKind::Reflection, ShaderStage::Fragment));
      CHECK(j["target"] == target);
      for (auto &p : j["parameters"]) {
        p.erase("uniform"); // each target's own name for it
        p.erase("offset");  // only where the target declares a buffer (HLSL)
      }
      nlohmann::json content = {{"name", j["name"]}, {"parameters", j["parameters"]}, {"builtins", j["builtins"]},
                                {"cosine_included", j["cosine_included"]}};
      if (reference.is_null())
        reference = content;
      CHECK(content == reference);
    }
  }
}

// test/render/Inputs/mixed-parameters.brdf declares a float, a colour, a
// bool, a float, a colour, a float, a bool and a colour: std140 moves each
// colour to a 16-byte boundary, HLSL only a colour that would straddle one.
TEST_CASE("targets: std140 and HLSL packing of floats, colours and bools", "[targets][reflection]") {
  auto f = compiled(BRDF_SOURCE_DIR "/test/render/Inputs/mixed-parameters.brdf", 0);
  ParameterBufferLayout std140 = layoutParameters(*f, BufferLayout::Std140);
  CHECK(std140.offsets == std::vector<unsigned>{0, 16, 28, 32, 48, 60, 64, 80});
  CHECK(std140.size == 96);
  ParameterBufferLayout hlsl = layoutParameters(*f, BufferLayout::HlslConstantBuffer);
  CHECK(hlsl.offsets == std::vector<unsigned>{0, 4, 16, 20, 32, 44, 48, 52});
  CHECK(hlsl.size == 64);
}

// WGSL's uniform layout places these members as std140 does; its struct
// size rounds up to the largest member alignment: 16 with a colour, 4
// with floats only (std140 always rounds to 16). Chromium's WebGPU checks
// the sizes of every example (ctest wgsl-browser-compile).
TEST_CASE("targets: WGSL's uniform layout", "[targets][reflection][wgsl]") {
  auto f = compiled(BRDF_SOURCE_DIR "/test/render/Inputs/mixed-parameters.brdf", 0);
  ParameterBufferLayout wgsl = layoutParameters(*f, BufferLayout::WgslUniform);
  CHECK(wgsl.offsets == std::vector<unsigned>{0, 16, 28, 32, 48, 60, 64, 80});
  CHECK(wgsl.size == 96);
  auto floats = compiled(BRDF_SOURCE_DIR "/test/Targets/WGSL/Inputs/floats.brdf", 0);
  ParameterBufferLayout three = layoutParameters(*floats, BufferLayout::WgslUniform);
  CHECK(three.offsets == std::vector<unsigned>{0, 4, 8});
  CHECK(three.size == 12);
  CHECK(layoutParameters(*floats, BufferLayout::Std140).size == 16);
}

// The reflection's offsets against glslang's layout of the shader we emit:
// HLSL's constant buffer as glslang's HLSL front end decorates it in
// SPIR-V (the parameters as members, and as one struct), and GLSL's
// --params=ubo block (std140) as glslang's reflection reports it, in every
// profile.
TEST_CASE("targets: the reflection's buffer offsets are glslang's for every example",
          "[targets][reflection][glslang]") {
  std::vector<std::string> files = corpus();
  files.push_back(BRDF_SOURCE_DIR "/test/render/Inputs/mixed-parameters.brdf");
  struct Case {
    const char *target;
    ParameterPassing passing;
    const char *profile;
  };
  const Case cases[] = {{"hlsl", ParameterPassing::Uniforms, ""},
                        {"hlsl", ParameterPassing::Struct, ""},
                        {"glsl", ParameterPassing::UniformBlock, "330"},
                        {"glsl", ParameterPassing::UniformBlock, "450"},
                        {"glsl", ParameterPassing::UniformBlock, "es300"}};
  unsigned compiledFiles = 0, withParameters = 0, hlslMatched = 0, structMatched = 0, glslMatched = 0;
  for (const std::string &path : files)
    for (unsigned level : {0u, 2u}) {
      auto f = compiled(path, level);
      ++compiledFiles;
      if (!f->params.empty())
        ++withParameters;
      bool hlslAgrees = true, structAgrees = true, glslAgrees = true;
      for (const Case &c : cases) {
        INFO(path << " -O" << level << " --target=" << c.target << " --profile=" << c.profile);
        TargetOptions options;
        options.profile = c.profile;
        options.parameters = c.passing;
        Expected<std::string> emitted = createTarget(c.target)->emit(*f, options);
        options.emit = EmitKind::Reflection;
        Expected<std::string> reflection = createTarget(c.target)->emit(*f, options);
        REQUIRE(emitted);
        REQUIRE(reflection);
        const std::string &shader = *emitted;
        auto j = nlohmann::json::parse(*reflection);
        if (f->params.empty()) {
          CHECK(!j.contains("parameter_buffer"));
          continue;
        }
        bool hlsl = std::string(c.target) == "hlsl";
        BlockReflection r = reflectBlocks(shader, hlsl ? ShaderLanguage::HLSL : ShaderLanguage::GLSL,
                                          ShaderKind::Fragment);
        INFO(shader << r.log);
        REQUIRE(r.ok);
        const auto &buffer = j.at("parameter_buffer");
        CHECK(buffer["layout"] == (hlsl ? "hlsl-cbuffer" : "std140"));
        bool agrees = false;
        for (const BlockReflection::Block &b : r.blocks)
          if (b.name == buffer["name"]) {
            agrees = (b.size + 15) / 16 * 16 == buffer["size"].get<int>();
            CHECK(agrees);
          }
        bool inStruct = c.passing == ParameterPassing::Struct;
        for (const auto &p : j["parameters"]) {
          std::string name = (inStruct ? "brdf_parameters." : "") + p["uniform"].get<std::string>();
          auto it = std::find_if(r.members.begin(), r.members.end(), [&](const BlockReflection::Member &m) {
            return m.name == name && m.block == buffer["name"];
          });
          INFO(name);
          REQUIRE(it != r.members.end());
          CHECK(it->offset == p["offset"].get<int>());
          agrees &= it->offset == p["offset"].get<int>();
        }
        (!hlsl ? glslAgrees : inStruct ? structAgrees : hlslAgrees) &= agrees;
      }
      if (!f->params.empty()) {
        hlslMatched += hlslAgrees;
        structMatched += structAgrees;
        glslMatched += glslAgrees;
      }
    }
  CHECK(hlslMatched == withParameters);
  CHECK(structMatched == withParameters);
  CHECK(glslMatched == withParameters);
  WARN("buffer offsets that glslang's layout gives too, of " << withParameters << " file/-O pairs with parameters ("
                                                                 << compiledFiles << " in all, -O0 and -O2): HLSL "
                                                                 << hlslMatched << ", HLSL --params=struct "
                                                                 << structMatched << ", GLSL --params=ubo (3 profiles) "
                                                                 << glslMatched);
}

TEST_CASE("targets: the same input gives byte-identical output", "[targets]") {
  for (const std::string &path : corpus())
    for (const TargetInfo &info : registeredTargets()) {
      std::string target(info.name);
      INFO(path << " " << target);
      for (EmitKind kind : {EmitKind::Shader, EmitKind::Function, EmitKind::Reflection, EmitKind::Material}) {
        if (!info.create()->supports(kind))
          continue;
        std::string a = emitWith(*compiled(path, 2), target, kind, ShaderStage::Fragment);
        std::string b = emitWith(*compiled(path, 2), target, kind, ShaderStage::Fragment);
        CHECK(a == b);
      }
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
