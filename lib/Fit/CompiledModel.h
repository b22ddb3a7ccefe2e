// The model of a fit as generated code: the C++ target's eval_grad of the
// differentiated function, compiled by the system's C++ compiler into a
// shared object and loaded (dlopen), for the fit's many evaluations. The
// interpreter remains the fallback where no compiler is found.
#pragma once
#include "brdf/Expected.h"
#include "brdf/Function.h"
#include "brdf/MeasuredData.h"
#include <memory>
#include <string>

namespace brdf {

class CompiledModel {
public:
  // Compiles `f` (with its partials) with `compiler` (a command: "c++"),
  // or fails with the compiler's message.
  static Expected<std::unique_ptr<CompiledModel>> compile(const Function &f, const std::string &compiler);
  ~CompiledModel();
  CompiledModel(const CompiledModel &) = delete;
  CompiledModel &operator=(const CompiledModel &) = delete;

  // For samples[0 .. n): rgb (3 per sample) and the partials (3 per partial
  // per sample, partial-major within a sample), at the parameter values
  // `values` (3 per parameter of f, in order). Thread-safe.
  void evaluate(const double *values, const MeasuredSample *samples, size_t n, double *rgb, double *grad) const {
    function_(values, reinterpret_cast<const double *>(samples), n, rgb, grad);
  }
  const std::string &description() const { return description_; }

private:
  using EvaluateFunction = void (*)(const double *, const double *, size_t, double *, double *);
  CompiledModel() = default;
  void *handle_ = nullptr;
  EvaluateFunction function_ = nullptr;
  std::string description_;
};

} // namespace brdf
