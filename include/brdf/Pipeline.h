// A pass pipeline as data: what -O, -passes, --bind and the pass options
// of a tool ask for, and what the library's Compiler::optimize takes.
#pragma once
#include "brdf/Expected.h"
#include "brdf/Function.h"
#include "brdf/PassManager.h"
#include <optional>
#include <string>
#include <vector>

namespace brdf {

struct Pipeline {
  std::optional<unsigned> level;     // -O0..-O3, run first
  std::vector<std::string> passes;   // each "a,b,c", run after the level's passes
  PassOptions passOptions;           // --fresnel, --fast-math, --no-guard, --precision, ...
  // "NAME=VALUE" or "NAME=r,g,b": parameters made constants before any pass
  // (specialisation); binding any implies passOptions.assumeFinite.
  std::vector<std::string> bindings;
  PassRunOptions runOptions;         // --print-after-all, --verify-each, ...
  // --prune-interface: drop what the program no longer reads, after the
  // passes (bindings imply it: specialisation changes the interface).
  bool pruneInterface = false;
  // --precise-math: after the passes, precise-math (and cse, dce) gives
  // acos, asin, atan and atan2 the project's own expansions, for GPUs.
  bool preciseMath = false;
  // Verify the result (--disable-verify turns it off).
  bool verify = true;
  // --assume-hemisphere: the BRDF is 0 wherever N.I <= 0 or N.O <= 0, as
  // @hemisphere makes it (maskToHemisphere, before any pass).
  bool assumeHemisphere = false;
  // --energy-compensation: add the Kulla-Conty multiple-scattering term of
  // every recognised microfacet lobe (brdf/EnergyCompensation.h), after the
  // bindings and before any pass: it is part of the formula.
  bool energyCompensation = false;
  // --gradient[=a,b]: add the partial derivatives of the result with
  // respect to these parameters (all when empty; brdf/Derivative.h), after
  // energy compensation and before any pass, so the passes share the work.
  std::optional<std::vector<std::string>> gradient;
};

// Binds, then runs the passes on `f`. Fails with an error; on an error
// `f` may be partly transformed.
Status runPipeline(Function &f, const Pipeline &pipeline);

// Makes `f` 0 wherever N.I <= 0 or N.O <= 0, as @hemisphere does: its
// result under the hemisphere operation, unless it is there already.
void maskToHemisphere(Function &f);

// Applies "NAME=VALUE" bindings (range-checked). Fails with an error.
Status applyBindings(const std::vector<std::string> &assignments, Function &f);

} // namespace brdf
