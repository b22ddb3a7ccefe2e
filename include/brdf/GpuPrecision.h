// Evaluation as a GPU may compute it: every operation's result off by as
// much as the GPU specifications allow it to be (the precision tables of
// GLSL 4.60 / Vulkan, "Precision and Operation of SPIR-V Instructions", and
// of WGSL, "Accuracy of Concrete Floating Point Expressions", which agree):
// +, -, * correctly rounded, / 2.5 ulp, exp and exp2 3 + 2|x| ulp, log and
// log2 3 ulp (2^-21 absolute inside [0.5, 2]), inversesqrt 2 ulp, sqrt
// inherited from 1 / inversesqrt, pow from exp2(y log2 x), sin and cos
// 2^-11 absolute, tan from sin / cos, atan and atan2 4096 ulp, asin and
// acos from atan2 with sqrt(1 - x^2), and the vector operations from their
// arithmetic. Each trial pushes every allowance one way or the other (all
// up, all down, then pseudo-random signs): brdf-check --precision=gpu takes
// the worst over its trials, a sampled worst case, not a proof.
#pragma once
#include "brdf/Interpreter.h"
#include <cstdint>

namespace brdf {

class GpuErrorSimulator {
public:
  explicit GpuErrorSimulator(const Function &f);
  // The value with every allowance pushed by trial `trial`'s signs.
  Vec3d evaluate(const Vec3d &wi, const Vec3d &wo, const std::vector<Vec3d> &params, uint32_t trial);

private:
  // The function as a GPU runs it: every composite expanded.
  Function f_;
  std::vector<Vec3d> values_;
  std::vector<unsigned> operandSlots_;
  unsigned resultSlot_ = 0;
};

// How far (absolute) a GPU may put `value`, the result of `inst` on
// `operands`, in lane `lane`: the table above.
double gpuAllowance(const Instruction &inst, const Vec3d *operands, const Vec3d &value, unsigned lane);

// Whether `f` calls a builtin whose GPU allowance exceeds float's by far
// (acos, asin, atan, atan2: 4096 ulp; sin, cos, tan: 2^-11 absolute):
// what --precise-math replaces.
bool usesCoarseGpuBuiltins(const Function &f);

} // namespace brdf
