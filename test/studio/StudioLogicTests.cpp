// brdf-studio's logic without Qt (lib/Studio): slider mapping, debouncing,
// parameter values across recompiles, presets, the session's last good
// build, and the brdf-render command it hands out.
#include "brdf/Arcball.h"
#include "brdf/Debouncer.h"
#include "brdf/SliderMapping.h"
#include "brdf/StudioSession.h"
#include <catch2/catch.hpp>
#include <cmath>

using namespace brdf;
using namespace std::chrono_literals;

TEST_CASE("slider: a linear range maps its ends exactly and its middle in the middle") {
  SliderMapping m(0, 1, 1000);
  CHECK_FALSE(m.logarithmic());
  CHECK(m.value(0) == 0.0);
  CHECK(m.value(1000) == 1.0);
  CHECK(m.value(500) == Approx(0.5));
  CHECK(m.position(0.25) == 250);
  CHECK(m.position(-3) == 0);
  CHECK(m.position(7) == 1000);
  CHECK(m.position(std::nan("")) == 0);
}

TEST_CASE("slider: two decades or more are logarithmic, with exact ends") {
  SliderMapping m(1, 1000, 999);
  CHECK(m.logarithmic());
  CHECK(m.value(0) == 1.0);
  CHECK(m.value(999) == 1000.0);
  CHECK(m.value(333) == Approx(10).epsilon(1e-12)); // a third of the travel per decade
  CHECK(m.value(666) == Approx(100).epsilon(1e-12));
  CHECK(m.position(32) == int(std::lround(std::log(32) / std::log(1000) * 999)));
  for (int p : {0, 1, 17, 500, 998, 999})
    CHECK(m.position(m.value(p)) == p); // the mapping round-trips
  CHECK_FALSE(SliderMapping(0.02, 1).logarithmic()); // 50x: under two decades
  CHECK(SliderMapping(0.01, 1).logarithmic());
  CHECK_FALSE(SliderMapping(0, 1000).logarithmic()); // 0 has no logarithm
  CHECK_FALSE(spansTwoDecades(-1, 1000));
}

TEST_CASE("slider: an undeclared range is made around the default") {
  CHECK(sliderRangeFor(0.5, nullptr) == std::pair{0.0, 1.0});
  CHECK(sliderRangeFor(32, nullptr) == std::pair{0.0, 64.0});
  CHECK(sliderRangeFor(-2, nullptr) == std::pair{-4.0, 4.0});
  std::pair declared{1.0, 1000.0};
  CHECK(sliderRangeFor(32, &declared) == declared);
}

TEST_CASE("debounce: fires once, after the input has been quiet for the delay") {
  Debouncer d(250ms);
  auto t0 = Debouncer::Clock::time_point{} + 10s;
  CHECK_FALSE(d.fire(t0)); // not armed
  d.poke(t0);
  CHECK(d.deadline() == t0 + 250ms);
  CHECK_FALSE(d.fire(t0 + 249ms));
  d.poke(t0 + 200ms); // typing goes on: the deadline moves
  CHECK_FALSE(d.fire(t0 + 300ms));
  CHECK(d.fire(t0 + 450ms));
  CHECK_FALSE(d.fire(t0 + 451ms)); // once
  CHECK_FALSE(d.deadline());
}

static const char *kSource = "param kd: color = rgb(0.5, 0.5, 0.5)\nparam ks = 0.5 in [0, 1]\n"
                             "param c = 32 in [1, 1000]\nkd / pi + ks * pow(max(dot(N, H), 0), c)\n";

TEST_CASE("session: values persist across recompiles while the name and kind persist") {
  StudioSession session;
  REQUIRE(session.compile(kSource, "a.brdf").ok);
  session.values()[1] = {0.9, 0, 0}; // ks
  session.values()[2] = {100, 0, 0}; // c
  // c becomes a colour, ks moves to the end, kd goes, roughness arrives.
  const char *next = "param c: color = rgb(1, 1, 1)\nparam roughness = 0.3\nparam ks = 0.5 in [0, 1]\n"
                     "c / pi + ks * roughness\n";
  REQUIRE(session.compile(next, "a.brdf").ok);
  REQUIRE(session.values().size() == 3);
  CHECK(session.values()[0] == Vec3d{1, 1, 1});   // c: a colour now, its default
  CHECK(session.values()[1][0] == 0.3);           // roughness: new, its default
  CHECK(session.values()[2][0] == 0.9);           // ks: kept, at its new place
  CHECK(session.buildNumber() == 2);
}

TEST_CASE("session: a formula with errors keeps the last good build") {
  StudioSession session;
  REQUIRE(session.compile(kSource, "a.brdf").ok);
  std::string goodFragment = session.glsl().fragment;
  StudioAttempt bad = session.compile("param ks = 0.5\nks * dot(N, Q)\n", "a.brdf");
  CHECK_FALSE(bad.ok);
  REQUIRE(bad.diagnostics.hasErrors());
  CHECK(bad.diagnostics.all()[0].line() == 2);
  CHECK(session.stale());
  CHECK(session.hasBuild());
  CHECK(session.glsl().fragment == goodFragment);
  CHECK(session.buildNumber() == 1);
  REQUIRE(session.compile(kSource, "a.brdf").ok);
  CHECK_FALSE(session.stale());
}

