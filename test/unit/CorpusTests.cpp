// The example BRDFs against their papers' closed forms, written out here
// independently of the compiler, at three or more configurations each, to
// 1e-9 relative.
#include "TestHelpers.h"
#include <catch2/catch.hpp>

using namespace brdf;
using namespace brdf::test;

namespace {
struct Frame {
  Vec3d wi, wo, h;
  double ci, co, ch, oh;
};
Frame frame(double ti, double pi, double to, double po) {
  Frame f;
  f.wi = unitVector(ti, pi);
  f.wo = unitVector(to, po);
  Vec3d s{f.wi[0] + f.wo[0], f.wi[1] + f.wo[1], f.wi[2] + f.wo[2]};
  double l = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  f.h = {s[0] / l, s[1] / l, s[2] / l};
  f.ci = f.wi[2];
  f.co = f.wo[2];
  f.ch = f.h[2];
  f.oh = f.wo[0] * f.h[0] + f.wo[1] * f.h[1] + f.wo[2] * f.h[2];
  return f;
}
const double configurations[][4] = {{30, 0, 45, 180}, {10, 40, 70, 300}, {60, 90, 20, 250}, {5, 0, 5, 180}};

void checkExample(const char *file, const std::function<Vec3d(const Frame &)> &closedForm) {
  Compiled c = compile(readFile(std::string(BRDF_SOURCE_DIR "/examples/") + file), file);
  REQUIRE(c.function);
  for (const auto &k : configurations) {
    Frame f = frame(k[0], k[1], k[2], k[3]);
    Vec3d got = evaluateAt(*c.function, f.wi, f.wo), want = closedForm(f);
    INFO(file << " at theta_i " << k[0] << " phi_i " << k[1] << " theta_o " << k[2] << " phi_o " << k[3]);
    for (int ch = 0; ch < 3; ++ch)
      CHECK(relativelyClose(got[size_t(ch)], want[size_t(ch)], 1e-9));
  }
}
} // namespace

TEST_CASE("corpus: Phong", "[corpus]") {
  checkExample("phong.brdf", [](const Frame &f) {
    Vec3d r{-f.wi[0], -f.wi[1], f.wi[2]}; // the mirror direction of wi about +z
    double ro = std::max(0.0, r[0] * f.wo[0] + r[1] * f.wo[1] + r[2] * f.wo[2]);
    double kd[3] = {0.5, 0.4, 0.3};
    Vec3d v;
    for (int c = 0; c < 3; ++c)
      v[size_t(c)] = kd[c] / M_PI + 0.3 * std::pow(ro, 20);
    return v;
  });
}

TEST_CASE("corpus: Oren-Nayar", "[corpus]") {
  checkExample("oren-nayar.brdf", [](const Frame &f) {
    double s2 = 0.25, A = 1 - 0.5 * s2 / (s2 + 0.33), B = 0.45 * s2 / (s2 + 0.09);
    double ti = std::acos(f.ci), to = std::acos(f.co);
    double alpha = std::max(ti, to), beta = std::min(ti, to);
    double phiI = std::atan2(f.wi[1], f.wi[0]), phiO = std::atan2(f.wo[1], f.wo[0]);
    double rho[3] = {0.8, 0.6, 0.5};
    Vec3d v;
    for (int c = 0; c < 3; ++c)
      v[size_t(c)] = rho[c] / M_PI * (A + B * std::max(0.0, std::cos(phiI - phiO)) * std::sin(alpha) * std::tan(beta));
    return v;
  });
}

TEST_CASE("corpus: Minnaert", "[corpus]") {
  checkExample("minnaert.brdf", [](const Frame &f) {
    double v = 0.7 / M_PI * std::pow(f.ci * f.co, 0.8 - 1);
    return Vec3d{v, v, v};
  });
}

TEST_CASE("corpus: Schlick Fresnel", "[corpus]") {
  checkExample("schlick-fresnel.brdf", [](const Frame &f) {
    double f0[3] = {0.95, 0.64, 0.54};
    Vec3d v;
    for (int c = 0; c < 3; ++c)
      v[size_t(c)] = f0[c] + (1 - f0[c]) * std::pow(1 - f.oh, 5);
    return v;
  });
}

