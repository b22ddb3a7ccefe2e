// The reference sampler: importance sampling of a BRDF by its plan
// (brdf/LobeAnalysis.h), in double precision, with the routines the C++
// target copies into every header (targets/CPP/CppSampling.inc), so
// `brdf-eval --sample` is what a generated header's sample() computes.
#pragma once
#include "brdf/Interpreter.h"
#include "brdf/LobeAnalysis.h"
#include <vector>

namespace brdf {

struct SampleResult {
  Vec3d wi{};      // may lie below the surface; then pdf and value are 0
  double pdf = 0;  // per unit solid angle
  Vec3d value{};   // the BRDF's value at (wi, wo): f_r, not divided by pdf, not times the cosine
};

// One lobe of the mixture for a given wo and parameter values.
struct MixtureComponent {
  LobeKind kind = LobeKind::Cosine;
  double parameter = 0;   // alpha or the exponent, as the routine takes it
  double probability = 0; // its selection probability
};

class Sampler {
public:
  Sampler(const Function &f, const SamplingPlan &plan);
  // The mixture at wo: each lobe's parameter and selection probability.
  std::vector<MixtureComponent> mixture(const Vec3d &wo, const std::vector<Vec3d> &params);
  SampleResult sample(double u1, double u2, const Vec3d &wo, const std::vector<Vec3d> &params);
  double pdf(const Vec3d &wi, const Vec3d &wo, const std::vector<Vec3d> &params);
  // The same for a mixture computed once for wo (many samples at one wo).
  Vec3d sampleDirection(const std::vector<MixtureComponent> &mixture, double u1, double u2, const Vec3d &wo) const;
  double pdf(const std::vector<MixtureComponent> &mixture, const Vec3d &wi, const Vec3d &wo) const;

private:
  const Function &f_;
  const SamplingPlan &plan_;
  Interpreter<double> eval_;
  std::vector<Interpreter<double>> weights_, parameters_;
};

} // namespace brdf
