// The fit: the model differentiated with respect to the chosen parameters
// and optimised at -O2 (value and gradient share their work), the samples
// cut into blocks, one Ceres residual block each, which Ceres evaluates on
// every thread; Levenberg-Marquardt within the parameters' ranges from
// several starts, the lowest cost kept.
#include "brdf/Fit.h"
#include "CompiledModel.h"
#include "brdf/Derivative.h"
#include "brdf/Expansions.h"
#include "brdf/Pipeline.h"
#include <ceres/ceres.h>
#include <fmt/format.h>
#include <atomic>
#include <chrono>
#include <thread>
#include <cmath>

namespace brdf {

std::string_view fitLossName(FitLoss loss) {
  switch (loss) {
  case FitLoss::L2: return "l2";
  case FitLoss::Relative: return "rel";
  case FitLoss::Log: return "log";
  case FitLoss::CosineWeighted: return "cosine-weighted";
  }
  return "l2";
}

Expected<FitLoss> fitLossNamed(std::string_view name) {
  for (FitLoss loss : {FitLoss::L2, FitLoss::Relative, FitLoss::Log, FitLoss::CosineWeighted})
    if (name == fitLossName(loss))
      return loss;
  return failure("unknown loss '" + std::string(name) + "'; the losses are l2, rel, log and cosine-weighted");
}

namespace {

constexpr size_t kBlockSamples = 2048;
constexpr double kRelativeFloor = 1e-3;

// Where fitted component j lives: parameter, component.
struct Component {
  unsigned param, component;
};

class Model {
public:
  Model(Function f, std::vector<Vec3d> base, std::vector<Component> components, FitLoss loss,
        std::unique_ptr<CompiledModel> compiled)
      : f_(std::move(f)), base_(std::move(base)), components_(std::move(components)), loss_(loss),
        compiled_(std::move(compiled)) {}

  std::vector<Vec3d> values(const double *x) const {
    std::vector<Vec3d> v = base_;
    for (size_t j = 0; j < components_.size(); ++j) {
      Vec3d &p = v[components_[j].param];
      if (f_.params[components_[j].param].kind == ParamKind::Color)
        p[components_[j].component] = x[j];
      else
        p = {x[j], x[j], x[j]};
    }
    return v;
  }

  // Residuals (3 per sample) and, where `jacobian` is not null, their
  // derivatives (3 rows of m per sample, row-major) at x.
  void evaluate(const double *x, const MeasuredSample *samples, size_t n, double *residuals, double *jacobian) const {
    std::vector<Vec3d> params = values(x);
    const size_t m = components_.size();
    // The values and partials of every sample: generated code, or the
    // interpreter where it could not be compiled.
    std::vector<double> rgb(3 * n), grad(3 * m * n);
    if (compiled_) {
      std::vector<double> flat;
      for (const Vec3d &p : params)
        flat.insert(flat.end(), p.begin(), p.end());
      compiled_->evaluate(flat.data(), samples, n, rgb.data(), grad.data());
    } else {
      Interpreter<double> interpreter(f_);
      for (size_t s = 0; s < n; ++s) {
        Vec3d value = interpreter.evaluate(samples[s].wi, samples[s].wo, params);
        std::vector<Vec3d> partials = interpreter.partials();
        for (unsigned c = 0; c < 3; ++c) {
          rgb[3 * s + c] = value[c];
          for (size_t j = 0; j < m; ++j)
            grad[3 * (m * s + j) + c] = partials[j][c];
        }
      }
    }
    for (size_t s = 0; s < n; ++s) {
      const MeasuredSample &sample = samples[s];
      // Data hold f_r; an @cosine model's value holds the cosine too.
      if (f_.cosineIncluded)
        for (unsigned c = 0; c < 3; ++c) {
          rgb[3 * s + c] /= sample.wi[2];
          for (size_t j = 0; j < m; ++j)
            grad[3 * (m * s + j) + c] /= sample.wi[2];
        }
      for (unsigned c = 0; c < 3; ++c) {
        double model = rgb[3 * s + c], datum = sample.rgb[c], residual, slope;
        switch (loss_) {
        case FitLoss::L2: residual = model - datum, slope = 1; break;
        case FitLoss::Relative:
          slope = 1 / std::max(datum, kRelativeFloor);
          residual = (model - datum) * slope;
          break;
        case FitLoss::Log:
          residual = std::log1p(model) - std::log1p(datum);
          slope = 1 / (1 + model);
          break;
        case FitLoss::CosineWeighted:
          slope = sample.wi[2];
          residual = (model - datum) * slope;
          break;
        }
        // A model that is not finite at a sample (a grazing pair) gives no
        // information there rather than stopping the solver; the same test
        // whether Ceres asks for the Jacobian or not, so its cost-only and
        // full evaluations agree.
        bool finite = std::isfinite(residual);
        for (size_t j = 0; j < m && finite; ++j)
          finite = std::isfinite(grad[3 * (m * s + j) + c] * slope);
        residuals[3 * s + c] = finite ? residual : 0;
        for (size_t j = 0; jacobian && j < m; ++j)
          jacobian[(3 * s + c) * m + j] = finite ? grad[3 * (m * s + j) + c] * slope : 0;
      }
    }
    evaluations_.fetch_add(double(n), std::memory_order_relaxed);
  }

