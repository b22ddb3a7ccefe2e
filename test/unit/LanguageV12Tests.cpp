// language.md v1.2, by value: e, |x| and ‖v‖, builtins a parameter may
// take (A B C, H, R, T, pi, e), chained comparisons, `if then else`, the
// direction-power warning, and named warnings with their policy.
#include "TestHelpers.h"
#include "brdf/Pipeline.h"
#include "brdf/WarningPolicy.h"
#include "brdf/Expansions.h"
#include <random>
#include <regex>
#include <catch2/catch.hpp>
#include <numbers>

using namespace brdf;
using namespace brdf::test;

namespace {

const Vec3d kLight = unitVector(30, 0), kView = unitVector(45, 160);

double valueOf(const std::string &source, const Vec3d &wi = kLight, const Vec3d &wo = kView) {
  Compiled c = compile(source);
  INFO(source << "\n" << c.messages);
  REQUIRE(c.function);
  return evaluateAt(*c.function, wi, wo)[0];
}

unsigned countWarnings(const Compiled &c, Warning w) {
  unsigned n = 0;
  for (const Diagnostic &d : c.diags->diagnostics())
    n += d.warning == w && d.severity == Severity::Warning;
  return n;
}

Compiled compileWith(const std::string &text, const std::vector<std::string> &options) {
  Compiled c;
  c.source = std::make_unique<SourceBuffer>("test.brdf", text);
  c.diags = std::make_unique<DiagnosticEngine>(c.source.get());
  FrontendOptions frontend;
  frontend.defaultName = "test";
  REQUIRE(frontend.warnings.applyAll(options));
  c.function = compileSource(*c.source, *c.diags, frontend);
  c.messages = c.diags->str();
  return c;
}

} // namespace

TEST_CASE("v1.2: e is Euler's number and e^x is exp(x)", "[sema][v1.2]") {
  CHECK(valueOf("e\n") == std::numbers::e);
  CHECK(valueOf("e^2\n") == std::exp(2.0));
  CHECK(valueOf("pow(e, 0.5)\n") == std::exp(0.5));
  // A Beckmann distribution as papers print it, m = 0.3, at N.H = 0.9:
  // 2.11..., where e as an implicit parameter 1 gave 3.95.
  double c = 0.9, m = 0.3;
  double beckmann = std::exp((c * c - 1) / (m * m * c * c)) / (std::numbers::pi * m * m * std::pow(c, 4));
  Compiled k = compile("param m = 0.3\nc = 0.9\ne^((c^2 - 1) / (m^2 * c^2)) / (pi * m^2 * c^4)\n");
  REQUIRE(k.function);
  CHECK(countWarnings(k, Warning::ImplicitParameter) == 0);
  CHECK(relativelyClose(evaluateAt(*k.function, kLight, kView)[0], beckmann, 1e-15));
  // e^x lowers to exp, not to pow of a constant.
  bool hasExp = false, hasPow = false;
  for (const Instruction *i : k.function->body) {
    hasExp |= i->op == Opcode::Exp;
    hasPow |= i->op == Opcode::Pow && uniformConstantValue(i->operand(0)) == std::numbers::e;
  }
  CHECK(hasExp);
  CHECK_FALSE(hasPow);
}

TEST_CASE("v1.2: a parameter or binding may take e, pi and every builtin but N, I, O", "[sema][v1.2]") {
  Compiled c = compile("param e = 2\ne^3\n");
  REQUIRE(c.function);
  CHECK(countWarnings(c, Warning::ShadowBuiltin) == 1);
  CHECK(evaluateAt(*c.function, kLight, kView)[0] == 8);
  // Löw et al.'s ABC model names its parameters A, B, C.
  Compiled abc = compile("param A = 2\nparam B = 0.5\nparam C = 0.25\nA / (1 + B * (1 - N.H))^C\n");
  REQUIRE(abc.function);
  CHECK(countWarnings(abc, Warning::ShadowBuiltin) == 1); // B only: A and C are no builtins
  for (const char *name : {"H", "R", "T", "h", "r", "n", "pi"}) {
    INFO(name);
    Compiled p = compile(std::string("param ") + name + " = 3\n" + name + " * 2\n");
    REQUIRE(p.function);
    CHECK(evaluateAt(*p.function, kLight, kView)[0] == 6);
    CHECK(countWarnings(p, Warning::ShadowBuiltin) == 1);
  }
  CHECK(valueOf("pi = 3\npi + 1\n") == 4);
  CHECK(valueOf("π\n") == std::numbers::pi);
  for (const char *name : {"N", "I", "O"}) {
    Compiled p = compile(std::string("param ") + name + " = 3\n1\n");
    CHECK_FALSE(p.function);
  }
}

