// brdf-bench: run time against error for BRDFs and their variants. The
// measuring is lib/Bench; this prints and writes the tables and the
// Pareto plot. See docs/tools/brdf-bench.md.
#include "brdf/BenchReport.h"
#include "brdf/OutputFile.h"
#include "brdf/ToolSupport.h"
#include <filesystem>
#include <iostream>

using namespace brdf;

static const char *kUsage =
    "usage: brdf-bench [--variants=LIST] [--flags=FLAGS]... [--cxx=COMPILER] [--baselines=DIR]\n"
    "                  [--repetitions=N] [--out-dir=DIR] [--work-dir=DIR] INPUT...\n"
    "\n"
    "Times each variant of each BRDF (an INPUT may be a directory: every .brdf in it)\n"
    "compiled by the system compiler, and measures its error against the source in\n"
    "long double at the stress set's non-degenerate points. Prints a Markdown table;\n"
    "with --out-dir also writes bench.md, bench.csv, bench.json, pareto.svg and\n"
    "pareto.png. Exits 1 when an approx variant's measured error (double) exceeds its\n"
    "budget.\n"
    "\n"
    "options:\n"
    "  --variants=LIST       O0..O3, E<budget> (-O2 --max-rel-error), baseline (the\n"
    "                        hand-written header of the same name), simd (the\n"
    "                        hand-written vector kernel in DIR/simd); default\n"
    "                        O0,O2,E1e-2,E1e-3,E1e-4,baseline\n"
    "  --flags=FLAGS         a compiler flag set; repeatable (default '-O3 -march=native'\n"
    "                        and '-O2')\n"
    "  --cxx=COMPILER        default: $CXX, else c++\n"
    "  --baselines=DIR       hand-written baselines (default bench/baselines)\n"
    "  --repetitions=N       timed repetitions after warm-up (default 21)\n";

static int toolMain(int argc, char **argv) {
  std::vector<OptionSpec> specs = {{"--variants", true}, {"--flags", true, true}, {"--cxx", true},
                                   {"--baselines", true}, {"--repetitions", true}, {"--out-dir", true},
                                   {"--work-dir", true}};
  int status;
  auto cl = parseToolCommandLine("brdf-bench", argc, argv, specs, kUsage, status);
  if (!cl)
    return status;
  BenchOptions options;
  if (Status e = benchOptionsFromCommandLine(*cl, options); !e)
    return fail("brdf-bench", e.error());
  options.progress = [](const std::string &s) { std::cerr << "brdf-bench: " << s << "\n"; };
  std::vector<BenchRow> rows;
  if (Status e = runBenchmarks(options, rows); !e)
    return fail("brdf-bench", e.error());

  const std::string &flags = options.flagSets.front();
  BenchReport report = makeBenchReport(rows, flags);
  for (const std::string &claim : report.brokenClaims)
    std::cerr << "brdf-bench: " << claim << "\n";
  std::cout << report.markdown << "\n" << report.summary;
  if (auto dir = cl->value("--out-dir")) {
    // All five files or none (issue #34, G18: a full disk left some).
    std::vector<std::pair<std::string, std::string>> files = {
        {"bench.md", report.markdown + "\n" + report.summary}, {"bench.csv", report.csv}, {"bench.json", report.json}};
    for (const char *plot : {"pareto.svg", "pareto.png"}) {
      Expected<std::string> drawn = paretoPlotBytes(report.pareto, "eval_batch time against error (" + flags + ")", plot);
      if (!drawn)
        return fail("brdf-bench", drawn.error());
      files.push_back({plot, std::move(*drawn)});
    }
    if (Status e = writeFilesAtomically(*dir, files); !e)
      return fail("brdf-bench", e.error());
  }
  return report.brokenClaims.empty() ? 0 : 1;
}

int main(int argc, char **argv) { return runTool("brdf-bench", argc, argv, toolMain); }
