// Semantic analysis: types and broadcasting, implicit parameters, shadowing,
// the result rule, user functions, and every error language.md lists.
#include "TestHelpers.h"
#include "brdf/IRPrinter.h"
#include <catch2/catch.hpp>

using namespace brdf;
using namespace brdf::test;

static bool has(const Compiled &c, const std::string &text) { return c.messages.find(text) != std::string::npos; }

TEST_CASE("sema: float and vec3 broadcast in arithmetic", "[sema]") {
  Compiled c = compile("param kd: color = rgb(0.5, 0.25, 1)\nkd * 2 + 1\n");
  REQUIRE(c.function);
  CHECK(c.function->result->type == Type::Vec3);
  Vec3d v = evaluateAt(*c.function, {0, 0, 1}, {0, 0, 1});
  CHECK(v == Vec3d{2, 1.5, 3});
}

TEST_CASE("sema: a float result is broadcast to RGB", "[sema]") {
  Compiled c = compile("0.25\n");
  REQUIRE(c.function);
  CHECK(c.function->result->type == Type::Float);
  CHECK(evaluateAt(*c.function, {0, 0, 1}, {0, 0, 1}) == Vec3d{0.25, 0.25, 0.25});
}

TEST_CASE("sema: builtins are case-insensitive except T and B", "[sema]") {
  Compiled c = compile("dot(n, i) + dot(N, I)\n");
  REQUIRE(c.function);
  CHECK(c.function->usedBuiltins() == std::vector<Builtin>{Builtin::I, Builtin::N});
  Compiled t = compile("t = 2\nb = 3\nt * b + dot(T, B)\n");
  REQUIRE(t.function);
  CHECK(evaluateAt(*t.function, {0, 0, 1}, {0, 0, 1})[0] == 6);
}

TEST_CASE("sema: an undefined name becomes an implicit parameter with a warning", "[sema]") {
  Compiled c = compile("param ks = 0.5\nkss * 2\n");
  REQUIRE(c.function);
  CHECK(has(c, "test.brdf:2:1: warning: 'kss' is not defined; it becomes a parameter with default 1"));
  CHECK(has(c, "did you mean 'ks'?"));
  REQUIRE(c.function->params.size() == 2);
  CHECK(c.function->params[1].implicit);
  CHECK(c.function->params[1].defaultValue[0] == 1);
  // Used again: one parameter, one warning.
  Compiled twice = compile("L * L\n");
  CHECK(twice.function->params.size() == 1);
  CHECK(twice.diags->warningCount() == 1);
}

TEST_CASE("sema: rebinding shadows, and the IR renames", "[sema]") {
  Compiled c = compile("x = 2\nx = x * x\nx + 1\n");
  REQUIRE(c.function);
  CHECK(evaluateAt(*c.function, {0, 0, 1}, {0, 0, 1})[0] == 5);
  std::string ir = printFunction(*c.function);
  CHECK(ir.find("%x = ") != std::string::npos);
  CHECK(ir.find("%x.1 = ") != std::string::npos);
}

TEST_CASE("sema: the result is the last statement's value", "[sema]") {
  Compiled c = compile("a = 3\nb = a * 2\n");
  REQUIRE(c.function);
  CHECK(evaluateAt(*c.function, {0, 0, 1}, {0, 0, 1})[0] == 6);
  Compiled bad = compile("a = 3\nparam k = 2\n");
  CHECK(!bad.function);
  CHECK(has(bad, "test.brdf:2:1: error: the program must end with an expression"));
}

TEST_CASE("sema: parameter declarations", "[sema]") {
  Compiled c = compile("param kd: color = rgb(0.8, 0.3, 0.2)\nparam ks = 0.04 in [0, 1]\n"
                       "param on: bool = true\nparam a = -pi / 2\nkd * ks * on * a\n");
  REQUIRE(c.function);
  const auto &p = c.function->params;
  REQUIRE(p.size() == 4);
  CHECK(p[0].kind == ParamKind::Color);
  CHECK(p[0].defaultValue == std::array<double, 3>{0.8, 0.3, 0.2});
  CHECK(p[1].range == std::make_pair(0.0, 1.0));
  CHECK(p[2].kind == ParamKind::Bool);
  CHECK(p[2].defaultValue[0] == 1);
  CHECK(p[3].defaultValue[0] == Approx(-1.5707963267948966));
  CHECK(c.diags->warningCount() == 0);
}

