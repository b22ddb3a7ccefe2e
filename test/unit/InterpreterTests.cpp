// The reference interpreter against values computed by hand.
#include "TestHelpers.h"
#include <catch2/catch.hpp>
#include <cmath>

using namespace brdf;
using namespace brdf::test;

static Compiled example(const char *relative) {
  Compiled c = compile(readFile(std::string(BRDF_SOURCE_DIR "/examples/") + relative), relative);
  REQUIRE(c.function);
  return c;
}

TEST_CASE("interpreter: the paper's Lambert, d = L dot(N, I)", "[eval]") {
  Compiled c = example("paper/lambert.brdf");
  // L = 1 (implicit); d = cos(theta_i).
  for (double theta : {0.0, 30.0, 60.0, 89.0}) {
    Vec3d v = evaluateAt(*c.function, unitVector(theta, 40), unitVector(10, 0));
    double expected = std::cos(theta * M_PI / 180);
    for (double channel : v)
      CHECK(relativelyClose(channel, expected, 1e-12));
  }
  // At 60 degrees the cosine is exactly 1/2 (to rounding).
  CHECK(relativelyClose(evaluateAt(*c.function, {std::sqrt(3.0) / 2, 0, 0.5}, {0, 0, 1})[0], 0.5, 1e-15));
}

TEST_CASE("interpreter: the paper's Blinn-Phong with declared parameters", "[eval]") {
  Compiled c = example("paper/blinn-phong-params.brdf");
  const double kd[3] = {0.8, 0.3, 0.2}, ks = 0.5;
  SECTION("mirror configuration: H = N, so s = 1") {
    double s30 = 0.5, c30 = std::sqrt(3.0) / 2;
    Vec3d v = evaluateAt(*c.function, {s30, 0, c30}, {-s30, 0, c30});
    for (int k = 0; k < 3; ++k)
      CHECK(relativelyClose(v[k], kd[k] * c30 + ks * 1.0, 1e-12));
  }
  SECTION("light at the normal, eye at 60 degrees: N.H = cos 30, s = (3/4)^16") {
    double s60 = std::sqrt(3.0) / 2;
    Vec3d v = evaluateAt(*c.function, {0, 0, 1}, {-s60, 0, 0.5});
    double s = 43046721.0 / 4294967296.0; // (3/4)^16, by hand
    for (int k = 0; k < 3; ++k)
      CHECK(relativelyClose(v[k], kd[k] * 1.0 + ks * s, 1e-12));
  }
  SECTION("light below the horizon: the diffuse term clamps to 0") {
    Vec3d v = evaluateAt(*c.function, {0.6, 0, -0.8}, {0, 0, 1});
    // H = normalize((0.6, 0, 0.2)) so N.H = 0.2 / sqrt(0.4).
    double nh = 0.2 / std::sqrt(0.4);
    for (int k = 0; k < 3; ++k)
      CHECK(relativelyClose(v[k], ks * std::pow(nh, 32), 1e-12));
  }
}

TEST_CASE("interpreter: builtin vectors in the local frame", "[eval]") {
  Vec3d wi = unitVector(40, 30), wo = unitVector(70, 250);
  Compiled c = compile("R[0] + 10 * R[1] + 100 * R[2] + 1000 * H[2] + 10000 * dot(T, B)\n");
  REQUIRE(c.function);
  Vec3d h = {wi[0] + wo[0], wi[1] + wo[1], wi[2] + wo[2]};
  double length = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
  // R = 2 (N.I) N - I.
  double expected = -wi[0] - 10 * wi[1] + 100 * wi[2] + 1000 * h[2] / length;
  CHECK(relativelyClose(evaluateAt(*c.function, wi, wo)[0], expected, 1e-12));
}

TEST_CASE("interpreter: GLSL meanings of the extension functions", "[eval]") {
  struct Case {
    const char *source;
    double expected;
  };
  const Case cases[] = {
      {"fract(-1.25)", 0.75},
      {"sign(-3) + sign(0) * 10", -1},
      {"step(0.5, 0.4) + 10 * step(0.5, 0.5)", 10},
      {"smoothstep(0, 2, 0.5)", 0.15625},
      {"mix(2, 4, 0.25)", 2.5},
      {"clamp(5, 0, 1) + saturate(-2)", 1},
      {"atan2(1, -1)", 3 * M_PI / 4},
      {"exp2(3) + log2(8) + log(1)", 11},
      {"inversesqrt(4)", 0.5},
      {"1 < 2 && 2 <= 2 && !(3 == 4) && (0 || 5 != 5) == 0", 1},
      {"0.5 > 1 ? 7 : 9", 9},
      {"length(cross(T, B) * 3)", 3},
      {"fresnel(0.04, 0.5)", 0.04 + 0.96 * 0.03125},
      {"-2^2", -4},
      {"2^3^2", 512},
      {"min(1, 2) + max(1, 2) + abs(-1) + floor(1.5) + ceil(1.5)", 7},
      {"sqrt(16) + pow(2, 10) + exp(0) + sin(0) + cos(0) + tan(0) + asin(1) * 0 + acos(1) + atan(0)", 1030},
  };
  for (const Case &k : cases) {
    INFO(k.source);
    Compiled c = compile(std::string(k.source) + "\n");
    REQUIRE(c.function);
    CHECK(relativelyClose(evaluateAt(*c.function, {0, 0, 1}, {0, 0, 1})[0], k.expected, 1e-12));
  }
}

TEST_CASE("interpreter: undefined points give IEEE NaN and Inf", "[eval]") {
  Compiled c = compile("1 / dot(N, O)\n");
  REQUIRE(c.function);
  CHECK(std::isinf(evaluateAt(*c.function, {0, 0, 1}, {1, 0, 0})[0]));
  Compiled h = compile("H[2]\n");
  CHECK(std::isnan(evaluateAt(*h.function, {0, 0, 1}, {0, 0, -1})[0])); // I = -O: H undefined
}

TEST_CASE("interpreter: float and long double evaluate the same program", "[eval]") {
  Compiled c = example("ggx.brdf");
  Interpreter<float> f(*c.function);
  Interpreter<long double> ld(*c.function);
  Vec3d wi = unitVector(30, 0), wo = unitVector(45, 160);
  Vec3d d = evaluateAt(*c.function, wi, wo);
  auto vf = f.evaluate({float(wi[0]), float(wi[1]), float(wi[2])}, {float(wo[0]), float(wo[1]), float(wo[2])},
                       defaultParamValues(*c.function));
  auto vl = ld.evaluate({wi[0], wi[1], wi[2]}, {wo[0], wo[1], wo[2]}, defaultParamValues(*c.function));
  CHECK(relativelyClose(vf[0], d[0], 1e-5));
  CHECK(relativelyClose(double(vl[0]), d[0], 1e-13));
}
