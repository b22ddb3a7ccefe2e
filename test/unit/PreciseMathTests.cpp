// precise-math's expansions against libm in double, over their whole
// domains: within 2e-8 absolute (Abramowitz & Stegun's bound for the two
// polynomials; 2.18e-8 measured for acos with the 10-digit coefficients
// the book prints), relative accuracy near 0 for asin and atan, the exact
// special points, and no acos/asin/atan/atan2 left in the IR.
#include "TestHelpers.h"
#include "brdf/PassManager.h"
#include <catch2/catch.hpp>
#include <cmath>

using namespace brdf;
using namespace brdf::test;

namespace {


Compiled expand(const std::string &source) {
  Compiled c = compile(source);
  REQUIRE(c.function);
  PassManager pm;
  REQUIRE(pm.addPipeline("precise-math,cse,dce"));
  REQUIRE(pm.run(*c.function).empty());
  for (const Instruction *i : c.function->body) {
    CHECK(i->op != Opcode::Acos);
    CHECK(i->op != Opcode::Asin);
    CHECK(i->op != Opcode::Atan);
    CHECK(i->op != Opcode::Atan2);
    CHECK(i->op != Opcode::Sin);
    CHECK(i->op != Opcode::Cos);
    CHECK(i->op != Opcode::Tan);
  }
  return c;
}

double at(const Function &f, std::vector<Vec3d> params) {
  Interpreter<double> interpreter(f);
  return interpreter.evaluate({0, 0, 1}, {0, 0, 1}, params)[0];
}

} // namespace

TEST_CASE("precise-math: acos, asin, atan and atan2 within 2.2e-8 of libm", "[passes][precise-math]") {
  Compiled acos = expand("param x = 0\nacos(x)\n"), asin = expand("param x = 0\nasin(x)\n");
  Compiled atan = expand("param x = 0\natan(x)\n"), atan2 = expand("param y = 0\nparam x = 1\natan2(y, x)\n");
  double worstAcos = 0, worstAsin = 0, worstAsinRelative = 0, worstAtan = 0, worstAtanRelative = 0, worstAtan2 = 0;
  for (int i = -20000; i <= 20000; ++i) {
    double x = i / 20000.0;
    worstAcos = std::max(worstAcos, std::fabs(at(*acos.function, {{x, x, x}}) - std::acos(x)));
    double s = at(*asin.function, {{x, x, x}});
    worstAsin = std::max(worstAsin, std::fabs(s - std::asin(x)));
    if (x != 0)
      worstAsinRelative = std::max(worstAsinRelative, std::fabs(s - std::asin(x)) / std::fabs(std::asin(x)));
    double t = std::tan(x * 1.5707963);
    double a = at(*atan.function, {{t, t, t}});
    worstAtan = std::max(worstAtan, std::fabs(a - std::atan(t)));
    if (t != 0)
      worstAtanRelative = std::max(worstAtanRelative, std::fabs(a - std::atan(t)) / std::fabs(std::atan(t)));
    double angle = x * 3.14159265;
    double y = std::sin(angle) * 3, xx = std::cos(angle) * 3;
    worstAtan2 = std::max(worstAtan2, std::fabs(at(*atan2.function, {{y, y, y}, {xx, xx, xx}}) - std::atan2(y, xx)));
  }
  INFO("acos " << worstAcos << ", asin " << worstAsin << " (relative " << worstAsinRelative << "), atan " << worstAtan
               << " (relative " << worstAtanRelative << "), atan2 " << worstAtan2);
  CHECK(worstAcos <= 2.2e-8);
  CHECK(worstAsin <= 2e-8);
  CHECK(worstAsinRelative <= 1e-7);
  CHECK(worstAtan <= 2e-8);
  CHECK(worstAtanRelative <= 1e-7);
  CHECK(worstAtan2 <= 2e-8);
  WARN("precise-math, worst absolute error against libm: acos " << worstAcos << ", asin " << worstAsin << ", atan "
                                                                 << worstAtan << ", atan2 " << worstAtan2);
  Compiled sin = expand("param x = 0\nsin(x)\n"), cos = expand("param x = 0\ncos(x)\n"),
           tan = expand("param x = 0\ntan(x)\n");
  double worstSin = 0, worstCos = 0, worstTan = 0;
  for (int i = -40000; i <= 40000; ++i) {
    double x = i / 40000.0 * 50; // beyond one period both ways
    worstSin = std::max(worstSin, std::fabs(at(*sin.function, {{x, x, x}}) - std::sin(x)));
    worstCos = std::max(worstCos, std::fabs(at(*cos.function, {{x, x, x}}) - std::cos(x)));
    double y = i / 40000.0 * 1.5; // tan, away from its poles, relative
    worstTan = std::max(worstTan, std::fabs(at(*tan.function, {{y, y, y}}) - std::tan(y)) / std::max(1.0, std::fabs(std::tan(y))));
  }
  INFO("sin " << worstSin << ", cos " << worstCos << ", tan " << worstTan);
  CHECK(worstSin <= 1e-8);
  CHECK(worstCos <= 1e-8);
  CHECK(worstTan <= 1e-8);
  WARN("precise-math: sin " << worstSin << ", cos " << worstCos << ", tan (relative above 1) " << worstTan);
  CHECK(at(*sin.function, {{0, 0, 0}}) == 0);
  CHECK(at(*cos.function, {{0, 0, 0}}) == 1);
  // The points a renderer meets: exact or within rounding.
  CHECK(at(*acos.function, {{1, 1, 1}}) == 0);
  CHECK(std::fabs(at(*acos.function, {{-1, -1, -1}}) - M_PI) <= 1e-15);
  CHECK(at(*atan.function, {{0, 0, 0}}) == 0);
  CHECK(std::fabs(at(*atan.function, {{INFINITY, INFINITY, INFINITY}}) - M_PI / 2) <= 1e-15);
  CHECK(at(*atan2.function, {{0, 0, 0}, {0, 0, 0}}) == 0);
  CHECK(std::isnan(at(*acos.function, {{1.5, 1.5, 1.5}})));
}
