#include "brdf/MagnitudeBounds.h"
#include "brdf/OpcodeSemantics.h"
#include <algorithm>
#include <cmath>
#include <numbers>

namespace brdf {

InstructionMap<double> computeMagnitudeBounds(const Function &f) {
  const double unknown = INFINITY;
  // Beyond this a product of bounded values could overflow: treat as unknown.
  const double limit = 1e150;
  InstructionMap<double> bound(f, unknown);
  for (const auto &inst : f.body) {
    auto b = [&](unsigned k) { return bound.at(inst->operands[k]); };
    double r = unknown;
    switch (inst->op) {
    case Opcode::Const:
      r = std::max({std::fabs(inst->constant[0]), std::fabs(inst->constant[1]), std::fabs(inst->constant[2])});
      if (std::isnan(r))
        r = unknown;
      break;
    case Opcode::Param: {
      const Parameter &p = f.params[inst->index];
      if (p.kind == ParamKind::Bool)
        r = 1;
      else if (p.range)
        r = std::max(std::fabs(p.range->first), std::fabs(p.range->second));
      break;
    }
    case Opcode::Input:
      // H = normalize(I + O) is NaN when I = -O; the others are unit vectors.
      r = inst->builtin() == Builtin::H ? unknown : 1;
      break;
    case Opcode::Neg: case Opcode::Abs: case Opcode::Splat: case Opcode::Extract:
      r = b(0);
      break;
    case Opcode::Add: case Opcode::Sub: r = b(0) + b(1); break;
    case Opcode::Mul: r = b(0) * b(1); break;
    case Opcode::Min: case Opcode::Max: r = std::max(b(0), b(1)); break;
    case Opcode::Clamp: r = std::max({b(0), b(1), b(2)}); break;
    case Opcode::Select: r = std::max(b(1), b(2)); break;
    case Opcode::MakeVec3: r = std::max({b(0), b(1), b(2)}); break;
    case Opcode::Mix: r = b(0) * (1 + b(2)) + b(1) * b(2); break;
    case Opcode::Dot: r = 3 * b(0) * b(1); break;
    case Opcode::Cross: r = 2 * b(0) * b(1); break;
    case Opcode::Length: r = std::sqrt(3.0) * b(0); break;
    case Opcode::Reflect: r = b(0) + 6 * b(0) * b(1) * b(1); break;
    case Opcode::Floor: case Opcode::Ceil: r = b(0) + 1; break;
    case Opcode::Sin: case Opcode::Cos:
      r = std::isfinite(b(0)) ? 1 : unknown; // sin(inf) is NaN
      break;
    case Opcode::Atan2: r = std::isfinite(b(0)) && std::isfinite(b(1)) ? std::numbers::pi : unknown; break;
    // Monotone on the reals: the larger magnitude of the row's Eval at -b and b.
#define BRDF_OPCODE(Enum, Spelling, NumOperands, Kind, Property, Rounding, Range, Frame, Guard, Lowering, Call, Eval, Derivative) \
  BRDF_RANGE_##Range(Enum, Eval)
#define BRDF_RANGE_Custom(Enum, Eval)
#define BRDF_RANGE_MonotoneOnNonNegative(Enum, Eval)
#define BRDF_RANGE_MonotoneOnUnitInterval(Enum, Eval)
#define BRDF_RANGE_Monotone(Enum, Eval)                                                                              \
  case Opcode::Enum: {                                                                                               \
    auto value = [&](double a) {                                                                                     \
      using Real [[maybe_unused]] = double;                                                                          \
      [[maybe_unused]] double b = 0, c = 0;                                                                          \
      [[maybe_unused]] unsigned d = inst->index;                                                                     \
      return double(Eval);                                                                                           \
    };                                                                                                               \
    r = std::isfinite(b(0)) ? std::max(std::fabs(value(-b(0))), std::fabs(value(b(0)))) : unknown;                 \
    break;                                                                                                           \
  }
#include "brdf/Opcodes.def"
#undef BRDF_RANGE_Custom
#undef BRDF_RANGE_Monotone
#undef BRDF_RANGE_MonotoneOnNonNegative
#undef BRDF_RANGE_MonotoneOnUnitInterval
    case Opcode::Fract: case Opcode::Sign: case Opcode::Saturate: case Opcode::Step:
      r = std::isfinite(b(0)) && (inst->numOperands < 2 || std::isfinite(b(1))) ? 1 : unknown;
      break;
    case Opcode::Fresnel: r = b(0) + (1 + b(0)) * std::pow(1 + b(1), 5); break;
    case Opcode::Hemisphere: r = b(0); break; // the value, or 0
    case Opcode::Lt: case Opcode::Le: case Opcode::Gt: case Opcode::Ge: case Opcode::Eq: case Opcode::Ne:
    case Opcode::And: case Opcode::Or: case Opcode::Not:
      r = 1; // 1 or 0, even for NaN operands
      break;
    // These can leave the finite numbers at finite operands.
    case Opcode::Div: case Opcode::Pow: case Opcode::Tan: case Opcode::Log: case Opcode::Log2:
    case Opcode::ApproxExp2: case Opcode::ApproxLog2: case Opcode::InverseSqrt: case Opcode::Smoothstep:
    case Opcode::Normalize:
#define BRDF_OPCODE(Enum, Spelling, NumOperands, Kind, Property, Rounding, Range, ...) BRDF_RANGE_##Range(Enum)
#define BRDF_RANGE_Custom(Enum)
#define BRDF_RANGE_Monotone(Enum)
#define BRDF_RANGE_MonotoneOnNonNegative(Enum) case Opcode::Enum:
#define BRDF_RANGE_MonotoneOnUnitInterval(Enum) case Opcode::Enum:
#include "brdf/Opcodes.def"
#undef BRDF_RANGE_Custom
#undef BRDF_RANGE_Monotone
#undef BRDF_RANGE_MonotoneOnNonNegative
#undef BRDF_RANGE_MonotoneOnUnitInterval
      r = unknown;
      break;
    }
    for (unsigned k = 0; k < inst->numOperands && std::isfinite(r); ++k)
      if (opcodeKind(inst->op) != OpcodeKind::Logic && !std::isfinite(b(k)) && inst->op != Opcode::Select)
        r = unknown;
    if (inst->op == Opcode::Select && !(std::isfinite(b(1)) && std::isfinite(b(2))))
      r = unknown;
    if (!(r <= limit))
      r = unknown;
    bound[inst] = r;
  }
  return bound;
}

} // namespace brdf
