// The camera both backends share: a look-at view and a GL perspective
// projection, column-major 4x4 as GLSL takes them.
#pragma once
#include "brdf/Render.h"

namespace brdf {

using Matrix4 = std::array<float, 16>; // column-major

Matrix4 viewProjection(const RenderSettings &s);
// clip = m * (p, 1)
std::array<float, 4> transformPoint(const Matrix4 &m, const std::array<float, 3> &p);

} // namespace brdf