TEST_CASE("sema: the errors of language.md", "[sema][diagnostics]") {
  struct Case {
    const char *source;
    const char *message;
  };
  const Case cases[] = {
      {"N = normalize(I)\nN\n", "test.brdf:1:1: error: cannot use the builtin vector 'N'"},
      {"N = 2\nN\n", "test.brdf:1:1: error: cannot use the builtin vector 'N'"},
      {"O = 3\n1\n", "test.brdf:1:1: error: cannot use the builtin vector 'O' as a variable"},
      {"param I = 3\nI\n", "test.brdf:1:7: error: cannot use the builtin vector 'I' as a parameter name"},
      {"dot(N, V)\n", "test.brdf:1:8: error: 'V' is used as a vector, but it is not defined: the view direction is 'O'"},
      {"L.H\n", "test.brdf:1:1: error: 'L' is used as a vector, but it is not defined: the light direction is 'I'"},
      {"normalize(L + V)[2]\n", "test.brdf:1:11: error: 'L' is used as a vector"},
      {"@allow shadow-bultin\n1\n", "test.brdf:1:8: error: unknown warning 'shadow-bultin' in '@allow'"},
      {"x = 2\nx |\n", "test.brdf:2:3: error: '|' after an operand, with no '|' open"},
      {"param c = 1\nc = 2\nc\n", "test.brdf:2:1: error: cannot assign to parameter 'c'"},
      {"a = 2\nd = dot(a, N)\n", "test.brdf:2:9: error: 'dot' needs a vec3, but 'a' is a float"},
      {"x = dot(N, I)\nnormalize(x)\n", "test.brdf:2:11: error: 'normalize' needs a vec3, but 'x' is a float"},
      {"d = foo(N, I)\n", "test.brdf:1:5: error: unknown function 'foo'"},
      {"d = flor(2)\n", "did you mean 'floor'?"},
      {"x = pow(1)\n", "test.brdf:1:5: error: 'pow' takes 2 arguments, but 1 was given"},
      {"param kd: color = rgb(1, 2)\nkd\n", "test.brdf:1:19: error: 'rgb' takes 3 arguments"},
      {"param c = 32 in [10, 1]\nc\n", "test.brdf:1:18: error: the range [10, 1] is empty"},
      {"param c = 5 in [10, 100]\nc\n", "test.brdf:1:11: error: the default 5 is outside the range [10, 100]"},
      {"x = 1\n@cosine\nx\n", "test.brdf:2:1: error: the directive '@cosine' must come before the first statement"},
      {"@shiny\n1\n", "test.brdf:1:1: error: unknown directive '@shiny'"},
      {"N < I\n", "test.brdf:1:1: error: '<' needs a float, but 'N' is a vec3"},
      {"N ? 1 : 2\n", "the condition of '?:' needs a float"},
      {"N[3]\n", "test.brdf:1:3: error: a component index is the constant 0, 1 or 2"},
      {"2 . N\n", "the dot product '.' needs a vec3, but '2' is a float"},
      {"F(x) = x\nF(x) = 2 * x\nF(1)\n", "test.brdf:2:1: error: function 'F' is defined twice"},
      {"F(x) = F(x)\nF(1)\n", "recursion is not allowed"},
      {"F(x, y) = x\nF(1)\n", "'F' takes 2 arguments, but 1 was given"},
      {"param k = 1\nparam k = 2\nk\n", "test.brdf:2:7: error: parameter 'k' is declared twice"},
      {"x = k\nparam k = 2\nx\n", "test.brdf:2:7: error: parameter 'k' is declared after its first use"},
      {"param kd = rgb(1, 0, 0)\nkd\n", "the default of a float parameter must be a number"},
      {"param k = x\nk\n", "a parameter's default and range must be constants"},
      {"", "test.brdf:1:1: error: the program has no formula"},
      {"# only a comment\n", "test.brdf:1:1: error: the program has no formula"},
      {"x = 1e999\n", "test.brdf:1:5: error: the number '1e999' is too large"},
      {"1 +\n", "test.brdf:1:4: error: unexpected end of line, expected an expression"},
      {"sin\n", "test.brdf:1:1: error: 'sin' is a function; call it with arguments"},
      {"max = 2\n1\n", "test.brdf:1:1: error: 'max' is a built-in function"},
  };
  for (const Case &k : cases) {
    INFO(k.source);
    Compiled c = compile(k.source);
    CHECK(!c.function);
    CHECK(c.diags->hasErrors());
    INFO(c.messages);
    CHECK(has(c, k.message));
  }
}

