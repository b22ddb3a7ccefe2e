// A value is one of four kinds. Invariant: a float or a vec3 that does not
// involve a direction (a parameter, a colour, dot(N, H)). Zero: the zero
// vector, which every rotation keeps. Direction: a vec3 that rotates with
// the frame (a builtin, a sum of directions, a direction times an
// invariant float, normalize, cross, reflect). Dependent: anything else;
// one such value makes the whole function frame-dependent.
#include "brdf/FrameDependence.h"
#include "brdf/InstructionMap.h"

namespace brdf {

namespace {
enum class FrameKind { Invariant, Zero, Direction, Dependent };

bool isZeroVector(const Instruction &inst) {
  if (inst.op == Opcode::Const)
    return inst.type == Type::Vec3 && inst.constant[0] == 0 && inst.constant[1] == 0 && inst.constant[2] == 0;
  return inst.op == Opcode::Splat && inst.operands[0]->op == Opcode::Const && inst.operands[0]->constant[0] == 0;
}

// A direction scaled by an invariant float: `splat(s)` or a float operand.
bool isUniformScale(const Instruction &x, FrameKind kind) {
  return kind == FrameKind::Invariant &&
         (x.type == Type::Float || x.op == Opcode::Splat || uniformConstantValue(&x).has_value());
}

FrameKind classify(const Instruction &inst, const InstructionMap<FrameKind> &kinds) {
  FrameKind k[3] = {FrameKind::Invariant, FrameKind::Invariant, FrameKind::Invariant};
  bool anyDirection = false;
  for (unsigned i = 0; i < inst.numOperands; ++i) {
    k[i] = kinds.at(inst.operands[i]);
    if (k[i] == FrameKind::Dependent)
      return FrameKind::Dependent;
    anyDirection |= k[i] == FrameKind::Direction;
  }
  if (inst.op == Opcode::Input)
    return FrameKind::Direction;
  if (isZeroVector(inst))
    return FrameKind::Zero;
  if (!anyDirection)
    return FrameKind::Invariant;
  auto directionLike = [&](unsigned i) { return k[i] == FrameKind::Direction || k[i] == FrameKind::Zero; };
  switch (inst.op) {
  case Opcode::Neg:
  case Opcode::Normalize:
    return FrameKind::Direction;
  case Opcode::Add:
  case Opcode::Sub:
  case Opcode::Cross:
  case Opcode::Reflect:
    return directionLike(0) && directionLike(1) ? FrameKind::Direction : FrameKind::Dependent;
  case Opcode::Dot:
    return directionLike(0) && directionLike(1) ? FrameKind::Invariant : FrameKind::Dependent;
  case Opcode::Length:
    return FrameKind::Invariant;
  case Opcode::Mul:
    if (directionLike(0) && isUniformScale(*inst.operands[1], k[1]))
      return FrameKind::Direction;
    return directionLike(1) && isUniformScale(*inst.operands[0], k[0]) ? FrameKind::Direction : FrameKind::Dependent;
  case Opcode::Div:
    return directionLike(0) && isUniformScale(*inst.operands[1], k[1]) ? FrameKind::Direction : FrameKind::Dependent;
  case Opcode::Select:
    return k[0] == FrameKind::Invariant && directionLike(1) && directionLike(2) ? FrameKind::Direction
                                                                                 : FrameKind::Dependent;
  case Opcode::Mix: // mix(a, b, t) with an invariant scalar t is a combination of directions
    return directionLike(0) && directionLike(1) && isUniformScale(*inst.operands[2], k[2]) ? FrameKind::Direction
                                                                                           : FrameKind::Dependent;
  // Components, component-wise functions, a direction meeting a colour.
#define BRDF_OPCODE(Enum, Spelling, NumOperands, Kind, Property, Rounding, Range, Frame, ...) BRDF_FRAME_##Frame(Enum)
#define BRDF_FRAME_Componentwise(Enum) case Opcode::Enum:
#define BRDF_FRAME_Custom(Enum)
#include "brdf/Opcodes.def"
#undef BRDF_FRAME_Componentwise
#undef BRDF_FRAME_Custom
    return FrameKind::Dependent;
  }
  return FrameKind::Dependent;
}
} // namespace

// Only what the result reads counts: a dead binding in the source must not
// change the interface.
bool dependsOnFrame(const Function &f) {
  InstructionSet live = liveInstructions(f);
  InstructionMap<FrameKind> kinds(f, FrameKind::Invariant);
  for (const Instruction *inst : f.body) {
    if (!live.contains(inst))
      continue;
    FrameKind k = classify(*inst, kinds);
    if (k == FrameKind::Dependent)
      return true;
    kinds[inst] = k;
  }
  return false;
}

bool needsTangentFrame(const Function &f) {
  InstructionSet live = liveInstructions(f);
  for (const Instruction *inst : f.body)
    if (live.contains(inst) && inst->op == Opcode::Input &&
        (inst->builtin() == Builtin::T || inst->builtin() == Builtin::B))
      return true;
  return dependsOnFrame(f);
}

} // namespace brdf
