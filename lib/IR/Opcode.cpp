#include "brdf/Opcode.h"

namespace brdf {

namespace {
struct OpcodeInfo {
  std::string_view spelling;
  unsigned operands;
  OpcodeKind kind;
  OpcodeProperty property;
};
constexpr OpcodeInfo kOpcodes[] = {
#define BRDF_OPCODE(Enum, Spelling, NumOperands, Kind, Property) \
  {Spelling, NumOperands, OpcodeKind::Kind, OpcodeProperty::Property},
#include "brdf/Opcodes.def"
};
constexpr char kBuiltinNames[kBuiltinCount] = {'I', 'O', 'N', 'H', 'R', 'T', 'B'};
} // namespace

std::string_view opcodeName(Opcode op) { return kOpcodes[unsigned(op)].spelling; }
unsigned opcodeOperandCount(Opcode op) { return kOpcodes[unsigned(op)].operands; }
OpcodeKind opcodeKind(Opcode op) { return kOpcodes[unsigned(op)].kind; }
OpcodeProperty opcodeProperty(Opcode op) { return kOpcodes[unsigned(op)].property; }

std::optional<Opcode> parseOpcodeName(std::string_view name) {
  for (unsigned i = 0; i < sizeof kOpcodes / sizeof kOpcodes[0]; ++i)
    if (kOpcodes[i].spelling == name)
      return Opcode(i);
  return std::nullopt;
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
