// The camera both backends share: a look-at view and a GL perspective
// projection, column-major 4x4 as GLSL takes them.
#pragma once
#include "brdf/Render.h"
#include <array>

namespace brdf {

using Matrix4 = std::array<float, 16>; // column-major

Matrix4 viewProjection(const RenderSettings &s);
// The mesh's rotation (RenderSettings::rotation) as a model matrix, and
// its 3x3 part, which is also the normal matrix (a rotation is orthogonal).
Matrix4 modelMatrix(const RenderSettings &s);
std::array<float, 9> normalMatrix(const RenderSettings &s);
// clip = m * (p, 1)
std::array<float, 4> transformPoint(const Matrix4 &m, const std::array<float, 3> &p);

} // namespace brdf
