// Fitting a BRDF's parameters to measurements (docs/fitting.md): the
// residuals and their Jacobian come from the formula's own derivative (the
// derivative transform, brdf/Derivative.h, then -O2), evaluated on every
// core; Ceres Solver minimises the loss within the parameters' declared
// ranges (box-constrained Levenberg-Marquardt) from several starts.
#pragma once
#include "brdf/Expected.h"
#include "brdf/Function.h"
#include "brdf/MeasuredData.h"
#include <functional>
#include <string>
#include <vector>

namespace brdf {

// What a residual is, per sample and channel, for model m and datum d
// (docs/fitting.md): m - d; (m - d) / max(d, 1e-3); log(1 + m) - log(1 + d);
// (m - d) cos(theta_i).
enum class FitLoss { L2, Relative, Log, CosineWeighted };
std::string_view fitLossName(FitLoss loss);
Expected<FitLoss> fitLossNamed(std::string_view name);

struct FitOptions {
  std::vector<std::string> params; // empty: every float and colour parameter
  FitLoss loss = FitLoss::L2;
  unsigned starts = 4;             // the defaults first, then Halton points in the ranges
  unsigned threads = 2;
  unsigned maxIterations = 100;
  // The C++ compiler that builds the model's generated code (eval_grad) for
  // the evaluations; empty: the interpreter evaluates them.
  std::string compiler = "c++";
  // Progress, one line per start (brdf-fit prints it on stderr unless -q),
  // and what the user must hear even so (the compiler fell back).
  std::function<void(const std::string &)> progress, warning;
};

struct FitStart {
  std::vector<double> initial, final; // the fitted components, in order
  double cost = 0;                    // Ceres's: half the sum of squared residuals
  unsigned iterations = 0;            // steps taken, successful or not
  std::string termination;            // CONVERGENCE, NO_CONVERGENCE, ...
  std::string message;                // Ceres's reason
};

struct FitResult {
  // Every parameter's value after the fit (the others keep their defaults).
  std::vector<Vec3d> values;
  std::vector<unsigned> fitted;       // the parameters fitted, as indices
  std::vector<std::string> components; // "alpha", "kd.r", ...: FitStart's order
  size_t samples = 0;
  Vec3d rms{};          // per channel: sqrt(mean (m - d)^2), whatever the loss
  Vec3d relativeRms{};  // rms / sqrt(mean d^2); NaN where the data are all 0
  std::vector<FitStart> starts;
  size_t best = 0;      // the start with the lowest cost
  std::string report;   // Ceres's FullReport of the best start
  double seconds = 0;
  double evaluations = 0; // model evaluations (value and gradient), all starts
  size_t nonFinite = 0;   // residuals where the model is not finite at the fit (they count as 0)
  std::string evaluator;  // what evaluated the model: generated code or the interpreter
};

// Fits `model`'s parameters to `data`. Fails on a wrong parameter name, no
// parameter to fit, or data with no finite value.
Expected<FitResult> fitBrdf(const Function &model, const std::vector<MeasuredSample> &data, const FitOptions &options);

} // namespace brdf
