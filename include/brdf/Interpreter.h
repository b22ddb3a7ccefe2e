// The reference interpreter: evaluates a BRDF's IR at one pair of
// directions in the local shading frame (N = +z, T = +x, B = +y). Double
// precision is the language's reference; float and long double exist so
// precision can be measured against it.
#pragma once
#include "brdf/Function.h"
#include <array>
#include <vector>

namespace brdf {

template <class Real> using Vec3 = std::array<Real, 3>;
using Vec3d = Vec3<double>;

// For each instruction, the body index of each of its operands (3 slots
// per instruction), and the result's index: what an evaluator indexes by.
std::vector<unsigned> operandSlots(const Function &f, unsigned *resultSlot = nullptr);

// Each parameter's default, in the order of Function::params.
std::vector<Vec3d> defaultParamValues(const Function &f);

// The value of builtin `b` for incident direction wi and outgoing wo.
template <class Real> Vec3<Real> builtinValue(Builtin b, const Vec3<Real> &wi, const Vec3<Real> &wo);

// One instruction applied to its operands' values (a float uses [0] and
// carries its value in all three lanes). Const, Param and Input are leaves
// and are not evaluated here. Constant folding calls this too, so folding
// and interpretation can never disagree.
template <class Real> Vec3<Real> evaluateInstruction(const Instruction &inst, const Vec3<Real> *operands);

template <class Real> class Interpreter {
public:
  explicit Interpreter(const Function &f);
  // The program's value (f_r, or the shading value of an @cosine file),
  // a float result broadcast to the three channels.
  Vec3<Real> evaluate(const Vec3<Real> &wi, const Vec3<Real> &wo, const std::vector<Vec3d> &params);
  // The function's partials (Function::partials, in order) at the point
  // of the last evaluate, each broadcast to three channels like the value.
  std::vector<Vec3<Real>> partials() const;
  // Every instruction's value from the last evaluate, indexed like f.body:
  // brdf-check walks them to find where a NaN or Inf began.
  const std::vector<Vec3<Real>> &values() const { return values_; }
  // The body index of operand k of instruction i.
  unsigned operandIndex(size_t i, unsigned k) const { return operandSlots_[3 * i + k]; }

private:
  const Function &f_;
  std::vector<Vec3<Real>> values_;
  std::vector<unsigned> operandSlots_; // 3 per instruction
  unsigned resultSlot_ = 0;
  std::vector<unsigned> partialSlots_;
};

extern template class Interpreter<float>;
extern template class Interpreter<double>;
extern template class Interpreter<long double>;

} // namespace brdf
