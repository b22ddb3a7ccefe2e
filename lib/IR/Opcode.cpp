#include "brdf/Opcode.h"

namespace brdf {

namespace {
struct OpcodeInfo {
  std::string_view spelling;
  unsigned operands;
  OpcodeKind kind;
};
constexpr OpcodeInfo kOpcodes[] = {
#define BRDF_OPCODE(Enum, Spelling, NumOperands, Kind) {Spelling, NumOperands, OpcodeKind::Kind},
#include "brdf/Opcodes.def"
};
constexpr char kBuiltinNames[kBuiltinCount] = {'I', 'O', 'N', 'H', 'R', 'T', 'B'};
} // namespace

std::string_view opcodeName(Opcode op) { return kOpcodes[unsigned(op)].spelling; }
unsigned opcodeOperandCount(Opcode op) { return kOpcodes[unsigned(op)].operands; }
OpcodeKind opcodeKind(Opcode op) { return kOpcodes[unsigned(op)].kind; }

std::optional<Opcode> parseOpcodeName(std::string_view name) {
  for (unsigned i = 0; i < sizeof kOpcodes / sizeof kOpcodes[0]; ++i)
    if (kOpcodes[i].spelling == name)
      return Opcode(i);
  return std::nullopt;
}

bool hasIndexImmediate(Opcode op) {
  return op == Opcode::Extract || op == Opcode::ApproxExp2 || op == Opcode::ApproxLog2;
}

bool isCommutative(Opcode op) {
  switch (op) {
  case Opcode::Add: case Opcode::Mul: case Opcode::Min: case Opcode::Max:
  case Opcode::Dot: case Opcode::Eq: case Opcode::Ne: case Opcode::And: case Opcode::Or:
    return true;
  default:
    return false;
  }
}

char builtinName(Builtin b) { return kBuiltinNames[unsigned(b)]; }

std::optional<Builtin> parseBuiltinName(std::string_view name) {
  if (name.size() != 1)
    return std::nullopt;
  for (unsigned i = 0; i < kBuiltinCount; ++i)
    if (kBuiltinNames[i] == name[0])
      return Builtin(i);
  return std::nullopt;
}

} // namespace brdf
