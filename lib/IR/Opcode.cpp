#include "brdf/Opcode.h"

namespace brdf {

namespace {
struct OpcodeInfo {
  std::string_view spelling;
  unsigned operands;
  OpcodeKind kind;
  OpcodeProperty property;
  bool exact;
  OpcodeRangeRule range;
  OpcodeLowering lowering;
  std::string_view call;
};
constexpr OpcodeInfo kOpcodes[] = {
#define BRDF_OPCODE(Enum, Spelling, NumOperands, Kind, Property, Rounding, Range, Frame, Guard, Lowering, Call, Eval, Derivative) \
  {Spelling, NumOperands, OpcodeKind::Kind, OpcodeProperty::Property, std::string_view(#Rounding) == "Exact",           \
   OpcodeRangeRule::Range, OpcodeLowering::Lowering, Call},
#include "brdf/Opcodes.def"
};
constexpr char kBuiltinNames[kBuiltinCount] = {'I', 'O', 'N', 'H', 'R', 'T', 'B'};
} // namespace

std::string_view opcodeName(Opcode op) { return kOpcodes[unsigned(op)].spelling; }
unsigned opcodeOperandCount(Opcode op) { return kOpcodes[unsigned(op)].operands; }
OpcodeKind opcodeKind(Opcode op) { return kOpcodes[unsigned(op)].kind; }
OpcodeProperty opcodeProperty(Opcode op) { return kOpcodes[unsigned(op)].property; }
bool isExactOpcode(Opcode op) { return kOpcodes[unsigned(op)].exact; }
OpcodeRangeRule opcodeRangeRule(Opcode op) { return kOpcodes[unsigned(op)].range; }
OpcodeLowering opcodeLowering(Opcode op) { return kOpcodes[unsigned(op)].lowering; }
std::string_view opcodeCallUsage(Opcode op) { return kOpcodes[unsigned(op)].call; }
std::string_view opcodeCallName(Opcode op) {
  std::string_view usage = opcodeCallUsage(op);
  return usage.substr(0, usage.find('('));
}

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
