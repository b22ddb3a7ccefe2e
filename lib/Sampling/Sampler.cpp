#include "brdf/Sampler.h"
#include <algorithm>
#include <cmath>
#include <limits>

namespace brdf {
namespace sampling_runtime {
#include "CppSampling.inc"
} // namespace sampling_runtime

namespace {
using Lobes = std::vector<sampling_runtime::SamplingLobe<double>>;
} // namespace

Sampler::Sampler(const Function &f, const SamplingPlan &plan) : f_(f), plan_(plan), eval_(f) {
  weights_.reserve(plan.lobes.size());
  parameters_.reserve(plan.lobes.size());
  for (const SamplingLobe &lobe : plan.lobes) {
    weights_.emplace_back(lobe.weight);
    parameters_.emplace_back(lobe.parameter ? *lobe.parameter : lobe.weight);
  }
}

namespace {
Lobes lobesOf(const std::vector<MixtureComponent> &mixture) {
  Lobes lobes;
  for (const MixtureComponent &m : mixture)
    lobes.push_back({int(m.kind), m.parameter, m.probability});
  return lobes;
}
} // namespace

std::vector<MixtureComponent> Sampler::mixture(const Vec3d &wo, const std::vector<Vec3d> &params) {
  const size_t n = plan_.lobes.size();
  Lobes lobes(n);
  const double o[3] = {wo[0], wo[1], wo[2]};
  for (size_t k = 0; k < n; ++k) {
    const SamplingLobe &lobe = plan_.lobes[k];
    const int kind = int(lobe.kind);
    const double parameter = lobe.parameter ? parameters_[k].evaluate(wo, wo, params)[0] : 0.0;
    double mode[3];
    sampling_runtime::lobe_mode(kind, o, mode);
    const Vec3d sum = weights_[k].evaluate({mode[0], mode[1], mode[2]}, wo, params);
    lobes[k] = sampling_runtime::lobe_at(kind, parameter, sampling_runtime::sampling_luminance(sum[0], sum[1], sum[2]),
                                         mode, o, f_.cosineIncluded);
  }
  sampling_runtime::mixture_normalise(lobes.data(), int(n), o);
  std::vector<MixtureComponent> out;
  for (size_t k = 0; k < n; ++k)
    out.push_back({LobeKind(lobes[k].kind), lobes[k].parameter, lobes[k].probability});
  return out;
}

double Sampler::pdf(const Vec3d &wi, const Vec3d &wo, const std::vector<Vec3d> &params) {
  return pdf(mixture(wo, params), wi, wo);
}

double Sampler::pdf(const std::vector<MixtureComponent> &mixture, const Vec3d &wi, const Vec3d &wo) const {
  const Lobes lobes = lobesOf(mixture);
  const double i[3] = {wi[0], wi[1], wi[2]}, o[3] = {wo[0], wo[1], wo[2]};
  return sampling_runtime::mixture_pdf(lobes.data(), int(lobes.size()), i, o);
}

Vec3d Sampler::sampleDirection(const std::vector<MixtureComponent> &mixture, double u1, double u2,
                               const Vec3d &wo) const {
  const Lobes lobes = lobesOf(mixture);
  const double o[3] = {wo[0], wo[1], wo[2]};
  double wi[3];
  sampling_runtime::mixture_sample(lobes.data(), int(lobes.size()), u1, u2, o, wi);
  return {wi[0], wi[1], wi[2]};
}

SampleResult Sampler::sample(double u1, double u2, const Vec3d &wo, const std::vector<Vec3d> &params) {
  const Lobes lobes = lobesOf(mixture(wo, params));
  const double o[3] = {wo[0], wo[1], wo[2]};
  double wi[3];
  sampling_runtime::mixture_sample(lobes.data(), int(lobes.size()), u1, u2, o, wi);
  SampleResult out;
  out.wi = {wi[0], wi[1], wi[2]};
  out.pdf = sampling_runtime::mixture_pdf(lobes.data(), int(lobes.size()), wi, o);
  if (out.pdf > 0)
    out.value = eval_.evaluate(out.wi, wo, params);
  return out;
}

} // namespace brdf
