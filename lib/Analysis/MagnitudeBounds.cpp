#include "brdf/MagnitudeBounds.h"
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
    case Opcode::Atan: r = std::isfinite(b(0)) ? std::numbers::pi / 2 : unknown; break;
    case Opcode::Atan2: r = std::isfinite(b(0)) && std::isfinite(b(1)) ? std::numbers::pi : unknown; break;
    case Opcode::Fract: case Opcode::Sign: case Opcode::Saturate: case Opcode::Step:
      r = std::isfinite(b(0)) && (inst->numOperands < 2 || std::isfinite(b(1))) ? 1 : unknown;
      break;
    case Opcode::Fresnel: r = b(0) + (1 + b(0)) * std::pow(1 + b(1), 5); break;
    case Opcode::Lt: case Opcode::Le: case Opcode::Gt: case Opcode::Ge: case Opcode::Eq: case Opcode::Ne:
    case Opcode::And: case Opcode::Or: case Opcode::Not:
      r = 1; // 1 or 0, even for NaN operands
      break;
    // These can leave the finite numbers at finite operands.
    case Opcode::Div: case Opcode::Pow: case Opcode::Tan: case Opcode::Asin: case Opcode::Acos: case Opcode::Exp:
    case Opcode::Log: case Opcode::Exp2: case Opcode::Log2: case Opcode::ApproxExp2: case Opcode::ApproxLog2:
    case Opcode::Sqrt: case Opcode::InverseSqrt: case Opcode::Smoothstep: case Opcode::Normalize:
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