TEST_CASE("sema: an error does not cascade into warnings about the same name", "[sema][diagnostics]") {
  Compiled c = compile("param c = 32 in [10, 1]\ny = pow(2)\nc * y\n");
  CHECK(c.diags->errorCount() == 2);
  CHECK(c.diags->warningCount() == 0);
}

TEST_CASE("sema: user functions expand at each call and see earlier names", "[sema]") {
  Compiled c = compile("a2 = 0.25\nG1(x) = 2 * x / (x + sqrt(a2 + (1 - a2) * x * x))\nG1(0.5) * G1(1)\n");
  REQUIRE(c.function);
  auto g1 = [](double x) { return 2 * x / (x + std::sqrt(0.25 + 0.75 * x * x)); };
  CHECK(evaluateAt(*c.function, {0, 0, 1}, {0, 0, 1})[0] == Approx(g1(0.5) * g1(1)).epsilon(1e-15));
  for (const auto &inst : c.function->body)
    CHECK(inst->op != Opcode::Fresnel); // no call instruction exists at all: expansion
}

TEST_CASE("sema: luminance, sqr, reflect and rgb lower to IR", "[sema]") {
  Compiled c = compile("luminance(rgb(1, 0, 0)) + sqr(3) + reflect(-I, N)[2]\n");
  REQUIRE(c.function);
  Vec3d wi = unitVector(30, 0);
  double expected = 0.2126 + 9 + wi[2];
  CHECK(evaluateAt(*c.function, wi, {0, 0, 1})[0] == Approx(expected).epsilon(1e-15));
}

TEST_CASE("sema: a 120 000-line chain compiles without recursion", "[sema][limits]") {
  std::string text = "v0 = dot(N, H)\n";
  for (int i = 1; i < 120000; ++i)
    text += "v" + std::to_string(i) + " = v" + std::to_string(i - 1) + " * dot(N, H) + " + std::to_string(i % 7) + "\n";
  Compiled c = compile(text);
  REQUIRE(c.function);
  CHECK(c.function->body.size() > 120000);
  // A 400 000-term sum, one expression over 400 lines (inside brackets a
  // newline is a space; a line may not pass 1 MiB and the IR may not pass
  // a million instructions, include/brdf/Limits.h): a left-deep tree,
  // walked iteratively.
  std::string sum = "x = (1";
  for (int i = 0; i < 400000; ++i)
    sum += i % 1000 == 999 ? "+1\n" : "+1";
  Compiled s = compile(sum + ")\n");
  REQUIRE(s.function);
  CHECK(evaluateAt(*s.function, {0, 0, 1}, {0, 0, 1})[0] == 400001);
}

TEST_CASE("sema: a parameter or binding named n or h shadows the lowercase builtin", "[sema]") {
  Compiled c = compile("param n = 20\nh = 0.5\npow(max(0, dot(N, H)), n) * h\n");
  REQUIRE(c.function);
  CHECK(c.messages.find("warning: 'n' names this parameter from here on, not the builtin vector") != std::string::npos);
  CHECK(c.messages.find("warning: 'h' names this variable from here on, not the builtin vector") != std::string::npos);
  // At I = O = N: N.H = 1, so the value is h = 0.5 whatever n is.
  CHECK(evaluateAt(*c.function, {0, 0, 1}, {0, 0, 1})[0] == 0.5);
}
