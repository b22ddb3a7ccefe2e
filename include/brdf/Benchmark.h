// brdf-bench: run time against error. Each variant of a BRDF (a pipeline,
// an error budget, or a hand-written baseline) becomes a C++ header; one
// generated harness per BRDF and compiler flag set times every variant
// with warm-up and repetitions (median and median absolute deviation, core
// cycles) and prints its values at the stress set's non-degenerate points,
// which are compared with the long double interpreter on the source.
// docs/tools/brdf-bench.md.
#pragma once
#include "brdf/Expected.h"
#include <functional>
#include <string>
#include <vector>

namespace brdf {

struct BenchVariant {
  std::string label;          // "O2", "approx 1e-3", "baseline"
  unsigned level = 2;         // -O level
  double maxRelativeError = 0; // --max-rel-error, 0 for none
  bool baseline = false;      // the hand-written header instead
};

// Parses "O0,O2,E1e-3,baseline"; fails with an error.
Status parseBenchVariants(const std::string &list, std::vector<BenchVariant> &out);

struct BenchOptions {
  std::vector<std::string> inputs; // .brdf files
  std::vector<BenchVariant> variants;
  std::vector<std::string> flagSets = {"-O3 -march=native", "-O2"};
  std::string compiler = "c++";
  std::string baselineDir = "bench/baselines"; // <stem>.h per BRDF
  std::string workDir;                         // where headers, harnesses and binaries go
  unsigned repetitions = 21;
  unsigned timingPairs = 1024; // 24 KiB of directions: they stay in L1/L2
  std::function<void(const std::string &)> progress;
};

struct BenchRow {
  std::string brdf, flags, variant, kind; // kind: float (one call each), double, batch (eval_batch)
  double nanoseconds = 0, spread = 0, cycles = 0;
  double maxRelative = 0, meanRelative = 0;
  size_t instructions = 0; // IR instructions of the variant (0 for a baseline)
  double budget = 0;       // the variant's --max-rel-error
  // eval_batch rows of generated variants: the issue bound of its loop's
  // object code per evaluation (brdf/IssueBound.h); 0 when unknown or when
  // the loop branches (loopJumps of them), where there is no bound.
  double issueBoundCycles = 0;
  size_t loopJumps = 0;
};

// Runs everything; fails with an error (a compiler failure says which file).
Status runBenchmarks(const BenchOptions &options, std::vector<BenchRow> &rows);

} // namespace brdf