TEST_CASE("v1.2: |x| is abs of a float and the length of a vector, as is ‖v‖", "[sema][v1.2]") {
  CHECK(valueOf("|0.25 - 1|\n") == 0.75);
  CHECK(valueOf("|I + O|\n") == valueOf("length(I + O)\n"));
  CHECK(valueOf("‖I + O‖\n") == valueOf("length(I + O)\n"));
  CHECK(valueOf("|0.5 - |-2||\n") == 1.5);          // bars nest
  CHECK(valueOf("||I + O||\n") == valueOf("length(I + O)\n")); // the norm as || ||
  CHECK(valueOf("x = 0\ny = 1\nx || y\n") == 1);      // between operands, logical or
  CHECK(valueOf("|0.5| || |0|\n") == 1);
  CHECK(valueOf("|2 *\n  -3|\n") == 6);               // a newline inside bars does not end the statement
}

TEST_CASE("v1.2: a comparison chain means what it means in mathematics", "[sema][v1.2]") {
  CHECK(valueOf("x = 0.5\n0 < x < 1\n") == 1);
  CHECK(valueOf("x = 1.5\n0 < x < 1\n") == 0);
  CHECK(valueOf("x = 0.5\n0 < x <= 0.5 < 1\n") == 1);
  CHECK(valueOf("x = 0.5\n1 > x > 0.75\n") == 0);
  CHECK(valueOf("(0 < 0.5) < 1\n") == 0); // parenthesised: a comparison of the first result
  // The middle operand is computed once: one instruction for N.H.
  Compiled c = compile("0 < N.H < 1\n");
  REQUIRE(c.function);
  unsigned dots = 0;
  for (const Instruction *i : c.function->body)
    dots += i->op == Opcode::Dot;
  CHECK(dots == 1);
}

TEST_CASE("v1.2: if c then a else b is the select c ? a : b", "[sema][v1.2]") {
  CHECK(valueOf("if 1 > 0 then 2 else 3\n") == 2);
  CHECK(valueOf("if 1 < 0 then 2 else 3 + 4\n") == 7); // the else branch takes the rest
  CHECK(valueOf("x = if N.I > 0.5 then N.I else 0\nx\n") == valueOf("N.I > 0.5 ? N.I : 0\n"));
  CHECK(valueOf("if 0 then 1 else if 1 then 2 else 3\n") == 2);
}

