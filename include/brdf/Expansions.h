// Composite operations, defined once as IR: an opcode whose Lowering is
// Expand in Opcodes.def has its expansion, expand<Enum>, in
// lib/IR/Expansions.cpp. A target that does not spell such an opcode gets
// the expansion (Target::emit), and the GPU error model simulates it; the
// interpreter and the passes keep the opcode itself, with its own meaning.
#pragma once
#include "brdf/Function.h"
#include "brdf/IRBuilder.h"
#include <functional>

namespace brdf {

// fresnel(f0, c) as the language defines it, Schlick 1994 (Eq. 15):
// f0 + (1 - f0)(1 - c)^5, the fifth power as three products, built at `b`'s
// insertion point; `t` is f0's type (c is a float). The fresnel-inline pass
// expands with it, and the shading-language targets print their
// brdf_fresnel helper from it. `names`, where given, name the locals a
// helper declares (m = 1 - c, m2 = m^2): a named value prints as a local,
// which an inline expansion does not want.
struct LocalNames {
  std::string first, second, third, fourth;
};
Instruction *schlickFresnel(IRBuilder &b, Instruction *f0, Instruction *c, Type t, const LocalNames &names = {});

// pow(x, y) of floats as the language defines it where GLSL's and HLSL's
// pow is undefined: |x|^y with x's sign for an odd whole y (pow(-2, 3) =
// -8), and pow(0, 0) = 1; at a negative x and a fractional y the reference
// is NaN and any value will do. The shading-language targets print their
// brdf_pow helper from it; `names` (p = |x|^y, m = y == 0 ? 1 : p, n = -m,
// s = the odd power's) as above.
Instruction *signCorrectPow(IRBuilder &b, Instruction *x, Instruction *y, const LocalNames &names = {});

// A copy of `f` with instructions of its own (a Function is not copyable:
// a copy would share them).
Function cloneFunction(const Function &f);
// A copy of f without its partials (brdf/Derivative.h) and the code only
// they used: the value alone, for what prints or evaluates only that.
Function withoutPartials(const Function &f);

// Replaces every instruction whose opcode `expand` accepts, and that has an
// expansion, by that expansion. Returns whether anything changed.
bool expandOperations(Function &f, const std::function<bool(Opcode)> &expand);

// Whether some live instruction of `f` has an opcode `expand` accepts and
// an expansion: whether expandOperations would change it.
bool needsExpansion(const Function &f, const std::function<bool(Opcode)> &expand);

} // namespace brdf