  size_t dimension() const { return components_.size(); }
  double evaluations() const { return evaluations_.load(); }

private:
  Function f_;
  std::vector<Vec3d> base_;
  std::vector<Component> components_;
  FitLoss loss_;
  std::unique_ptr<CompiledModel> compiled_;
  mutable std::atomic<double> evaluations_{0};
};

// Every sample in one residual block, evaluated in blocks of samples on
// `threads` threads: each residual is computed alone, and Ceres sums them
// in one order, so the fit is the same whatever the thread count (Ceres's
// own threads sum in the order they finish).
class AllSamplesCost final : public ceres::CostFunction {
public:
  AllSamplesCost(const Model &model, const std::vector<MeasuredSample> &samples, unsigned threads)
      : model_(model), samples_(samples), threads_(std::max(1u, threads)) {
    set_num_residuals(int(3 * samples.size()));
    mutable_parameter_block_sizes()->push_back(int(model.dimension()));
  }
  bool Evaluate(double const *const *parameters, double *residuals, double **jacobians) const override {
    const size_t n = samples_.size(), m = model_.dimension();
    std::atomic<size_t> next{0};
    auto work = [&] {
      for (size_t b; (b = next.fetch_add(kBlockSamples)) < n;) {
        size_t count = std::min(kBlockSamples, n - b);
        model_.evaluate(parameters[0], samples_.data() + b, count, residuals + 3 * b,
                        jacobians && jacobians[0] ? jacobians[0] + 3 * b * m : nullptr);
      }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads_ && size_t(t) * kBlockSamples < n; ++t)
      pool.emplace_back(work);
    work();
    for (std::thread &t : pool)
      t.join();
    return true;
  }

private:
  const Model &model_;
  const std::vector<MeasuredSample> &samples_;
  unsigned threads_;
};

double halton(unsigned index, unsigned base) {
  double f = 1, r = 0;
  for (; index > 0; index /= base) {
    f /= base;
    r += f * (index % base);
  }
  return r;
}

constexpr unsigned kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53};

} // namespace