TEST_CASE("session: the -O level changes the code, never the interface") {
  StudioSession session("-O0");
  REQUIRE(session.compile(kSource, "a.brdf").ok);
  Expected<std::string> o0 = session.code("ir");
  REQUIRE(session.setLevel("-O2").ok);
  Expected<std::string> o2 = session.code("ir");
  REQUIRE(o0);
  REQUIRE(o2);
  CHECK(*o0 != *o2);
  CHECK(session.function().params.size() == 3);
  for (const char *pane : {"glsl.frag", "glsl.vert", "hlsl.ps", "hlsl.vs", "cpp", "unity", "unreal.ush", "unreal.node"}) {
    Expected<std::string> code = session.code(pane);
    REQUIRE(code);
    CHECK_FALSE(code->empty());
  }
  Expected<std::string> unknown = session.code("wgsl");
  CHECK_FALSE(unknown);
  CHECK(unknown.error() == "unknown code pane 'wgsl'");
}

TEST_CASE("presets: written as a scene material, read back all or nothing") {
  StudioSession session;
  REQUIRE(session.compile("param kd: color = rgb(0.5, 0.5, 0.5)\nparam ks = 0.5\nparam metal: bool = false\n"
                          "kd * ks\n",
                          "p.brdf")
              .ok);
  session.values() = {{0.25, 0.5, 1}, {0.125, 0, 0}, {1, 0, 0}};
  std::string json = presetJson(session.function(), session.values(), "p.brdf");
  CHECK(json.find("\"brdf\": \"p.brdf\"") != std::string::npos);
  CHECK(json.find("\"metal\": true") != std::string::npos);
  std::vector<Vec3d> values = defaultParamValues(session.function());
  CHECK(applyPreset(session.function(), json, values).error() == "");
  CHECK(values == session.values());
  std::vector<Vec3d> before = values;
  CHECK(applyPreset(session.function(), R"({"bind": {"ks": 0.9, "rough": 1}})", values).error() ==
        "the preset sets 'rough', which this BRDF does not declare");
  CHECK(applyPreset(session.function(), R"({"bind": {"ks": [1, 2, 3]}})", values).error() == "the preset's 'ks' is not a number");
  CHECK(applyPreset(session.function(), R"({"bind": {"metal": 2}})", values).error() ==
        "the preset's 'metal' is not a bool: true or false");
  CHECK(applyPreset(session.function(), "not json", values).error() == "the preset is not a JSON object");
  // The ranges and finiteness --bind and scene files check (found by fuzz-binding's oracle).
  CHECK(applyPreset(session.function(), R"({"bind": {"ks": 1e999}})", values).error() ==
        "the preset is not a JSON object");
  StudioSession ranged;
  REQUIRE(ranged.compile("param r = 0.5 in [0, 1]\nr * N.I\n", "r.brdf").ok);
  std::vector<Vec3d> rangedValues = defaultParamValues(ranged.function());
  CHECK(applyPreset(ranged.function(), R"({"bind": {"r": 2}})", rangedValues).error() ==
        "the preset's 'r': 2 is outside the range [0, 1] of parameter 'r'");
  CHECK(rangedValues[0][0] == 0.5);
  CHECK(values == before); // nothing applied
  CHECK(applyPreset(session.function(), R"({"bind": {"kd": 0.5}})", values).error() == "");
  CHECK(values[0] == Vec3d{0.5, 0.5, 0.5}); // a number is a grey, as in scene files
}

TEST_CASE("session: the brdf-render command names every setting and parameter") {
  StudioSession session;
  REQUIRE(session.compile(kSource, "a.brdf").ok);
  RenderSettings s;
  s.width = 300;
  s.height = 200;
  s.lightIntensity = 3.14159265f;
  s.rotation = {0.5f, 0.5f, 0.5f, 0.5f};
  session.values()[2] = {64, 0, 0};
  std::string command = session.renderCommand(s, "a.brdf", "out.png");
  CHECK(command.find("brdf-render --backend=gl -O2 --size=300x200 --light=2.5,3,4 --camera=0,0,3.20000005") == 0);
  CHECK(command.find("--rotation=0.5,0.5,0.5,0.5") != std::string::npos);
  CHECK(command.find("--param kd=0.5,0.5,0.5 --param ks=0.5 --param c=64 a.brdf -o out.png") != std::string::npos);
}

TEST_CASE("arcball: a drag across the centre turns the mesh about the view's up axis") {
  // From the default camera (+z), dragging right turns about +y.
  Quaternion q = arcballRotation(-0.5f, 0, 0.5f, 0, {0, 0, 3.2f});
  CHECK(q[2] > 0.2f);
  CHECK(std::fabs(q[1]) < 1e-6f);
  CHECK(std::fabs(q[3]) < 1e-6f);
  CHECK(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3] == Approx(1));
  Quaternion none = arcballRotation(0.3f, 0.3f, 0.3f, 0.3f, {0, 0, 3.2f});
  CHECK(none == Quaternion{1, 0, 0, 0});
  Quaternion twice = compose(q, q);
  CHECK(twice[0] == Approx(q[0] * q[0] - q[2] * q[2])); // double the angle about the same axis
}

TEST_CASE("light drag: keeps the distance, turns about +y, stays off the poles") {
  std::array<float, 3> light{0, 0, 5};
  std::array<float, 3> turned = dragLight(light, 1.0f, 0); // half the width: a quarter turn
  CHECK(turned[0] == Approx(5).margin(1e-5));
  CHECK(turned[2] == Approx(0).margin(1e-5));
  std::array<float, 3> up = dragLight(light, 0, 100);
  CHECK(up[1] < 5);
  CHECK(up[1] == Approx(5 * std::sin(89 * 3.14159265 / 180)).epsilon(1e-5));
  CHECK(std::sqrt(up[0] * up[0] + up[1] * up[1] + up[2] * up[2]) == Approx(5));
}
