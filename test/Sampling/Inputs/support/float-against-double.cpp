// eval<float> against eval<double> of a generated header (BRDF_HEADER, in
// namespace brdf::BRDF_NS) at random directions and parameter values in
// range: prints the worst relative error where the value exceeds 1e-3.
#include BRDF_HEADER
#include <cmath>
#include <cstdio>
#include <random>
int main() {
  namespace b = brdf::BRDF_NS;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  double worst = 0;
  for (int k = 0; k < 200000; ++k) {
    b::Params p;
    BRDF_RANDOMISE(p, u(rng));
    double t1 = std::acos(u(rng)), t2 = std::acos(u(rng)), f1 = 6.283185 * u(rng), f2 = 6.283185 * u(rng);
    double wi[3] = {std::sin(t1) * std::cos(f1), std::sin(t1) * std::sin(f1), std::cos(t1)};
    double wo[3] = {std::sin(t2) * std::cos(f2), std::sin(t2) * std::sin(f2), std::cos(t2)};
    float wif[3] = {float(wi[0]), float(wi[1]), float(wi[2])}, wof[3] = {float(wo[0]), float(wo[1]), float(wo[2])};
    double d[3];
    float f[3];
    b::eval<double>(wi, wo, p, d);
    b::eval<float>(wif, wof, p, f);
    if (d[0] > 1e-3)
      worst = std::max(worst, std::fabs(f[0] - d[0]) / d[0]);
  }
  std::printf("worst relative %.3g\n", worst);
  return worst < 1e-3 ? 0 : 1;
}
