// The polynomial approximations the approx pass may substitute, with the
// error of each written next to it. One table serves the interpreter (so
// brdf-check measures what the targets compute), the C++ target (which
// prints these coefficients) and the approx pass (which budgets with the
// errors). Fitted by a Remez exchange in double (utils/fit-approximations.py);
// the error is the maximum over 200 001 equispaced points of the interval,
// rounded up.
//
//   approx_exp2(x, d): x clamped to [-126, 127], 2^x = 2^floor(x) * p_d(f),
//     f = x - floor(x) in [0, 1); the relative error is that of p_d on [1, 2].
//   approx_log2(x, d): x raised to at least 2^-126 (and so positive),
//     x = m 2^e with m in [1, 2): log2 x = e + q_d(m - 1); the error is absolute.
#pragma once
#include <algorithm>
#include <cmath>
#include <span>

namespace brdf {

struct PolynomialApproximation {
  unsigned degree;
  double maxError; // relative for exp2, absolute for log2
  double coefficients[9]; // c0 + c1 t + ... (degree + 1 used)
};

inline constexpr PolynomialApproximation kExp2Approximations[] = {
    {2, 2.48e-3, {1.0024760563939277, 0.65104678036084163, 0.34400110685130308}},
    {3, 1.07e-4, {0.99989296565188479, 0.69645739498673631, 0.22433836480620009, 0.079204240207063611}},
    {4, 3.71e-6, {1.0000037044658783, 0.6929661226597551, 0.24163844573363816, 0.051690358192508869,
                  0.013697664482341514}},
    {5, 1.07e-7, {0.9999998931108286, 0.69315475247520886, 0.24013971109023191, 0.055866246306331434,
                  0.008942828981825926, 0.001896461146401838}},
    {6, 2.65e-9, {1.0000000026442721, 0.69314692456439952, 0.24023055018748271, 0.055480220997840619,
                  0.0096849763214172085, 0.0012384303502299728, 0.00021889229008576906}},
    {7, 5.73e-11, {0.99999999994275235, 0.69314718781835949, 0.24022635604036202, 0.055505302350562072,
                   0.0096135061027691083, 0.0013430245188056386, 0.00014296241948663583, 2.1660749655085054e-05}},
};

inline constexpr PolynomialApproximation kLog2Approximations[] = {
    {2, 4.94e-3, {0.0049397599472272447, 1.3349689130838827, -0.34484843297833712}},
    {3, 6.38e-4, {0.00063711728474112356, 1.4188802113925905, -0.57712891415762768, 0.15824870276503725}},
    {4, 8.76e-5, {8.7591922217358179e-05, 1.4377043864393029, -0.67494289158346465, 0.31867913000859199,
                  -0.08161580870886502}},
    {5, 1.26e-5, {1.2538744565130695e-05, 1.441684557041589, -0.70799265126833499, 0.41363011973546415,
                  -0.19219563580644242, 0.044873610297724298}},
    {6, 1.85e-6, {1.8456865660008402e-06, 1.4424953159296963, -0.71779107607979609, 0.45652165957835916,
                  -0.27654073883919905, 0.12100223656016383, -0.02569108852235617}},
    {7, 2.78e-7, {2.7728948633157767e-07, 1.4426562643116596, -0.72045303394485005, 0.47289792343290848,
                  -0.32425392217654397, 0.19208953734103348, -0.078062128141428544, 0.015125359177221073}},
    {8, 4.24e-8, {4.2314408826307403e-08, 1.4426876157122819, -0.72113220388414911, 0.47846422353960916,
                  -0.34654856387585403, 0.24041024166217276, -0.13592692713487356, 0.051134437271485728,
                  -0.0090889079194904215}},
};

// The exp2 (or log2) polynomial of that degree, or null.
inline const PolynomialApproximation *findApproximation(bool exp2, unsigned degree) {
  std::span<const PolynomialApproximation> table =
      exp2 ? std::span<const PolynomialApproximation>(kExp2Approximations) : std::span<const PolynomialApproximation>(kLog2Approximations);
  for (const PolynomialApproximation &a : table)
    if (a.degree == degree)
      return &a;
  return nullptr;
}

template <class Real> Real evaluatePolynomial(const PolynomialApproximation &a, Real t) {
  Real p = Real(a.coefficients[a.degree]);
  for (unsigned k = a.degree; k-- > 0;)
    p = p * t + Real(a.coefficients[k]);
  return p;
}

template <class Real> Real approxExp2(Real x, const PolynomialApproximation &a) {
  // NaN in, NaN out, as exp2: std::clamp lets NaN through, and int(NaN)
  // below would be undefined.
  if (std::isnan(x))
    return x;
  x = std::clamp(x, Real(-126), Real(127));
  Real n = std::floor(x);
  return std::ldexp(evaluatePolynomial(a, x - n), int(n));
}

template <class Real> Real approxLog2(Real x, const PolynomialApproximation &a) {
  x = std::max(x, Real(0x1p-126));
  int e = 0;
  Real m = std::frexp(x, &e) * Real(2); // [1, 2)
  return Real(e - 1) + evaluatePolynomial(a, m - Real(1));
}

} // namespace brdf
