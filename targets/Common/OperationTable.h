// Which target implements each call-like IR operation, and how: the table
// in Operations.def, as data (MaterialX ShaderGen's lesson).
#pragma once
#include "brdf/Opcode.h"
#include <string>
#include <string_view>
#include <vector>

namespace brdf {

enum class TargetSyntax { GLSL, HLSL, CPP, WGSL };

// The form with $0 $1 $2 for the operands, or "" when the opcode is not a
// call-like operation (the printer handles it).
std::string_view operationForm(Opcode op, TargetSyntax syntax);
// The form with the operands substituted ($d: the instruction's immediate).
std::string spellOperation(Opcode op, TargetSyntax syntax, const std::vector<std::string> &operands,
                           unsigned immediate = 0);
// Opcodes the printer handles without the table.
bool isStructuralOpcode(Opcode op);

} // namespace brdf
