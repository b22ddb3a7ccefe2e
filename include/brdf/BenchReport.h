// brdf-bench's tables and headlines from its rows: in the library, so the
// tool only parses options and writes files.
#pragma once
#include "brdf/Expected.h"
#include "brdf/Benchmark.h"
#include "brdf/CommandLine.h"
#include "brdf/ParetoPlot.h"
#include <string>
#include <vector>

namespace brdf {

struct BenchReport {
  std::string markdown, csv, json; // one row per measurement
  std::string summary;             // the headlines, at the first flag set
  // An approx variant whose measured double error exceeds its budget, each
  // as "BRDF VARIANT: measured error E exceeds the budget B".
  std::vector<std::string> brokenClaims;
  std::vector<ParetoSeries> pareto; // eval_batch time against error, per BRDF
};

// `flags` is the flag set the headlines and the Pareto plot are read at.
BenchReport makeBenchReport(const std::vector<BenchRow> &rows, const std::string &flags);

// The inputs (files, or folders searched for .brdf), --variants, --flags,
// --cxx ($CXX, else c++), --baselines, --work-dir and --repetitions, or fails
// with the error.
Status benchOptionsFromCommandLine(const CommandLine &cl, BenchOptions &options);

} // namespace brdf
