// What a material UI needs to know about a parameter beyond its type and
// range: whether its slider wants a logarithmic scale. Shared by the
// reflection every target writes and by brdf-studio's sliders, so both
// agree on every parameter.
#pragma once

namespace brdf {

// A positive range whose high end is at least 100 times its low end (a
// Phong exponent in [1, 1000]): it spans two decades or more, and a slider
// over it wants as much travel from 1 to 10 as from 100 to 1000.
bool spansTwoDecades(double lo, double hi);

} // namespace brdf
