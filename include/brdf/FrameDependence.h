// Whether a BRDF's value depends on the coordinate frame its directions are
// written in. The language defines every builtin in the local shading frame
// (N = +z, T = +x, B = +y), so `I[0]` is dot(I, T). Dot products, lengths,
// sums and cross products of directions are the same in any frame, so a
// shader may evaluate them in world space; a component, a component-wise
// product of directions, or a direction meeting a constant vector is not,
// and a world-space target must first express its directions in the local
// frame. This analysis tells which case a function is.
#pragma once
#include "brdf/Function.h"

namespace brdf {

// True when some value of `f` depends on the frame: evaluating it on
// world-space directions would give another number than the reference.
bool dependsOnFrame(const Function &f);

// Whether a world-space target needs the tangent frame T, B for `f`: it
// reads T or B, or it depends on the frame. The frontend records this in
// Function::tangentFrame, so the signature does not move with -O.
bool needsTangentFrame(const Function &f);

} // namespace brdf
