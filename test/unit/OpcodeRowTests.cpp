// The columns of Opcodes.def hold what they claim, for every row: a test of
// the table, so that a row added with a wrong column fails by name. (The
// opcode coverage tests check that everything handles each row; these check
// that each row describes its operation truthfully.)
#include "OperationTable.h"
#include "ShaderValidation.h"
#include "CLikeEmitter.h"
#include "GlslEmitter.h"
#include "TestHelpers.h"
#include "brdf/Expansions.h"
#include "brdf/Frontend.h"
#include "brdf/GpuPrecision.h"
#include "brdf/Interpreter.h"
#include "brdf/IRVerifier.h"
#include "brdf/Target.h"
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

using namespace brdf;

namespace {

// One instruction of a one-operand elementwise `op` on the parameter x.
std::unique_ptr<Function> unaryOn(Opcode op, Type t) {
  auto f = std::make_unique<Function>();
  f->name = "row";
  Parameter x;
  x.name = "x";
  x.kind = t == Type::Vec3 ? ParamKind::Color : ParamKind::Float;
  f->params.push_back(x);
  Instruction *p = f->append(f->create(Opcode::Param, t, {}, {}));
  Instruction *r = f->append(f->create(op, t, {p}, {}));
  f->result = t == Type::Vec3 ? r : f->append(f->create(Opcode::Splat, Type::Vec3, {r}, {}));
  return f;
}

Vec3d valueAt(const Function &f, Vec3d x) {
  return Interpreter<double>(f).evaluate({0, 0, 1}, {0, 0, 1}, {x});
}

// Points across a domain, both signs where it has them, the ends included.
std::vector<double> samples(OpcodeRangeRule rule) {
  double lo = rule == OpcodeRangeRule::MonotoneOnNonNegative ? 0 : rule == OpcodeRangeRule::MonotoneOnUnitInterval ? -1 : -1e6;
  double hi = rule == OpcodeRangeRule::MonotoneOnUnitInterval ? 1 : 1e6;
  std::vector<double> xs;
  for (int i = 0; i <= 4000; ++i) {
    double t = i / 4000.0;
    // Dense near 0, where most functions bend, out to the ends.
    double s = t * 2 - 1, v = s * s * s;
    xs.push_back(lo + (hi - lo) * (v + 1) / 2);
  }
  xs.push_back(0);
  std::sort(xs.begin(), xs.end());
  return xs;
}

} // namespace

TEST_CASE("opcode rows: every call column is a function of the language", "[ir][opcodes]") {
  const std::vector<std::string> &names = builtinFunctionNames();
  unsigned calls = 0;
  for (unsigned i = 0; i < kOpcodeCount; ++i) {
    Opcode op = Opcode(i);
    std::string_view name = opcodeCallName(op);
    if (name.empty())
      continue;
    INFO(opcodeName(op) << ": " << opcodeCallUsage(op));
    ++calls;
    CHECK(std::count(names.begin(), names.end(), std::string(name)) == 1);
    CHECK(opcodeCallUsage(op).find('(') != std::string_view::npos);
  }
  CHECK(calls >= 30);
  // Sugar the rows do not hold: sqr, rgb, luminance.
  CHECK(names.size() == calls + 3);
}

TEST_CASE("opcode rows: a Monotone row is monotone on its domain", "[ir][opcodes]") {
  unsigned rows = 0;
  for (unsigned i = 0; i < kOpcodeCount; ++i) {
    Opcode op = Opcode(i);
    OpcodeRangeRule rule = opcodeRangeRule(op);
    if (rule == OpcodeRangeRule::Custom)
      continue;
    INFO(opcodeName(op));
    ++rows;
    // The rule evaluates the row at the ends of an interval, so it needs
    // one operand of the elementwise kind.
    REQUIRE(opcodeKind(op) == OpcodeKind::Elementwise);
    REQUIRE(opcodeOperandCount(op) == 1);
    std::unique_ptr<Function> f = unaryOn(op, Type::Float);
    double previous = NAN;
    int direction = 0;
    for (double x : samples(rule)) {
      double v = valueAt(*f, {x, x, x})[0];
      INFO("at " << x << ": " << v);
      REQUIRE(!std::isnan(v));
      if (!std::isnan(previous) && v != previous) {
        int d = v > previous ? 1 : -1;
        if (direction == 0)
          direction = d;
        CHECK(d == direction);
      }
      previous = v;
    }
  }
  CHECK(rows >= 7);
}