TEST_CASE("v1.2: a direction to a power warns, with a fix-it; a colour does not", "[sema][v1.2]") {
  Compiled c = compile("fresnel(0.04, I.H) / (I + O)^2\n");
  REQUIRE(c.function);
  REQUIRE(countWarnings(c, Warning::DirectionPower) == 1);
  const Diagnostic &d = *std::find_if(c.diags->diagnostics().begin(), c.diags->diagnostics().end(),
                                      [](const Diagnostic &x) { return x.warning == Warning::DirectionPower; });
  REQUIRE(d.fixIts.size() == 1);
  CHECK(d.fixIts[0].replacement == "dot(I + O, I + O)");
  CHECK(c.messages.find("[-Wdirection-power]") != std::string::npos);
  // The fix-it gives the paper's 1/|L+V|^2.
  double fixed = valueOf("fresnel(0.04, I.H) / dot(I + O, I + O)\n");
  double l = valueOf("fresnel(0.04, I.H)\n"), squared = valueOf("dot(I + O, I + O)\n");
  CHECK(relativelyClose(fixed, l / squared, 1e-15));
  Compiled cubed = compile("(2 * normalize(I + O))³\n");
  REQUIRE(countWarnings(cubed, Warning::DirectionPower) == 1);
  for (const Diagnostic &x : cubed.diags->diagnostics())
    if (x.warning == Warning::DirectionPower) {
      REQUIRE(x.fixIts.size() == 1);
      CHECK(x.fixIts[0].replacement == "pow(length(2 * normalize(I + O)), 3)");
    }
  for (const char *quiet : {"param kd: color = rgb(0.5, 0.2, 0.1)\nkd^2.2\n", "rgb(0.5, 0.2, 0.1)^2\n",
                            "param kd: color = rgb(0.5, 0.2, 0.1)\n(kd * N.I)^2\n", "(N.I)^2\n"}) {
    Compiled q = compile(quiet);
    INFO(quiet);
    REQUIRE(q.function);
    CHECK(countWarnings(q, Warning::DirectionPower) == 0);
  }
}

TEST_CASE("v1.2: every warning has a name; -Wno, -Werror, -Werror= and @allow", "[sema][v1.2][warnings]") {
  const std::string source = "param n = 2\nks * N.H^n\n"; // shadow-builtin and implicit-parameter
  Compiled plain = compile(source);
  REQUIRE(plain.function);
  CHECK(plain.messages.find("[-Wshadow-builtin]") != std::string::npos);
  CHECK(plain.messages.find("[-Wimplicit-parameter]") != std::string::npos);

  Compiled quiet = compileWith(source, {"no-shadow-builtin"});
  REQUIRE(quiet.function);
  CHECK(countWarnings(quiet, Warning::ShadowBuiltin) == 0);
  CHECK(countWarnings(quiet, Warning::ImplicitParameter) == 1);

  Compiled none = compileWith(source, {"no-everything"});
  REQUIRE(none.function);
  CHECK(none.diags->diagnostics().empty());

  Compiled strict = compileWith(source, {"error"});
  CHECK_FALSE(strict.function);
  CHECK(strict.diags->errorCount() == 2);
  CHECK(strict.messages.find("error: 'n' names this parameter") != std::string::npos);
  CHECK(strict.messages.find("[-Werror,-Wshadow-builtin]") != std::string::npos);

  Compiled one = compileWith(source, {"error=implicit-parameter"});
  CHECK_FALSE(one.function);
  CHECK(one.diags->errorCount() == 1);
  CHECK(countWarnings(one, Warning::ShadowBuiltin) == 1);

  Compiled undone = compileWith(source, {"error", "no-error=implicit-parameter", "no-error=shadow-builtin"});
  CHECK(undone.function);

  // A file's @allow wins over -Werror, and covers the scanner's warnings too.
  Compiled allowed = compileWith("@allow shadow-builtin, literal-underflow\nparam n = 1e-400\nn\n", {"error"});
  INFO(allowed.messages);
  CHECK(allowed.function);
  CHECK(allowed.diags->diagnostics().empty());

  WarningPolicy policy;
  Status bad = policy.apply("no-shadow-bultin");
  REQUIRE_FALSE(bad);
  CHECK(bad.error() == "unknown warning option '-Wno-shadow-bultin'; did you mean '-Wno-shadow-builtin'?");
  CHECK_FALSE(policy.apply("error=nothing-like-it"));
}

