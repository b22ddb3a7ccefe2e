// The lobes of a formula, for importance sampling (docs/sampling.md): the
// result is split into its summands, each summand into the factors of its
// product, and a factor that depends on the directions only through N.H
// (or only through R.O) is the summand's distribution. Its shape, found by
// evaluating it, names the family -- GGX, Beckmann, a power of N.H, a
// power of R.O -- whatever way the formula writes it (N.H^2 or
// dot(N, H) * dot(N, H), through user functions, folded or not). Every
// other summand is sampled by the cosine.
//
// The plan holds, per lobe, two small functions in IR, cut from the
// formula itself: the sum of the lobe's summands (their luminance weighs
// the lobes at run time) and, for a family with a parameter, that parameter (alpha
// or the exponent) as an expression of the BRDF's parameters. Targets
// print them and the interpreter evaluates them, so every sampler uses the
// same numbers.
#pragma once
#include "brdf/Function.h"
#include "brdf/Remark.h"
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace brdf {

// Numbered as the C++ runtime's kLobe* constants (targets/CPP/CppSampling.inc).
enum class LobeKind : int { Cosine = 0, GGX = 1, Beckmann = 2, BlinnPhong = 3, Phong = 4 };

// "cosine", "ggx", "beckmann", "blinn-phong", "phong": the reflection's names.
const char *lobeKindName(LobeKind kind);
// The routine that samples it, in words, for remarks and docs.
const char *lobeRoutine(LobeKind kind);

struct SamplingLobe {
  LobeKind kind = LobeKind::Cosine;
  // The sum of the summands this lobe samples (a float or a colour), a
  // function of I, O and the parameters (the BRDF's parameter list,
  // unchanged); its luminance weighs the lobe.
  Function weight;
  // alpha (GGX, Beckmann) or the exponent (Blinn-Phong, Phong): a float
  // function of the parameters only. Empty for the cosine lobe.
  std::optional<Function> parameter;
};

// The most lobes a plan holds, the cosine lobe included; a summand beyond
// them is sampled by the cosine.
constexpr size_t kMaxSamplingLobes = 16;

struct SamplingPlan {
  // The cosine lobe first (every plan has it: it samples what no lobe
  // matched, and takes a share of each glossy lobe's probability), then
  // one lobe per recognised summand.
  std::vector<SamplingLobe> lobes;
  // One per summand: what it was recognised as, or why it fell back.
  std::vector<Remark> remarks;
  // The lobes' names joined by "+" ("cosine", "cosine+ggx"): the
  // reflection's strategy.
  std::string strategy() const;
};

// The factors of a product and their exponents (+1, -1): through *, /,
// negation, splats, and the guard's divisor select(|v| < eps, eps, v) as v.
std::vector<std::pair<const Instruction *, int>> productFactors(const Instruction *x);

// The plan for `f` (verified IR at any -O level).
SamplingPlan planSampling(const Function &f);

} // namespace brdf
