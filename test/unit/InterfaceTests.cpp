// The interface is fixed by the source and the target options alone
// (language.md v1.1): for every example and target, the reflection, the
// function's signature and the parameter declarations are the same at
// -O0 to -O3. Only specialisation and prune-interface change them.
#include "TestHelpers.h"
#include "brdf/PassManager.h"
#include "brdf/Target.h"
#include <regex>

using namespace brdf;
using namespace brdf::test;

namespace {

std::unique_ptr<Function> compiledAt(const std::string &path, unsigned level) {
  Compiled c = compile(readFile(path), path);
  REQUIRE(c.function);
  c.function->sourceFile = std::filesystem::path(path).filename().string();
  PassManager pm;
  pm.addOptimizationLevel(level);
  REQUIRE(pm.run(*c.function).empty());
  return std::move(c.function);
}

std::string emitted(const Target &target, const Function &f, EmitKind kind, TargetOptions options = {}) {
  options.emit = kind;
  Expected<std::string> text = target.emit(f, options);
  REQUIRE(text);
  return *text;
}

// What a caller depends on in a shader or header: the function's
// signature and every parameter declaration (uniforms, constant buffer
// members, struct members, C++ Params; WGSL's buffers, bindings, entry
// points and their structs).
std::string interfaceLines(const std::string &code) {
  // An Unreal Custom node's Code is its one call: the inputs in order.
  static const std::regex signature(
      R"(^(vec3|float3) \w+\((vec3|float3) I, .*\) \{$|^uniform .*|^void eval\(.*|^return \w+\(I, .*\);$)"
      // WGSL: the function, its entry points, the bindings.
      R"(|^fn \w+\(I(_world)?: vec3<f32>, .*\) -> vec3<f32> \{$|^fn brdf_(vertex|fragment)\(.*|^@group.*)"
      // TSL: the exported function (its parameters are arguments).
      R"(|^export function \w+\(I, .*\) \{$)");
  std::string out;
  bool inBlock = false; // a cbuffer or struct: its members are the parameters
  std::istringstream in(code);
  for (std::string line; std::getline(in, line);) {
    bool wgslStruct = line.rfind("struct Brdf", 0) == 0 && line.back() == '{'; // parameters, scene, stage IO
    if (line.rfind("cbuffer Brdf", 0) == 0 || line.rfind("struct Params", 0) == 0 || wgslStruct)
      inBlock = true;
    if (inBlock || std::regex_match(line, signature))
      out += line + "\n";
    if (inBlock && line.rfind("}", 0) == 0)
      inBlock = false;
  }
  return out;
}

} // namespace

TEST_CASE("interface: reflection, signature and parameters do not move with -O", "[interface]") {
  for (const std::string &path : exampleFiles()) {
    for (const TargetInfo &info : registeredTargets()) {
      auto target = info.create();
      std::string reflection0, code0;
      for (unsigned level = 0; level <= 3; ++level) {
        INFO(path << " --target=" << info.name << " -O" << level);
        auto f = compiledAt(path, level);
        // What a target leaves out has no interface to keep.
        std::string reflection =
            target->supports(EmitKind::Reflection) ? emitted(*target, *f, EmitKind::Reflection) : "";
        EmitKind codeKind = target->supports(EmitKind::Shader) ? EmitKind::Shader : EmitKind::Function;
        std::string code = interfaceLines(emitted(*target, *f, codeKind));
        if (level == 0) {
          reflection0 = reflection;
          code0 = code;
          CHECK(!code.empty());
          continue;
        }
        CHECK(reflection == reflection0);
        CHECK(code == code0);
      }
    }
  }
}

TEST_CASE("interface: the function takes I, O, N, and T, B only with the tangent frame", "[interface]") {
  auto target = createTarget("glsl");
  Compiled isotropic = compile("pow(max(0, dot(N, H)), 20)");
  REQUIRE(isotropic.function);
  CHECK(!isotropic.function->tangentFrame);
  CHECK(emitted(*target, *isotropic.function, EmitKind::Function).find("vec3 brdf_test(vec3 I, vec3 O, vec3 N) {") !=
        std::string::npos);
  // A component is a local-frame coordinate: the function needs T and B.
  Compiled component = compile("I[0] * O[0]");
  REQUIRE(component.function);
  CHECK(component.function->tangentFrame);
  CHECK(emitted(*target, *component.function, EmitKind::Function)
            .find("vec3 brdf_test(vec3 I, vec3 O, vec3 N, vec3 T, vec3 B) {") != std::string::npos);
  // dot and cross of directions are the same in every frame: no tangents.
  Compiled invariant = compile("length(cross(I, O)) + dot(normalize(I + O), N) * 2");
  REQUIRE(invariant.function);
  CHECK(!invariant.function->tangentFrame);
  // A direction meeting a constant vector depends on the frame.
  Compiled constant = compile("dot(I, rgb(0, 0, 1))");
  REQUIRE(constant.function);
  CHECK(constant.function->tangentFrame);
}

TEST_CASE("interface: unread parameters stay until prune-interface", "[interface]") {
  Compiled c = compile("param ks = 0.5 in [0, 1]\nparam unused = 2\nks * 0 + dot(N, I)");
  REQUIRE(c.function);
  PassManager pm;
  PassOptions options;
  options.assumeFinite = true; // ks * 0 folds: nothing reads ks any more
  pm.setPassOptions(options);
  pm.addOptimizationLevel(2);
  REQUIRE(pm.run(*c.function).empty());
  CHECK(c.function->params.size() == 2);
  PassManager prune;
  REQUIRE(prune.addPipeline("prune-interface").ok());
  REQUIRE(prune.run(*c.function).empty());
  CHECK(c.function->params.empty());
}
