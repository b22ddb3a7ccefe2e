// Five BRDFs from papers that examples/ does not hold, written as the papers
// print them (e, |v|, ·, ², √, π, Greek names, parameters A B C,
// if-then-else, a comparison chain; products keep their '*': the language
// has no implicit multiplication), each against the same formula computed by hand in double at
// pairs of directions: the notation means what the papers mean (issue
// #31's acceptance test). None may become an implicit parameter.
#include "TestHelpers.h"
#include "brdf/WarningPolicy.h"
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <numbers>

using namespace brdf;
using namespace brdf::test;

namespace {

constexpr double kPi = std::numbers::pi;

struct V {
  double x, y, z;
};
V add(V a, V b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V sub(V a, V b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V scale(V a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(V a, V b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double len(V a) { return std::sqrt(dot(a, a)); }
V unit(V a) { return scale(a, 1 / len(a)); }
double schlick(double f0, double c) { return f0 + (1 - f0) * std::pow(1 - c, 5); }

struct Paper {
  const char *name;
  const char *source;
  std::function<double(V i, V o)> byHand;
};

const V kN{0, 0, 1}, kT{1, 0, 0}, kB{0, 1, 0};

std::vector<Paper> papers() {
  return {
      {"Kelemen & Szirmay-Kalos 2001: Beckmann D, Schlick F, 1/|L+V|^2",
       "param m = 0.3 in [0.05, 1]\n"
       "param f0 = 0.04 in [0, 1]\n"
       "t2 = (1 - (N·H)²) / (N·H)²          # tan² of theta_h\n"
       "D = e^(-t2 / m²) / (π * m² * (N·H)^4)\n"
       "D * fresnel(f0, I·H) / |I + O|²\n",
       [](V i, V o) {
         V h = unit(add(i, o));
         double nh = h.z, m = 0.3, t2 = (1 - nh * nh) / (nh * nh);
         double d = std::exp(-t2 / (m * m)) / (kPi * m * m * std::pow(nh, 4));
         return d * schlick(0.04, dot(i, h)) / dot(add(i, o), add(i, o));
       }},
      {"Löw et al. 2012: the ABC model's S(f) = A / (1 + B f^2)^C, f = |H - N|",
       "@allow shadow-builtin                # the paper's B\n"
       "param A = 2 in [0, 100]\n"
       "param B = 40 in [0, 10000]\n"
       "param C = 0.8 in [0, 10]\n"
       "param f0 = 0.04 in [0, 1]\n"
       "S = A / (1 + B * |H - N|²)^C\n"
       "S * fresnel(f0, I·H) / (4 * (N·I) * (N·O))\n",
       [](V i, V o) {
         V h = unit(add(i, o));
         double f = len(sub(h, kN));
         double s = 2 / std::pow(1 + 40 * f * f, 0.8);
         return s * schlick(0.04, dot(i, h)) / (4 * i.z * o.z);
       }},
      {"Schlick 1994: Z(t) with G(v) = v / (r - r v + v)",
       "param r = 0.2 in [0.001, 1]\n"
       "t = N·H\n"
       "Z = r / (1 + r * t² - t²)²\n"
       "G(v) = v / (r - r * v + v)\n"
       "Z * G(N·I) * G(N·O) / (4 * π * (N·I) * (N·O))\n",
       [](V i, V o) {
         double r = 0.2, t = unit(add(i, o)).z;
         double z = r / std::pow(1 + r * t * t - t * t, 2);
         auto g = [&](double v) { return v / (r - r * v + v); };
         return z * g(i.z) * g(o.z) / (4 * kPi * i.z * o.z);
       }},
      {"Ashikhmin & Shirley 2000: the anisotropic lobe, exponent over 1 - (N.H)^2",
       "param nu = 10 in [1, 10000]\n"
       "param nv = 1000 in [1, 10000]\n"
       "param Rs = 0.05 in [0, 1]\n"
       "k = (nu * (H·T)² + nv * (H·B)²) / (1 - (N·H)²)\n"
       "√((nu + 1) * (nv + 1)) / (8 * π) * (N·H)^k / ((I·H) * max(N·I, N·O)) * fresnel(Rs, I·H)\n",
       [](V i, V o) {
         V h = unit(add(i, o));
         double nh = h.z, ht = dot(h, kT), hb = dot(h, kB);
         double k = (10 * ht * ht + 1000 * hb * hb) / (1 - nh * nh);
         return std::sqrt(11.0 * 1001.0) / (8 * kPi) * std::pow(nh, k) / (dot(i, h) * std::max(i.z, o.z)) *
                schlick(0.05, dot(i, h));
       }},
      {"Oren & Nayar 1994: the full model, C1 C2 C3 and the interreflection term",
       "param rho = 0.8 in [0, 1]\n"
       "param sigma = 0.5 in [0, 1.5]\n"
       "s2 = sigma²\n"
       "θi = acos(N·I)\n"
       "θo = acos(N·O)\n"
       "α = max(θi, θo)\n"
       "β = min(θi, θo)\n"
       "pi_ = I - N * (N·I)\n"
       "po = O - N * (N·O)\n"
       "cosφ = if 0 < |pi_| * |po| then dot(pi_, po) / (|pi_| * |po|) else 0\n"
       "C1 = 1 - 0.5 * s2 / (s2 + 0.33)\n"
       "C2 = 0.45 * s2 / (s2 + 0.09) * (if cosφ >= 0 then sin(α) else sin(α) - (2 * β / π)³)\n"
       "C3 = 0.125 * s2 / (s2 + 0.09) * (4 * α * β / π²)²\n"
       "L1 = rho / π * (C1 + cosφ * C2 * tan(β) + (1 - |cosφ|) * C3 * tan((α + β) / 2))\n"
       "L2 = 0.17 * rho² / π * s2 / (s2 + 0.13) * (1 - cosφ * (2 * β / π)²)\n"
       "L1 + L2\n",
       [](V i, V o) {
         double s2 = 0.25, rho = 0.8;
         double ti = std::acos(i.z), to = std::acos(o.z), a = std::max(ti, to), b = std::min(ti, to);
         V pi_ = sub(i, scale(kN, i.z)), po = sub(o, scale(kN, o.z));
         double lp = len(pi_) * len(po), cp = lp > 0 ? dot(pi_, po) / lp : 0;
         double c1 = 1 - 0.5 * s2 / (s2 + 0.33);
         double c2 = 0.45 * s2 / (s2 + 0.09) * (cp >= 0 ? std::sin(a) : std::sin(a) - std::pow(2 * b / kPi, 3));
         double c3 = 0.125 * s2 / (s2 + 0.09) * std::pow(4 * a * b / (kPi * kPi), 2);
         double l1 = rho / kPi * (c1 + cp * c2 * std::tan(b) + (1 - std::fabs(cp)) * c3 * std::tan((a + b) / 2));
         double l2 = 0.17 * rho * rho / kPi * s2 / (s2 + 0.13) * (1 - cp * std::pow(2 * b / kPi, 2));
         return l1 + l2;
       }},
  };
}

} // namespace

TEST_CASE("v1.2: five papers' BRDFs, written as printed, mean what the papers mean", "[sema][v1.2][papers]") {
  const std::vector<std::pair<Vec3d, Vec3d>> pairs = {
      {unitVector(30, 0), unitVector(45, 160)},
      {unitVector(10, 40), unitVector(12, 215)},
      {unitVector(60, 300), unitVector(55, 130)},
      {unitVector(75, 90), unitVector(20, 250)},
  };
  for (const Paper &paper : papers()) {
    INFO(paper.name << "\n" << paper.source);
    Compiled c = compile(paper.source);
    INFO(c.messages);
    REQUIRE(c.function);
    for (const Diagnostic &d : c.diags->diagnostics())
      CHECK(d.warning != Warning::ImplicitParameter);
    for (const auto &[wi, wo] : pairs) {
      double got = evaluateAt(*c.function, wi, wo)[0];
      double want = paper.byHand({wi[0], wi[1], wi[2]}, {wo[0], wo[1], wo[2]});
      INFO("at I = (" << wi[0] << ", " << wi[1] << ", " << wi[2] << "), O = (" << wo[0] << ", " << wo[1] << ", "
                      << wo[2] << "): " << got << " against " << want);
      CHECK(std::isfinite(want));
      CHECK(relativelyClose(got, want, 1e-12));
    }
  }
}