TEST_CASE("opcode rows: each composite's expansion gives the row's value", "[ir][opcodes]") {
  unsigned composites = 0;
  for (unsigned i = 0; i < kOpcodeCount; ++i) {
    Opcode op = Opcode(i);
    if (opcodeLowering(op) != OpcodeLowering::Expand)
      continue;
    INFO(opcodeName(op));
    ++composites;
    if (op == Opcode::Hemisphere) // not a function of one value: its own case below
      continue;
    REQUIRE(opcodeOperandCount(op) == 1); // extend the builder above for more
    for (Type t : {Type::Float, Type::Vec3}) {
      std::unique_ptr<Function> f = unaryOn(op, t);
      Function expanded = cloneFunction(*f);
      CHECK(expandOperations(expanded, [](Opcode) { return true; }));
      CHECK(verifyFunction(expanded).empty());
      CHECK(!needsExpansion(expanded, [](Opcode) { return true; }));
      for (double x : {-27.0, -8.0, -2.5, -1.0, -1e-3, 0.0, 1e-300, 0.001, 0.5, 1.0, 3.375, 8.0, 1e10, 1e300}) {
        INFO("at " << x);
        Vec3d want = valueAt(*f, {x, -x, x / 2}), got = valueAt(expanded, {x, -x, x / 2});
        // An expansion through pow or exp2 carries its constant's rounding
        // (1/3 is not a double) times ln|x|: a few ulp, 60 at |x| = 1e300.
        double relative = 4e-16 * (1 + std::fabs(std::log(std::max(std::fabs(x), 1e-300))));
        for (unsigned k = 0; k < (t == Type::Vec3 ? 3u : 1u); ++k)
          CHECK(got[k] == Approx(want[k]).epsilon(relative).margin(1e-300));
      }
    }
  }
  CHECK(composites >= 1);
}

TEST_CASE("opcode rows: cbrt is the real cube root, odd, in every precision", "[ir][opcodes]") {
  test::Compiled c = test::compile("x = N.I - 0.5\ncbrt(x)\n");
  REQUIRE(c.function);
  INFO(c.messages);
  Vec3d wi = test::unitVector(30, 0);
  double x = wi[2] - 0.5;
  CHECK(test::evaluateAt(*c.function, wi, wi)[0] == Approx(std::cbrt(x)).epsilon(1e-15));
  test::Compiled k = test::compile("cbrt(-8) + cbrt(rgb(8, -27, 0.125))\n");
  REQUIRE(k.function);
  Vec3d v = test::evaluateAt(*k.function, wi, wi);
  CHECK(v[0] == -2 + 2);
  CHECK(v[1] == -2 - 3);
  CHECK(v[2] == -2 + 0.5);
  test::Compiled wrong = test::compile("cbrt(1, 2)\n");
  CHECK(wrong.messages.find("usage: cbrt(x)") != std::string::npos);
}

TEST_CASE("targets: a composite reaches a target without its spelling as its expansion, on a copy", "[targets]") {
  test::Compiled c = test::compile("param k = 0.5 in [-1, 1]\ncbrt(N.I - k) * rgb(1, 1, 1)\n");
  REQUIRE(c.function);
  auto countCbrt = [&] {
    return std::count_if(c.function->body.begin(), c.function->body.end(),
                         [](const Instruction *i) { return i->op == Opcode::Cbrt; });
  };
  REQUIRE(countCbrt() == 1);
  for (const TargetInfo &info : registeredTargets()) {
    auto target = info.create();
    if (!target->operations().form(Opcode::Cbrt).empty())
      continue;
    INFO(info.name);
    TargetOptions options;
    options.emit = target->supports(EmitKind::Function) ? EmitKind::Function : EmitKind::Shader;
    Expected<std::string> text = target->emit(*c.function, options);
    INFO((text ? *text : text.error()));
    REQUIRE(text);
    CHECK(text->find("cbrt") == std::string::npos);
    CHECK(text->find("sign") != std::string::npos);
  }
  CHECK(countCbrt() == 1); // the caller's IR keeps the opcode
}

TEST_CASE("opcode rows: the GPU error model runs a composite as its expansion", "[ir][opcodes][check]") {
  test::Compiled c = test::compile("param k = 0.5 in [-1, 1]\ncbrt(N.I - k) * rgb(1, 1, 1)\n");
  REQUIRE(c.function);
  GpuErrorSimulator gpu(*c.function);
  // Away from N.I = k, where the cube root's slope is infinite and a float
  // ulp of its operand moves it by 2^-8 (the model shows that too).
  for (double theta : {0.0, 30.0, 75.0, 85.0}) {
    Vec3d wi = test::unitVector(theta, 0), wo = test::unitVector(20, 90);
    double reference = test::evaluateAt(*c.function, wi, wo)[0];
    INFO("theta " << theta << ": " << reference);
    for (uint32_t trial : {0u, 1u, 7u}) {
      double pushed = gpu.evaluate(wi, wo, defaultParamValues(*c.function), trial)[0];
      // pow's allowance at |x| <= 1: a few ulp of float, never the value's
      // sign or size.
      CHECK(std::isfinite(pushed));
      CHECK(pushed == Approx(reference).epsilon(1e-5).margin(1e-6));
      if (trial == 0 && std::fabs(reference) > 1e-3)
        CHECK(pushed != reference); // the expansion's errors are simulated
    }
  }
}

