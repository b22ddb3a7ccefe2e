// Interval (range) analysis over the IR: for every instruction, an interval
// holding every lane's value, the vec3's length, and a lower bound on the
// magnitude. It knows what the language guarantees: builtin directions are
// unit vectors, so their dot products lie in [-1, 1]; parameters stay in
// their declared ranges; each opcode has its own result domain. Bounds are
// widened outward by float rounding, so dot(N, I) may reach 1 + 2^-20:
// that is what makes acos(dot(N, I)) need a clamp in float.
// The guard pass (lib/Transforms/Guard.cpp) asks it where an operation can
// leave its domain; the approximation budget could ask it for magnitudes.
#pragma once
#include "brdf/InstructionMap.h"
#include <cmath>

namespace brdf {

struct Interval {
  double lo = -INFINITY, hi = INFINITY;
  bool contains(double x) const { return lo <= x && x <= hi; }
  bool isPoint() const { return lo == hi; }
  double maxMagnitude() const;
};

struct ValueRange {
  Interval value;                    // every lane's value
  Interval length{0, INFINITY};      // vec3 only: the Euclidean length
  // |value| >= minMagnitude in every lane, known even where the interval
  // spans 0 (a divisor guarded by select(|y| < eps, eps, y)).
  double minMagnitude = 0;
  bool mayBeZero() const { return minMagnitude <= 0 && value.contains(0); }
};

// Under @hemisphere (the function's result is its mask, the hemisphere
// operation) every other value is seen only where N.I > 0 and N.O > 0.
// Exact: N.I or N.O, the mask's own conditions, so their float values are
// positive there too. Rounded: N.H or N.R, positive in exact arithmetic
// (H is I + O normalised, N.R = N.I), whose float value may fall a
// rounding below 0.
enum class HemisphereCosine { None, Exact, Rounded };
HemisphereCosine hemisphereCosine(const Instruction &inst, const Function &f);

// The range of `inst` from the ranges already known of the values it reads
// (its operands and, for a product such as (k * x) * x, theirs).
ValueRange transferRange(const Instruction &inst, const Function &f, const InstructionMap<ValueRange> &ranges);

// Every instruction's range, in one forward walk.
InstructionMap<ValueRange> computeRanges(const Function &f);

} // namespace brdf
