#include "brdf/Interpreter.h"
#include "brdf/InstructionMap.h"
#include "brdf/OpcodeSemantics.h"
#include <algorithm>
#include <cmath>

namespace brdf {

std::vector<Vec3d> defaultParamValues(const Function &f) {
  std::vector<Vec3d> out;
  for (const Parameter &p : f.params)
    out.push_back(p.defaultValue);
  return out;
}

namespace {
template <class Real> Real dot3(const Vec3<Real> &a, const Vec3<Real> &b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
// v times the reciprocal of its length: the one division the targets' own
// normalize spends too (docs/numerics.md), so that float code can match
// the float interpreter bit for bit.
template <class Real> Vec3<Real> normalize3(const Vec3<Real> &v) {
  Real reciprocal = Real(1) / std::sqrt(dot3(v, v));
  return {v[0] * reciprocal, v[1] * reciprocal, v[2] * reciprocal};
}
template <class Real> Vec3<Real> splat(Real x) { return {x, x, x}; }

// One lane of an elementwise or logic opcode: its row's Eval column
// (GLSL's meaning: min/max/clamp by comparison, mix = a(1-t) + bt,
// smoothstep's Hermite), `d` the immediate.
template <class Real> Real scalar(Opcode op, Real a, Real b, Real c, unsigned d) {
  switch (op) {
#define BRDF_Elementwise_OPCODE(Enum, Spelling, NumOperands, Property, Rounding, Range, Frame, Guard, Lowering, Call, Eval, Derivative) \
  case Opcode::Enum: return Eval;
#define BRDF_Logic_OPCODE(Enum, Spelling, NumOperands, Property, Rounding, Range, Frame, Guard, Lowering, Call, Eval, Derivative) \
  case Opcode::Enum: return Eval;
#include "brdf/Opcodes.def"
  // Not lane by lane: evaluateInstruction handles these.
#define BRDF_Leaf_OPCODE(Enum, ...) case Opcode::Enum:
#define BRDF_Special_OPCODE(Enum, ...) case Opcode::Enum:
#include "brdf/Opcodes.def"
    break;
  }
  (void)d;
  return Real(NAN);
}
} // namespace

template <class Real> Vec3<Real> builtinValue(Builtin b, const Vec3<Real> &wi, const Vec3<Real> &wo) {
  switch (b) {
  case Builtin::I: return wi;
  case Builtin::O: return wo;
  case Builtin::N: return {0, 0, 1};
  case Builtin::T: return {1, 0, 0};
  case Builtin::B: return {0, 1, 0};
  case Builtin::H: return normalize3<Real>({wi[0] + wo[0], wi[1] + wo[1], wi[2] + wo[2]});
  case Builtin::R: {
    Real twoCos = Real(2) * wi[2];
    return {-wi[0], -wi[1], twoCos - wi[2]};
  }
  }
  return {};
}

template <class Real> Vec3<Real> evaluateInstruction(const Instruction &inst, const Vec3<Real> *v) {
  switch (inst.op) {
  case Opcode::Select: return v[0][0] != 0 ? v[1] : v[2];
  case Opcode::Splat: return splat(v[0][0]);
  case Opcode::Extract: return splat(v[0][inst.index]);
  case Opcode::MakeVec3: return {v[0][0], v[1][0], v[2][0]};
  case Opcode::Dot: return splat(dot3(v[0], v[1]));
  case Opcode::Length: return splat(std::sqrt(dot3(v[0], v[0])));
  case Opcode::Normalize: return normalize3(v[0]);
  case Opcode::Cross:
    return {v[0][1] * v[1][2] - v[0][2] * v[1][1], v[0][2] * v[1][0] - v[0][0] * v[1][2],
            v[0][0] * v[1][1] - v[0][1] * v[1][0]};
  case Opcode::Reflect: {
    Real d = Real(2) * dot3(v[1], v[0]);
    return {v[0][0] - d * v[1][0], v[0][1] - d * v[1][1], v[0][2] - d * v[1][2]};
  }
  case Opcode::Fresnel: {
    // Schlick's approximation, the language's meaning of fresnel(f0, c).
    Real m = std::pow(Real(1) - v[1][0], Real(5));
    Vec3<Real> out;
    for (int k = 0; k < 3; ++k)
      out[k] = v[0][k] + (Real(1) - v[0][k]) * m;
    return out;
  }
  case Opcode::Hemisphere: return v[1][0] > 0 && v[2][0] > 0 ? v[0] : splat(Real(0));
  case Opcode::Const:
  case Opcode::Param:
  case Opcode::Input:
    return splat(Real(NAN));
  // Lane by lane, below: their row's Eval.
#define BRDF_Elementwise_OPCODE(Enum, ...) case Opcode::Enum:
#define BRDF_Logic_OPCODE(Enum, ...) case Opcode::Enum:
#include "brdf/Opcodes.def"
    break;
  }
  Vec3<Real> out;
  unsigned lanes = inst.type == Type::Vec3 ? 3 : 1;
  Vec3<Real> zero{};
  const Vec3<Real> &a = inst.numOperands > 0 ? v[0] : zero;
  const Vec3<Real> &b = inst.numOperands > 1 ? v[1] : zero;
  const Vec3<Real> &c = inst.numOperands > 2 ? v[2] : zero;
  for (unsigned k = 0; k < lanes; ++k)
    out[k] = scalar<Real>(inst.op, a[k], b[k], c[k], inst.index);
  if (lanes == 1)
    out[1] = out[2] = out[0];
  return out;
}

std::vector<unsigned> operandSlots(const Function &f, unsigned *resultSlot) {
  InstructionMap<unsigned> slot(f);
  for (size_t i = 0; i < f.body.size(); ++i)
    slot[f.body[i]] = unsigned(i);
  std::vector<unsigned> slots(3 * f.body.size());
  for (size_t i = 0; i < f.body.size(); ++i)
    for (unsigned k = 0; k < f.body[i]->numOperands; ++k)
      slots[3 * i + k] = slot.at(f.body[i]->operands[k]);
  if (resultSlot)
    *resultSlot = f.result ? slot.at(f.result) : 0;
  return slots;
}

template <class Real>
Interpreter<Real>::Interpreter(const Function &f) : f_(f) {
  operandSlots_ = operandSlots(f, &resultSlot_);
  values_.resize(f.body.size());
  if (!f.partials.empty()) {
    InstructionMap<unsigned> slot(f);
    for (size_t i = 0; i < f.body.size(); ++i)
      slot[f.body[i]] = unsigned(i);
    for (const Partial &d : f.partials)
      partialSlots_.push_back(slot.at(d.value));
  }
}

template <class Real> std::vector<Vec3<Real>> Interpreter<Real>::partials() const {
  std::vector<Vec3<Real>> out;
  out.reserve(partialSlots_.size());
  for (unsigned s : partialSlots_)
    out.push_back(values_[s]);
  return out;
}

template <class Real>
Vec3<Real> Interpreter<Real>::evaluate(const Vec3<Real> &wi, const Vec3<Real> &wo, const std::vector<Vec3d> &params) {
  for (size_t i = 0; i < f_.body.size(); ++i) {
    const Instruction &inst = *f_.body[i];
    switch (inst.op) {
    case Opcode::Const:
      values_[i] = {Real(inst.constant[0]), Real(inst.constant[1]), Real(inst.constant[2])};
      break;
    case Opcode::Param: {
      const Vec3d &p = params[inst.index];
      values_[i] = inst.type == Type::Vec3 ? Vec3<Real>{Real(p[0]), Real(p[1]), Real(p[2])}
                                           : Vec3<Real>{Real(p[0]), Real(p[0]), Real(p[0])};
      break;
    }
    case Opcode::Input:
      values_[i] = builtinValue<Real>(inst.builtin(), wi, wo);
      break;
#define BRDF_Elementwise_OPCODE(Enum, ...) case Opcode::Enum:
#define BRDF_Logic_OPCODE(Enum, ...) case Opcode::Enum:
#define BRDF_Special_OPCODE(Enum, ...) case Opcode::Enum:
#include "brdf/Opcodes.def"
    {
      Vec3<Real> operands[3];
      for (unsigned k = 0; k < inst.numOperands; ++k)
        operands[k] = values_[operandSlots_[3 * i + k]];
      values_[i] = evaluateInstruction<Real>(inst, operands);
    }
    }
  }
  if (f_.body.empty())
    return {Real(NAN), Real(NAN), Real(NAN)};
  return values_[resultSlot_];
}

#define BRDF_INSTANTIATE(Real)                                                                     \
  template Vec3<Real> builtinValue<Real>(Builtin, const Vec3<Real> &, const Vec3<Real> &);         \
  template Vec3<Real> evaluateInstruction<Real>(const Instruction &, const Vec3<Real> *);          \
  template class Interpreter<Real>;
BRDF_INSTANTIATE(float)
BRDF_INSTANTIATE(double)
BRDF_INSTANTIATE(long double)

} // namespace brdf