TEST_CASE("targets: an operation the table marks $h is printed as a helper from its IR definition", "[targets]") {
  // cbrt's expansion (sign(x) * pow(abs(x), 1/3)) becomes the body of a
  // brdf_cbrt helper, once per type the BRDF uses it at, and glslang takes
  // the shader.
  static const OperationTable marked = glslOperations().withForm(Opcode::Cbrt, "$h($0)");
  REQUIRE(marked.callsHelper(Opcode::Cbrt));
  CHECK(marked.spell(Opcode::Cbrt, {"v"}, 0, "brdf_cbrt") == "brdf_cbrt(v)");
  test::Compiled c = test::compile("param k = 0.5 in [-1, 1]\nparam tint: color = rgb(1, 0.5, 0.25)\n"
                                   "cbrt(N.I - k) * cbrt(tint)\n");
  REQUIRE(c.function);
  struct Emitter final : CLikeEmitter {
    Emitter() : CLikeEmitter(marked) {}
    std::string typeName(Type t) const override { return t == Type::Float ? "float" : "vec3"; }
    bool isReserved(const std::string &name) const override { return name == "main"; }
  } emitter;
  std::vector<std::string> names = emitter.assignParamNames(*c.function);
  Expected<std::string> text = emitter.emitFunction(*c.function, "brdf_test");
  REQUIRE(text);
  INFO(*text);
  CHECK(text->find("float brdf_cbrt(float x) {") != std::string::npos);
  CHECK(text->find("vec3 brdf_cbrt(vec3 x) {") != std::string::npos);
  CHECK(text->find("sign(x) * pow(abs(x), ") != std::string::npos);
  CHECK(text->find("brdf_cbrt(tint)") != std::string::npos);
  std::string shader = "#version 330 core\nuniform float k = 0.5;\nuniform vec3 tint = vec3(1.0, 0.5, 0.25);\n" +
                       *text + "out vec4 color;\nvoid main() {\n  color = vec4(brdf_test(vec3(0, 0, 1), "
                               "vec3(0, 0, 1), vec3(0, 0, 1)), 1.0);\n}\n";
  test::ValidationResult valid = test::validateShader(shader, test::ShaderLanguage::GLSL, test::ShaderKind::Fragment);
  INFO(valid.log);
  CHECK(valid.ok);
}

TEST_CASE("opcode rows: hemisphere's expansion is the value where both cosines are positive, else 0", "[ir][opcodes]") {
  for (Type t : {Type::Float, Type::Vec3}) {
    Function f;
    f.name = "mask";
    for (const char *name : {"v", "ci", "co"}) {
      Parameter p;
      p.name = name;
      p.kind = name[0] == 'v' && t == Type::Vec3 ? ParamKind::Color : ParamKind::Float;
      f.params.push_back(p);
    }
    IRBuilder b(f);
    Instruction *mask = b.create(Opcode::Hemisphere, t, {b.param(0), b.param(1), b.param(2)});
    f.result = t == Type::Vec3 ? mask : b.splat(mask);
    Function expanded = cloneFunction(f);
    CHECK(expandOperations(expanded, [](Opcode) { return true; }));
    CHECK(verifyFunction(expanded).empty());
    for (double ci : {-1.0, -1e-30, 0.0, 1e-30, 0.5})
      for (double co : {-0.5, 0.0, 1e-300, 1.0}) {
        INFO(ci << ", " << co);
        Vec3d v{0.25, -2, 7}, want = ci > 0 && co > 0 ? v : Vec3d{0, 0, 0};
        if (t == Type::Float)
          want = {want[0], want[0], want[0]};
        std::vector<Vec3d> args{v, {ci, ci, ci}, {co, co, co}};
        Vec3d direct = Interpreter<double>(f).evaluate({0, 0, 1}, {0, 0, 1}, args);
        Vec3d viaSelect = Interpreter<double>(expanded).evaluate({0, 0, 1}, {0, 0, 1}, args);
        CHECK(direct == want);
        CHECK(viaSelect == want);
      }
  }
}