TEST_CASE("corpus: normalised Blinn-Phong", "[corpus]") {
  checkExample("blinn-phong-normalized.brdf", [](const Frame &f) {
    double kd[3] = {0.5, 0.3, 0.2};
    Vec3d v;
    for (int c = 0; c < 3; ++c)
      v[size_t(c)] = kd[c] / M_PI + 0.2 * (64 + 8) / (8 * M_PI) * std::pow(std::max(0.0, f.ch), 64);
    return v;
  });
}

TEST_CASE("corpus: GGX with height-correlated Smith", "[corpus]") {
  checkExample("ggx-height-correlated.brdf", [](const Frame &f) {
    // Heitz 2014: G2 = 1 / (1 + Lambda(i) + Lambda(o)), Lambda = (-1 + sqrt(1 + a^2 tan^2)) / 2.
    double a = 0.3, a2 = a * a;
    auto lambda = [&](double c) { return (-1 + std::sqrt(1 + a2 * (1 - c * c) / (c * c))) / 2; };
    double G2 = 1 / (1 + lambda(f.ci) + lambda(f.co));
    double D = a2 / (M_PI * std::pow(f.ch * f.ch * (a2 - 1) + 1, 2));
    double F = 0.04 + 0.96 * std::pow(1 - f.oh, 5);
    double v = D * G2 * F / (4 * f.ci * f.co);
    return Vec3d{v, v, v};
  });
}

TEST_CASE("corpus: Ward isotropic", "[corpus]") {
  checkExample("ward-isotropic.brdf", [](const Frame &f) {
    double th = std::acos(f.ch), a = 0.2;
    double spec = 0.08 * std::exp(-std::pow(std::tan(th), 2) / (a * a)) / (4 * M_PI * a * a * std::sqrt(f.ci * f.co));
    double v = 0.4 / M_PI + spec;
    return Vec3d{v, v, v};
  });
}

TEST_CASE("corpus: Burley diffuse", "[corpus]") {
  checkExample("burley-diffuse.brdf", [](const Frame &f) {
    double lh = f.wi[0] * f.h[0] + f.wi[1] * f.h[1] + f.wi[2] * f.h[2];
    double fd90 = 0.5 + 2 * 0.5 * lh * lh;
    double s = (1 + (fd90 - 1) * std::pow(1 - f.ci, 5)) * (1 + (fd90 - 1) * std::pow(1 - f.co, 5));
    double base[3] = {0.8, 0.6, 0.5};
    Vec3d v;
    for (int c = 0; c < 3; ++c)
      v[size_t(c)] = base[c] / M_PI * s;
    return v;
  });
}

TEST_CASE("corpus: Kelemen/Szirmay-Kalos", "[corpus]") {
  checkExample("kelemen.brdf", [](const Frame &f) {
    double ih = f.wi[0] * f.h[0] + f.wi[1] * f.h[1] + f.wi[2] * f.h[2], m = 0.3;
    double th = std::acos(f.ch);
    double D = std::exp(-std::pow(std::tan(th), 2) / (m * m)) / (M_PI * m * m * std::pow(f.ch, 4));
    double F = 0.04 + 0.96 * std::pow(1 - ih, 5);
    double v = 0.3 / M_PI + D * F / (4 * ih * ih);
    return Vec3d{v, v, v};
  });
}

TEST_CASE("corpus: Ashikhmin-Shirley isotropic", "[corpus]") {
  // Ashikhmin & Shirley 2000, Eq. 4 with n_u = n_v = n (the anisotropic
  // exponent collapses to n) and Schlick's F(k.h) = rs + (1 - rs)(1 - k.h)^5,
  // plus Eq. 5's coupled diffuse term.
  checkExample("ashikhmin-shirley.brdf", [](const Frame &f) {
    double rd[3] = {0.5, 0.3, 0.2}, rs = 0.1, n = 100;
    double kh = f.wi[0] * f.h[0] + f.wi[1] * f.h[1] + f.wi[2] * f.h[2];
    double fresnel = rs + (1 - rs) * std::pow(1 - kh, 5);
    double spec = (n + 1) / (8 * M_PI) * std::pow(f.ch, n) / (kh * std::max(f.ci, f.co)) * fresnel;
    Vec3d v;
    for (int c = 0; c < 3; ++c)
      v[size_t(c)] = spec + 28 * rd[c] / (23 * M_PI) * (1 - rs) * (1 - std::pow(1 - f.ci / 2, 5)) *
                                (1 - std::pow(1 - f.co / 2, 5));
    return v;
  });
}
