#include "brdf/GpuPrecision.h"
#include "brdf/Expansions.h"
#include <algorithm>
#include <cmath>

namespace brdf {

namespace {

// One unit in the last place of a float of value v; 0 for 0, which every
// operation that gives it exactly gives exactly.
double ulp(double v) {
  double a = std::fabs(v);
  if (!std::isfinite(a) || a == 0)
    return 0;
  if (a < 0x1p-126)
    return 0x1p-149;
  int e;
  std::frexp(a, &e); // a = m 2^e, m in [0.5, 1)
  return std::ldexp(1.0, e - 24);
}

double lane(const Vec3d &v, unsigned k, Type t) { return t == Type::Float ? v[0] : v[k]; }

// A sign of +1 or -1 for (trial, instruction, lane): all +1 in trial 0,
// all -1 in trial 1, a hash after that (splitmix64's finaliser).
double signFor(uint32_t trial, size_t instruction, unsigned k) {
  if (trial < 2)
    return trial == 0 ? 1.0 : -1.0;
  uint64_t x = (uint64_t(trial) << 40) ^ (uint64_t(instruction) << 2) ^ k;
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  x ^= x >> 31;
  return (x & 1) ? 1.0 : -1.0;
}

double log2Allowance(double x, double log2x) {
  return x >= 0.5 && x <= 2 ? 0x1p-21 : 3 * ulp(log2x);
}

} // namespace

double gpuAllowance(const Instruction &inst, const Vec3d *operands, const Vec3d &value, unsigned k) {
  auto in = [&](unsigned i) { return lane(operands[i], k, inst.operand(i)->type); };
  double v = value[k];
  switch (inst.op) {
  // Exact on every GPU (or a choice between exact values).
  case Opcode::Neg: case Opcode::Abs: case Opcode::Min: case Opcode::Max: case Opcode::Floor:
  case Opcode::Ceil: case Opcode::Sign: case Opcode::Saturate: case Opcode::Clamp: case Opcode::Step:
  case Opcode::Lt: case Opcode::Le: case Opcode::Gt: case Opcode::Ge: case Opcode::Eq: case Opcode::Ne:
  case Opcode::And: case Opcode::Or: case Opcode::Not: case Opcode::Select: case Opcode::Splat:
  case Opcode::Extract: case Opcode::MakeVec3:
    return 0;
  // Values that arrive as floats: a literal or a uniform is rounded to
  // float (1 and 0.5 exactly), a direction the shader normalised is a few
  // ulp off.
  case Opcode::Const: case Opcode::Param: return std::fabs(v - double(float(v)));
  case Opcode::Input: return 2 * ulp(v);
  case Opcode::Add: case Opcode::Sub: case Opcode::Mul: return 0.5 * ulp(v);
  case Opcode::Fract: return 0.5 * ulp(in(0));
  case Opcode::Div: return 2.5 * ulp(v);
  case Opcode::Exp: case Opcode::Exp2: return (3 + 2 * std::fabs(in(0))) * ulp(v);
  case Opcode::Log: case Opcode::Log2: return log2Allowance(in(0), v);
  case Opcode::Pow: {
    double x = std::fabs(in(0)), y = in(1);
    if (x == 0 || !std::isfinite(x))
      return 0;
    double log2x = std::log2(x), t = y * log2x;
    double tError = std::fabs(y) * log2Allowance(x, log2x) + 0.5 * ulp(t);
    return std::fabs(v) * std::log(2.0) * tError + (3 + 2 * std::fabs(t)) * ulp(v);
  }
  case Opcode::InverseSqrt: return 2 * ulp(v);
  case Opcode::Sqrt: return 4.5 * ulp(v); // 1 / inversesqrt: 2 ulp, then a division's 2.5
  case Opcode::Sin: case Opcode::Cos: return 0x1p-11;
  case Opcode::Tan: {
    double c = std::fabs(std::cos(in(0)));
    return c > 0 ? 0x1p-11 * (1 + std::fabs(v)) / c + 2.5 * ulp(v) : 0;
  }
  case Opcode::Atan: case Opcode::Atan2: return 4096 * ulp(v);
  case Opcode::Asin: case Opcode::Acos: {
    // atan2 of sqrt(1 - x^2): its 4096 ulp, and the cancellation in 1 - x^2
    // near |x| = 1 carried through sqrt (d sqrt(u) = du / (2 sqrt u)).
    double x = in(0), u = std::max(1 - x * x, 0x1p-48);
    double sError = (0.5 * ulp(x * x) + 0.5 * ulp(1 - x * x)) / (2 * std::sqrt(u)) + 4.5 * ulp(std::sqrt(u));
    return 4096 * ulp(v) + sError;
  }
  case Opcode::Dot: {
    const Vec3d &a = operands[0], &b = operands[1];
    double terms = std::fabs(a[0] * b[0]) + std::fabs(a[1] * b[1]) + std::fabs(a[2] * b[2]);
    return 1.5 * ulp(terms);
  }
  case Opcode::Length: {
    const Vec3d &a = operands[0];
    double d = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
    return 4.5 * ulp(v) + (d > 0 ? 1.5 * ulp(d) / (2 * std::sqrt(d)) : 0);
  }
  case Opcode::Normalize: return 3.5 * ulp(v); // x * inversesqrt(dot(x, x))
  case Opcode::Cross: {
    const Vec3d &a = operands[0], &b = operands[1];
    unsigned i = (k + 1) % 3, j = (k + 2) % 3;
    return 1.5 * ulp(std::max(std::fabs(a[i] * b[j]), std::fabs(a[j] * b[i])));
  }
  case Opcode::Reflect: return 2 * ulp(std::max(std::fabs(v), std::fabs(lane(operands[0], k, Type::Vec3))));
  case Opcode::Mix: {
    double a = in(0), b = in(1), t = in(2);
    return 1.5 * ulp(std::max(std::fabs(a * (1 - t)), std::fabs(b * t)));
  }
  case Opcode::Smoothstep: return 5 * ulp(v);
  case Opcode::Fresnel: return 4 * ulp(v);
  case Opcode::ApproxExp2: case Opcode::ApproxLog2: return 4 * ulp(v);
  // Composites: GpuErrorSimulator runs their expansion instead.
#define BRDF_OPCODE(Enum, Spelling, NumOperands, Kind, Property, Rounding, Range, Frame, Guard, Lowering, ...) \
  BRDF_LOWERING_##Lowering(Enum)
#define BRDF_LOWERING_Expand(Enum) case Opcode::Enum:
#define BRDF_LOWERING_Native(Enum)
#include "brdf/Opcodes.def"
#undef BRDF_LOWERING_Expand
#undef BRDF_LOWERING_Native
    return 0;
  }
  return 0;
}

bool usesCoarseGpuBuiltins(const Function &f) {
  return std::any_of(f.body.begin(), f.body.end(), [](const Instruction *i) {
    return i->op == Opcode::Acos || i->op == Opcode::Asin || i->op == Opcode::Atan || i->op == Opcode::Atan2 ||
           i->op == Opcode::Sin || i->op == Opcode::Cos || i->op == Opcode::Tan;
  });
}

// A shader target that does not spell a composite runs its expansion, so
// that is what the GPU's errors are simulated on.
GpuErrorSimulator::GpuErrorSimulator(const Function &f) : f_(cloneFunction(f)) {
  expandOperations(f_, [](Opcode) { return true; });
  operandSlots_ = operandSlots(f_, &resultSlot_);
  values_.resize(f_.body.size());
}

Vec3d GpuErrorSimulator::evaluate(const Vec3d &wi, const Vec3d &wo, const std::vector<Vec3d> &params,
                                  uint32_t trial) {
  for (size_t n = 0; n < f_.body.size(); ++n) {
    const Instruction &inst = *f_.body[n];
    Vec3d operands[3];
    for (unsigned k = 0; k < inst.numOperands; ++k)
      operands[k] = values_[operandSlots_[3 * n + k]];
    Vec3d v;
    switch (inst.op) {
    case Opcode::Const: v = inst.constant; break;
    case Opcode::Param: {
      const Vec3d &p = params[inst.index];
      v = inst.type == Type::Vec3 ? p : Vec3d{p[0], p[0], p[0]};
      break;
    }
    case Opcode::Input: v = builtinValue<double>(inst.builtin(), wi, wo); break;
    default: v = evaluateInstruction<double>(inst, operands); break;
    }
    Vec3d pushed = v;
    unsigned lanes = inst.type == Type::Vec3 ? 3 : 1;
    for (unsigned k = 0; k < lanes; ++k)
      if (std::isfinite(v[k]))
        pushed[k] = v[k] + signFor(trial, n, k) * gpuAllowance(inst, operands, v, k);
    if (lanes == 1)
      pushed[1] = pushed[2] = pushed[0];
    values_[n] = pushed;
  }
  if (!f_.result)
    return {NAN, NAN, NAN};
  return values_[resultSlot_];
}

} // namespace brdf
