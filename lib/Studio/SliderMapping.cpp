#include "brdf/SliderMapping.h"
#include <algorithm>
#include <cmath>

namespace brdf {

std::pair<double, double> sliderRangeFor(double d, const std::pair<double, double> *declared) {
  if (declared && declared->first < declared->second)
    return *declared;
  if (d >= 0 && d <= 1)
    return {0, 1};
  double m = 2 * std::fabs(d);
  return d > 0 ? std::pair{0.0, m} : std::pair{-m, m};
}

SliderMapping::SliderMapping(double lo, double hi, int steps)
    : lo_(lo), hi_(hi), steps_(std::max(1, steps)), logarithmic_(spansTwoDecades(lo, hi)) {}

int SliderMapping::position(double v) const {
  if (!(v > lo_)) // and NaN
    return 0;
  if (v >= hi_)
    return steps_;
  double t = logarithmic_ ? std::log(v / lo_) / std::log(hi_ / lo_) : (v - lo_) / (hi_ - lo_);
  return std::clamp(int(std::lround(t * steps_)), 0, steps_);
}

double SliderMapping::value(int p) const {
  if (p <= 0)
    return lo_;
  if (p >= steps_)
    return hi_;
  double t = double(p) / steps_;
  return logarithmic_ ? lo_ * std::pow(hi_ / lo_, t) : lo_ + t * (hi_ - lo_);
}

} // namespace brdf
