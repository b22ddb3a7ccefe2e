// The IR's operations and the builtin input vectors, from Opcodes.def.
#pragma once
#include <optional>
#include <string_view>

namespace brdf {

enum class Opcode : unsigned char {
#define BRDF_OPCODE(Enum, ...) Enum,
#include "brdf/Opcodes.def"
};

constexpr unsigned kOpcodeCount = 0
#define BRDF_OPCODE(Enum, ...) +1
#include "brdf/Opcodes.def"
    ;

enum class OpcodeKind : unsigned char { Leaf, Elementwise, Logic, Special };

std::string_view opcodeName(Opcode op);
unsigned opcodeOperandCount(Opcode op);
OpcodeKind opcodeKind(Opcode op);
std::optional<Opcode> parseOpcodeName(std::string_view name);
// The property column of Opcodes.def.
enum class OpcodeProperty : unsigned char { None, Commutative, Immediate };
OpcodeProperty opcodeProperty(Opcode op);
// add, mul, min, max, dot, eq, ne, and, or: operands may be swapped.
inline bool isCommutative(Opcode op) { return opcodeProperty(op) == OpcodeProperty::Commutative; }
// extract (the component) and the approximations (the degree) carry an
// integer immediate in Instruction::index, printed after the operands.
inline bool hasIndexImmediate(Opcode op) { return opcodeProperty(op) == OpcodeProperty::Immediate; }
// The Rounding column: an exact result is an operand, a choice between
// operands or a whole number; a rounded one is within an ulp of the real
// value.
bool isExactOpcode(Opcode op);
// The Range column: how the range analysis bounds the result.
enum class OpcodeRangeRule : unsigned char { Custom, Monotone, MonotoneOnNonNegative, MonotoneOnUnitInterval };
OpcodeRangeRule opcodeRangeRule(Opcode op);
// The Lowering column: Expand marks a composite operation, which a target
// that does not spell it receives as its IR expansion (brdf/Expansions.h).
enum class OpcodeLowering : unsigned char { Native, Expand };
OpcodeLowering opcodeLowering(Opcode op);
// The call column: the language's usage ("atan2(y, x)") and the name it is
// called by ("atan2"); both empty where the language has no call for it.
std::string_view opcodeCallUsage(Opcode op);
std::string_view opcodeCallName(Opcode op);

// The builtin vectors a BRDF reads: I toward the light, O toward the
// observer, N the normal, H = normalize(I + O), R = reflect(-I, N), T and B
// the tangent frame. In the local frame N = +z, T = +x, B = +y.
enum class Builtin : unsigned char { I, O, N, H, R, T, B };
constexpr unsigned kBuiltinCount = 7;

char builtinName(Builtin b);
std::optional<Builtin> parseBuiltinName(std::string_view name);

} // namespace brdf
