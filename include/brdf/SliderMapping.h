// How a parameter's range maps onto a slider's integer positions:
// linear, or logarithmic where the range spans two decades or more (a
// Phong exponent in [1, 1000] wants as much travel from 1 to 10 as from
// 100 to 1000). Both ends map exactly: position 0 is the range's low end
// and the last position its high end, bit for bit.
#pragma once
#include "brdf/ParameterHints.h" // spansTwoDecades: the rule the reflection's scale hint shares
#include <utility>

namespace brdf {

// A float parameter with no declared range gets one around its default:
// [0, 1] for a default in [0, 1], otherwise [0, 2|d|] or [-2|d|, 2|d|].
std::pair<double, double> sliderRangeFor(double defaultValue, const std::pair<double, double> *declared);

class SliderMapping {
public:
  SliderMapping(double lo, double hi, int steps = 1000);
  bool logarithmic() const { return logarithmic_; }
  int steps() const { return steps_; }
  double lo() const { return lo_; }
  double hi() const { return hi_; }
  // The nearest position to `value` (clamped to the range).
  int position(double value) const;
  double value(int position) const;

private:
  double lo_, hi_;
  int steps_;
  bool logarithmic_;
};

} // namespace brdf
