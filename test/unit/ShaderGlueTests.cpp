// The shader glue is written once (ShaderGlue.h) from one description of
// the interface (ShaderInterface.h): a target gives names, types and a few
// expression forms, and gets the whole vertex and fragment glue.
#include "ShaderGlue.h"
#include "TestHelpers.h"
#include "brdf/Target.h"
#include <catch2/catch.hpp>

using namespace brdf;
using namespace brdf::test;

namespace {

// A target that has only names: every hook left at its default.
class NamesOnlyGlue final : public ShaderGlue {
public:
  NamesOnlyGlue() : ShaderGlue({"t0", "t1", "t2", "t3"}) {}
  std::string input(VertexInput v) const override {
    return v == VertexInput::Position ? "aP" : v == VertexInput::Normal ? "aN" : "aT";
  }
  std::string varyingOut(Varying v) const override { return "out." + std::to_string(int(v)); }
  std::string varyingIn(Varying v) const override { return "in." + std::to_string(int(v)); }
  std::string scene(SceneValue v) const override { return "S" + std::to_string(int(v)); }
  std::string clipPosition() const override { return "clip"; }
};

Compiled compileOrFail(const std::string &source) {
  Compiled c = compile(source);
  INFO(c.messages);
  REQUIRE(c.function);
  return c;
}

} // namespace

TEST_CASE("glue: a target with only names gets the whole vertex stage, tangent frame included", "[glue]") {
  Compiled c = compileOrFail("param alpha_x = 0.3\ns = dot(H, T) * alpha_x\n");
  ShaderInterface s = ShaderInterface::describe(*c.function, {"alpha_x"}, "entry");
  REQUIRE(s.tangentFrame);
  CHECK(NamesOnlyGlue().vertexStatements(s) == "  t1 world = S0 * t1(aP, 1.0);\n"
                                               "  out.0 = world.xyz;\n"
                                               "  out.1 = normalize(S2 * aN);\n"
                                               "  out.2 = normalize(t2(S0) * aT.xyz);\n"
                                               "  out.3 = cross(out.1, out.2) * aT.w;\n"
                                               "  clip = S1 * world;\n");
}

TEST_CASE("glue: the fragment stage calls the entry with the interface's directions and the radiance follows "
          "@cosine",
          "[glue]") {
  Compiled plain = compileOrFail("s = kd / 3.14159\n");
  ShaderInterface s = ShaderInterface::describe(*plain.function, {"kd"}, "lambert");
  s.parameterArgument = "params";
  ShaderBody body = NamesOnlyGlue().fragmentStatements(s);
  CHECK(body.statements == "  t0 N = normalize(in.1);\n"
                           "  t0 I = normalize(S3 - in.0);\n"
                           "  t0 O = normalize(S4 - in.0);\n"
                           "  t0 value = lambert(I, O, N, params);\n");
  CHECK(body.radiance == "value * max(dot(N, I), 0.0) * S5");

  Compiled cosine = compileOrFail("@cosine\ns = dot(N, I);\n");
  ShaderInterface t = ShaderInterface::describe(*cosine.function, {}, "shading");
  CHECK(NamesOnlyGlue().fragmentStatements(t).radiance == "value * S5");
}

TEST_CASE("glue: the description lists the tangent frame only where the function takes it", "[glue]") {
  Compiled isotropic = compileOrFail("s = dot(N, H);\n");
  Compiled anisotropic = compileOrFail("s = dot(H, T) * dot(H, B);\n");
  ShaderInterface a = ShaderInterface::stagesOf(*isotropic.function);
  ShaderInterface b = ShaderInterface::stagesOf(*anisotropic.function);
  CHECK(a.vertexInputs == std::vector{VertexInput::Position, VertexInput::Normal});
  CHECK(a.varyings == std::vector{Varying::WorldPosition, Varying::Normal});
  CHECK(b.vertexInputs.size() == 3);
  CHECK(b.varyings == std::vector{Varying::WorldPosition, Varying::Normal, Varying::Tangent, Varying::Bitangent});
  CHECK(a.entryBuiltins.size() == 3);
  CHECK(b.entryBuiltins.size() == 5);
}

TEST_CASE("glue: one default formatting and one parameter comment for every target", "[glue]") {
  Compiled c = compileOrFail("param albedo: color = rgb(0.8, 0.25, 1)\nparam a = 0.5 in [0, 1]\n"
                             "param on: bool = true\ns = albedo * a * on\n");
  const Function &f = *c.function;
  REQUIRE(f.params.size() == 3);
  CHECK(defaultValueText(f.params[0]) == "(0.8, 0.25, 1)");
  CHECK(defaultValueText(f.params[0], {"vec3(", ", ", ")", true}) == "vec3(0.8, 0.25, 1.0)");
  CHECK(defaultValueText(f.params[0], {"Vector3( ", ", ", " )", true}) == "Vector3( 0.8, 0.25, 1.0 )");
  CHECK(defaultValueText(f.params[1]) == "0.5");
  CHECK(defaultValueText(f.params[2], {.floatLiterals = true}) == "1.0");

  ParameterBufferLayout layout{{0, 12, 16}, 32};
  ShaderInterface s = ShaderInterface::describe(f, {"albedo", "a_1", "on"}, "entry", layout);
  CHECK(parameterComment(s.parameters[0], {}) == "colour");
  CHECK(parameterComment(s.parameters[1], {.offset = true, .defaultValue = ValueSpelling{}}) ==
        "offset 12, default 0.5, range [0, 1], parameter 'a'");
  CHECK(parameterComment(s.parameters[2], {.defaultValue = ValueSpelling{}}) == "default 1, bool, 1 or 0");
}

TEST_CASE("glue: every shading target's stages pass the description's varyings", "[glue]") {
  // The names each target's stages use for the varyings, written once in
  // its glue: each must appear in both stages' text.
  for (const char *source : {"s = dot(N, H);\n", "s = dot(H, T) * dot(H, B);\n"}) {
    Compiled c = compileOrFail(source);
    ShaderInterface s = ShaderInterface::stagesOf(*c.function);
    std::string vertex = emitWith(*c.function, "glsl", EmitKind::Shader, ShaderStage::Vertex);
    std::string fragment = emitWith(*c.function, "glsl", EmitKind::Shader, ShaderStage::Fragment);
    for (Varying v : s.varyings) {
      std::string name = v == Varying::WorldPosition ? "brdf_vWorldPosition"
                         : v == Varying::Normal      ? "brdf_vNormal"
                         : v == Varying::Tangent     ? "brdf_vTangent"
                                                     : "brdf_vBitangent";
      CHECK(vertex.find("out vec3 " + name + ";") != std::string::npos);
      CHECK(fragment.find("in vec3 " + name + ";") != std::string::npos);
    }
    std::string hlsl = emitWith(*c.function, "hlsl", EmitKind::Shader, ShaderStage::Vertex);
    for (size_t k = 0; k < s.varyings.size(); ++k)
      CHECK(hlsl.find(" : TEXCOORD" + std::to_string(k) + ";") != std::string::npos);
    CHECK(hlsl.find(" : TEXCOORD" + std::to_string(s.varyings.size()) + ";") == std::string::npos);
    std::string wgsl = emitWith(*c.function, "wgsl", EmitKind::Shader, ShaderStage::Fragment);
    for (size_t k = 0; k < s.vertexInputs.size(); ++k)
      CHECK(wgsl.find("  @location(" + std::to_string(k) + ") ") != std::string::npos);
  }
}
