// Evaluation in IEEE binary16 (GLSL ES mediump at its narrowest): every
// builtin, parameter, constant and instruction result rounded to fp16
// (nearest-even, overflow past 65504 to infinity, subnormals kept), the
// operation itself computed in float, as fp16 ALUs behave to within an ulp.
#pragma once
#include "brdf/Interpreter.h"

namespace brdf {

float roundToHalf(float x);

class HalfInterpreter {
public:
  explicit HalfInterpreter(const Function &f);
  Vec3<float> evaluate(const Vec3d &wi, const Vec3d &wo, const std::vector<Vec3d> &params);
  const std::vector<Vec3<float>> &values() const { return values_; }
  unsigned operandIndex(size_t i, unsigned k) const { return operandSlots_[3 * i + k]; }

private:
  const Function &f_;
  std::vector<Vec3<float>> values_;
  std::vector<unsigned> operandSlots_;
  unsigned resultSlot_ = 0;
};

} // namespace brdf
