#include "brdf/ReducedPrecision.h"
#include <cmath>
#include <unordered_map>

namespace brdf {

float roundToHalf(float x) {
  if (!std::isfinite(x))
    return x;
  float a = std::fabs(x);
  // 65504 is the largest fp16; halfway to the next binade's first value rounds up.
  if (a >= 65520.0f)
    return std::copysign(INFINITY, x);
  float quantum;
  if (a < 0x1p-14f) {
    quantum = 0x1p-24f; // subnormals
  } else {
    int e;
    std::frexp(a, &e);               // a = m * 2^e, m in [0.5, 1)
    quantum = std::ldexp(1.0f, e - 11); // 11 significant bits
  }
  return std::copysign(std::nearbyint(a / quantum) * quantum, x);
}

HalfInterpreter::HalfInterpreter(const Function &f) : f_(f) {
  operandSlots_ = operandSlots(f, &resultSlot_);
  values_.resize(f.body.size());
}

Vec3<float> HalfInterpreter::evaluate(const Vec3d &wi, const Vec3d &wo, const std::vector<Vec3d> &params) {
  auto round3 = [](Vec3<float> v) { return Vec3<float>{roundToHalf(v[0]), roundToHalf(v[1]), roundToHalf(v[2])}; };
  auto toFloat = [](const Vec3d &v) { return Vec3<float>{float(v[0]), float(v[1]), float(v[2])}; };
  Vec3<float> i = round3(toFloat(wi)), o = round3(toFloat(wo));
  for (size_t n = 0; n < f_.body.size(); ++n) {
    const Instruction &inst = *f_.body[n];
    Vec3<float> v;
    switch (inst.op) {
    case Opcode::Const: v = toFloat(inst.constant); break;
    case Opcode::Param: {
      const Vec3d &p = params[inst.index];
      v = inst.type == Type::Vec3 ? toFloat(p) : Vec3<float>{float(p[0]), float(p[0]), float(p[0])};
      break;
    }
    case Opcode::Input: v = builtinValue<float>(inst.builtin(), i, o); break;
#define BRDF_Elementwise_OPCODE(Enum, ...) case Opcode::Enum:
#define BRDF_Logic_OPCODE(Enum, ...) case Opcode::Enum:
#define BRDF_Special_OPCODE(Enum, ...) case Opcode::Enum:
#include "brdf/Opcodes.def"
    {
      Vec3<float> operands[3];
      for (unsigned k = 0; k < inst.numOperands; ++k)
        operands[k] = values_[operandSlots_[3 * n + k]];
      v = evaluateInstruction<float>(inst, operands);
    }
    }
    values_[n] = round3(v);
  }
  if (!f_.result)
    return {NAN, NAN, NAN};
  return values_[resultSlot_];
}

} // namespace brdf