Expected<FitResult> fitBrdf(const Function &source, const std::vector<MeasuredSample> &data, const FitOptions &options) {
  auto start = std::chrono::steady_clock::now();
  Function f = withoutPartials(source);
  // A parameter whose range is one value is held there, not fitted.
  Expected<std::vector<unsigned>> chosen = gradientParameters(f, options.params);
  if (!chosen)
    return failure(chosen.error());
  std::vector<std::string> names;
  for (unsigned index : *chosen)
    if (!(f.params[index].range && f.params[index].range->first == f.params[index].range->second))
      names.push_back(f.params[index].name);
  if (names.empty())
    return failure(chosen->empty() ? "'" + f.name + "' has no float or colour parameter to fit"
                                   : "every parameter chosen has a range of one value: nothing to fit");
  Pipeline pipeline;
  pipeline.level = 2;
  pipeline.gradient = names;
  if (Status ran = runPipeline(f, pipeline); !ran)
    return failure(ran.error());
  if (data.empty())
    return failure("no samples to fit");

  FitResult result;
  std::vector<Component> components;
  std::vector<double> lower, upper, initial;
  for (const Partial &d : f.partials) {
    const Parameter &p = f.params[d.param];
    components.push_back({d.param, d.component});
    result.components.push_back(partialName(f, d));
    if (result.fitted.empty() || result.fitted.back() != d.param)
      result.fitted.push_back(d.param);
    double lo = p.range ? p.range->first : -HUGE_VAL, hi = p.range ? p.range->second : HUGE_VAL;
    lower.push_back(lo);
    upper.push_back(hi);
    initial.push_back(std::clamp(p.defaultValue[d.component], lo, hi));
  }
  const size_t m = components.size();
  if (m > std::size(kPrimes))
    return failure("fitting " + std::to_string(m) + " components; brdf-fit takes at most " +
                   std::to_string(std::size(kPrimes)));
  std::unique_ptr<CompiledModel> compiled;
  result.evaluator = "the reference interpreter";
  if (!options.compiler.empty()) {
    Expected<std::unique_ptr<CompiledModel>> built = CompiledModel::compile(f, options.compiler);
    if (built) {
      compiled = std::move(*built);
      result.evaluator = compiled->description();
    } else if (options.warning) {
      options.warning(built.error() + "; evaluating with the interpreter");
    }
  }
  if (options.progress)
    options.progress("evaluating with " + result.evaluator);
  Model model(cloneFunction(f), defaultParamValues(f), components, options.loss, std::move(compiled));
  result.samples = data.size();

  for (unsigned s = 0; s < std::max(1u, options.starts); ++s) {
    FitStart run;
    std::vector<double> x = initial;
    for (size_t j = 0; s > 0 && j < m; ++j) {
      // (Index s + 1: Halton's first point in base 2 is 1/2, which would put
      // an unranged parameter back at its default.)
      double u = halton(s + 1, kPrimes[j]);
      if (std::isfinite(lower[j]) && std::isfinite(upper[j]))
        x[j] = lower[j] + u * (upper[j] - lower[j]);
      else
        x[j] = initial[j] == 0 ? u : initial[j] * std::exp2(2 * u - 1);
    }
    run.initial = x;
    ceres::Problem problem;
    problem.AddResidualBlock(new AllSamplesCost(model, data, options.threads), nullptr, x.data());
    for (size_t j = 0; j < m; ++j) {
      if (std::isfinite(lower[j]))
        problem.SetParameterLowerBound(x.data(), int(j), lower[j]);
      if (std::isfinite(upper[j]))
        problem.SetParameterUpperBound(x.data(), int(j), upper[j]);
    }
    ceres::Solver::Options solverOptions;
    solverOptions.minimizer_type = ceres::TRUST_REGION;
    solverOptions.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    solverOptions.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
    solverOptions.num_threads = 1; // the cost function has its own (AllSamplesCost)
    solverOptions.max_num_iterations = int(options.maxIterations);
    solverOptions.function_tolerance = 1e-10;
    solverOptions.parameter_tolerance = 1e-10;
    solverOptions.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(solverOptions, &problem, &summary);
    run.final = x;
    run.cost = summary.final_cost;
    run.iterations = unsigned(summary.num_successful_steps + summary.num_unsuccessful_steps);
    run.message = summary.message;
    run.termination = ceres::TerminationTypeToString(summary.termination_type);
    if (options.progress)
      options.progress("start " + std::to_string(s + 1) + "/" + std::to_string(std::max(1u, options.starts)) +
                       ": cost " + fmt::format("{:.6g}", run.cost) + " after " + std::to_string(run.iterations) +
                       " iterations (" + run.termination + ")");
    // A start Ceres failed has no cost to compare (its final_cost is -1).
    const bool failed = run.termination == "FAILURE" || !std::isfinite(run.cost) || run.cost < 0;
    const FitStart *best = result.starts.empty() ? nullptr : &result.starts[result.best];
    const bool bestFailed = !best || best->termination == "FAILURE" || !std::isfinite(best->cost) || best->cost < 0;
    if (!best || (!failed && (bestFailed || run.cost < best->cost))) {
      result.best = result.starts.size();
      result.report = summary.FullReport();
    }
    result.starts.push_back(std::move(run));
  }

  const FitStart &bestStart = result.starts[result.best];
  if (bestStart.termination == "FAILURE" || !std::isfinite(bestStart.cost) || bestStart.cost < 0)
    return failure("the solver failed from every start (" + bestStart.message +
                   "): is a value in the data or of the model infinite?");
  const std::vector<double> &best = bestStart.final;
  result.values = model.values(best.data());
  // The plain residual at the fit, whatever the loss minimised.
  Interpreter<double> interpreter(f);
  Vec3d squared{}, dataSquared{};
  for (const MeasuredSample &s : data) {
    Vec3d v = interpreter.evaluate(s.wi, s.wo, result.values);
    for (unsigned c = 0; c < 3; ++c)
      if (std::isfinite(v[c])) {
        squared[c] += (v[c] - s.rgb[c]) * (v[c] - s.rgb[c]);
        dataSquared[c] += s.rgb[c] * s.rgb[c];
      } else {
        ++result.nonFinite;
      }
  }
  if (result.nonFinite == 3 * data.size())
    return failure("'" + f.name + "' is not finite at any sample at the fitted parameters: nothing was fitted");
  for (unsigned c = 0; c < 3; ++c) {
    result.rms[c] = std::sqrt(squared[c] / double(data.size()));
    result.relativeRms[c] = dataSquared[c] > 0 ? std::sqrt(squared[c] / dataSquared[c]) : NAN;
  }
  result.evaluations = model.evaluations();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

} // namespace brdf