TEST_CASE("v1.2: @hemisphere makes the BRDF 0 below either horizon", "[sema][v1.2]") {
  Compiled c = compile("@hemisphere\nparam k = 0.5\nk * (2 - N.O) / max(N.I, 1e-3)\n");
  REQUIRE(c.function);
  Compiled plain = compile("param k = 0.5\nk * (2 - N.O) / max(N.I, 1e-3)\n");
  REQUIRE(plain.function);
  const Vec3d up = unitVector(30, 0), view = unitVector(40, 120), below = unitVector(100, 40);
  CHECK(evaluateAt(*c.function, up, view)[0] == evaluateAt(*plain.function, up, view)[0]);
  CHECK(evaluateAt(*c.function, below, view)[0] == 0);
  CHECK(evaluateAt(*c.function, up, below)[0] == 0);
  CHECK(evaluateAt(*c.function, Vec3d{1, 0, 0}, view)[0] == 0); // N.I = 0 is outside too
  CHECK(evaluateAt(*plain.function, below, view)[0] != 0);
  for (const char *target : {"glsl", "hlsl", "cpp", "wgsl"})
    CHECK_FALSE(emitWith(*c.function, target, EmitKind::Function, ShaderStage::Fragment).empty());
  Compiled argument = compile("@hemisphere \"yes\"\n1\n");
  CHECK_FALSE(argument.function);
}

TEST_CASE("v1.2: under @hemisphere the passes take both cosines positive, and every -O level keeps the meaning",
          "[sema][v1.2][passes]") {
  // A Phong-like lobe over N.H with a horizon term and a view term: without
  // the assumption, N.H and N.O may be negative, so pow needs the
  // sign-correct helper and sqrt and acos their guards.
  const char *body = "param n = 40 in [1, 1000]\n"
                     "pow(N.H, n) * sqrt(N.O) * acos(N.I) / (1 + N.I * N.O)\n";
  Compiled masked = compile(std::string("@hemisphere\n") + body);
  Compiled plain = compile(body);
  REQUIRE(masked.function);
  REQUIRE(plain.function);
  auto optimised = [](const Function &f) {
    Function g = cloneFunction(f);
    Pipeline pipeline;
    pipeline.level = 2;
    REQUIRE(runPipeline(g, pipeline));
    return g;
  };
  Function maskedO2 = optimised(*masked.function), plainO2 = optimised(*plain.function);
  std::string maskedGlsl = emitWith(maskedO2, "glsl", EmitKind::Function, ShaderStage::Fragment);
  std::string plainGlsl = emitWith(plainO2, "glsl", EmitKind::Function, ShaderStage::Fragment);
  INFO(maskedGlsl);
  INFO(plainGlsl);
  CHECK(plainGlsl.find("brdf_pow(") != std::string::npos);
  CHECK(maskedGlsl.find("brdf_pow(") == std::string::npos);
  CHECK(plainGlsl.find("max(") != std::string::npos); // sqrt's and acos's guards
  CHECK(maskedGlsl.size() < plainGlsl.size());
  // --assume-hemisphere is @hemisphere: the same code.
  Function assumed = cloneFunction(*plain.function);
  maskToHemisphere(assumed);
  maskToHemisphere(assumed); // once only
  // (The source lines in the comments differ: the directive is a line.)
  auto withoutLines = [](const std::string &text) { return std::regex_replace(text, std::regex("  // line [0-9]+"), ""); };
  CHECK(withoutLines(emitWith(optimised(assumed), "glsl", EmitKind::Function, ShaderStage::Fragment)) ==
        withoutLines(maskedGlsl));
  // One meaning: -O0 and -O2 agree everywhere, 0 below either horizon.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> theta(0, 180), phi(0, 360);
  unsigned above = 0;
  for (int i = 0; i < 2000; ++i) {
    Vec3d wi = unitVector(theta(random), phi(random)), wo = unitVector(theta(random), phi(random));
    double reference = evaluateAt(*masked.function, wi, wo)[0], o2 = evaluateAt(maskedO2, wi, wo)[0];
    INFO("wi " << wi[0] << " " << wi[1] << " " << wi[2] << ", wo " << wo[0] << " " << wo[1] << " " << wo[2]);
    if (wi[2] <= 0 || wo[2] <= 0) {
      CHECK(reference == 0);
      CHECK(o2 == 0);
    } else {
      ++above;
      CHECK(o2 == Approx(reference).epsilon(1e-12).margin(1e-300));
    }
  }
  CHECK(above > 300);
}
