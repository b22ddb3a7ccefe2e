// The helpers the Eval column of Opcodes.def is written with: one lane of
// an operation, in the precision Real. The interpreter, constant folding
// and the range analysis evaluate the rows through these, so no two of them
// can disagree on what an operation means.
#pragma once
#include "brdf/Approximations.h"
#include <cmath>

namespace brdf::semantics {

template <class Real> Real truth(bool b) { return b ? Real(1) : Real(0); }
template <class Real> Real sign(Real a) { return a > 0 ? Real(1) : a < 0 ? Real(-1) : Real(0); }
template <class Real> Real saturate(Real a) { return a < 0 ? Real(0) : a > 1 ? Real(1) : a; }
// GLSL's smoothstep: the Hermite cubic of the clamped ramp.
template <class Real> Real smoothstep(Real e0, Real e1, Real x) {
  Real t = saturate((x - e0) / (e1 - e0));
  return t * t * (Real(3) - Real(2) * t);
}
// The approx pass's polynomials of degree `degree`; NaN for a degree the
// catalogue does not have (the verifier reports it).
template <class Real> Real approxExp2(Real a, unsigned degree) {
  const PolynomialApproximation *p = findApproximation(true, degree);
  return p ? brdf::approxExp2(a, *p) : Real(NAN);
}
template <class Real> Real approxLog2(Real a, unsigned degree) {
  const PolynomialApproximation *p = findApproximation(false, degree);
  return p ? brdf::approxLog2(a, *p) : Real(NAN);
}

} // namespace brdf::semantics
