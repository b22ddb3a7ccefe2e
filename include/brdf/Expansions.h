// Composite operations, defined once as IR: an opcode whose Lowering is
// Expand in Opcodes.def has its expansion, expand<Enum>, in
// lib/IR/Expansions.cpp. A target that does not spell such an opcode gets
// the expansion (Target::emit), and the GPU error model simulates it; the
// interpreter and the passes keep the opcode itself, with its own meaning.
#pragma once
#include "brdf/Function.h"
#include <functional>

namespace brdf {

// A copy of `f` with instructions of its own (a Function is not copyable:
// a copy would share them).
Function cloneFunction(const Function &f);

// Replaces every instruction whose opcode `expand` accepts, and that has an
// expansion, by that expansion. Returns whether anything changed.
bool expandOperations(Function &f, const std::function<bool(Opcode)> &expand);

// Whether some live instruction of `f` has an opcode `expand` accepts and
// an expansion: whether expandOperations would change it.
bool needsExpansion(const Function &f, const std::function<bool(Opcode)> &expand);

} // namespace brdf
