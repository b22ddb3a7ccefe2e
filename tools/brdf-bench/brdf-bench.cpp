// brdf-bench: run time against error for BRDFs and their variants. The
// measuring is lib/Bench; this prints and writes the tables and the
// Pareto plot. See docs/tools/brdf-bench.md.
#include "brdf/Benchmark.h"
#include "brdf/JsonText.h"
#include "brdf/OutputFile.h"
#include "brdf/ParetoPlot.h"
#include "brdf/ToolSupport.h"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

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
    "                        hand-written header of the same name); default\n"
    "                        O0,O2,E1e-2,E1e-3,E1e-4,baseline\n"
    "  --flags=FLAGS         a compiler flag set; repeatable (default '-O3 -march=native'\n"
    "                        and '-O2')\n"
    "  --cxx=COMPILER        default: $CXX, else c++\n"
    "  --baselines=DIR       hand-written baselines (default bench/baselines)\n"
    "  --repetitions=N       timed repetitions after warm-up (default 21)\n";

static std::string fmt(const char *format, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

static int toolMain(int argc, char **argv) {
  std::vector<OptionSpec> specs = {{"--variants", true}, {"--flags", true, true}, {"--cxx", true},
                                   {"--baselines", true}, {"--repetitions", true}, {"--out-dir", true},
                                   {"--work-dir", true}};
  addInfoOptionSpecs(specs);
  CommandLine cl(specs);
  if (std::string error = cl.parse(argc, argv); !error.empty())
    return fail("brdf-bench", error);
  if (handleInfoOptions(cl, "brdf-bench", kUsage))
    return 0;
  BenchOptions options;
  for (const std::string &input : cl.positional()) {
    if (std::filesystem::is_directory(input)) {
      std::vector<std::string> found;
      for (const auto &entry : std::filesystem::recursive_directory_iterator(input))
        if (entry.path().extension() == ".brdf")
          found.push_back(entry.path().string());
      std::sort(found.begin(), found.end());
      options.inputs.insert(options.inputs.end(), found.begin(), found.end());
    } else {
      options.inputs.push_back(input);
    }
  }
  if (options.inputs.empty())
    return fail("brdf-bench", "no input (see --help)");
  if (std::string e = parseBenchVariants(cl.value("--variants").value_or("O0,O2,E1e-2,E1e-3,E1e-4,baseline"),
                                         options.variants);
      !e.empty())
    return fail("brdf-bench", e);
  if (!cl.values("--flags").empty())
    options.flagSets = cl.values("--flags");
  const char *cxx = std::getenv("CXX");
  options.compiler = cl.value("--cxx").value_or(cxx && *cxx ? cxx : "c++");
  options.baselineDir = cl.value("--baselines").value_or("bench/baselines");
  options.workDir = cl.value("--work-dir").value_or("");
  if (auto r = cl.value("--repetitions")) {
    int n = std::atoi(r->c_str());
    if (n < 1 || n > 10000)
      return fail("brdf-bench", "--repetitions wants 1 to 10000, not '" + *r + "'");
    options.repetitions = unsigned(n);
  }
  options.progress = [](const std::string &s) { std::cerr << "brdf-bench: " << s << "\n"; };
  std::vector<BenchRow> rows;
  if (std::string e = runBenchmarks(options, rows); !e.empty())
    return fail("brdf-bench", e);

  // The table, and the claims: an approx variant's double error within its budget.
  bool claimsHold = true;
  std::string md = "| BRDF | flags | variant | kind | ns/eval | ± (MAD) | cycles/eval | max rel. error | mean rel. error | IR instructions |\n"
                   "|---|---|---|---|---:|---:|---:|---:|---:|---:|\n";
  std::string csv = "brdf,flags,variant,kind,ns_per_eval,spread_ns,cycles_per_eval,max_rel_error,mean_rel_error,instructions\n";
  nlohmann::ordered_json json = nlohmann::ordered_json::array();
  for (const BenchRow &r : rows) {
    md += "| " + r.brdf + " | `" + r.flags + "` | " + r.variant + " | " + r.kind + " | " + fmt("%.3g", r.nanoseconds) +
          " | " + fmt("%.2g", r.spread) + " | " + fmt("%.3g", r.cycles) + " | " + fmt("%.2g", r.maxRelative) + " | " +
          fmt("%.2g", r.meanRelative) + " | " + (r.instructions ? std::to_string(r.instructions) : "-") + " |\n";
    csv += r.brdf + ",\"" + r.flags + "\"," + r.variant + "," + r.kind + "," + fmt("%.6g", r.nanoseconds) + "," +
           fmt("%.6g", r.spread) + "," + fmt("%.6g", r.cycles) + "," + fmt("%.6g", r.maxRelative) + "," +
           fmt("%.6g", r.meanRelative) + "," + std::to_string(r.instructions) + "\n";
    json.push_back({{"brdf", r.brdf}, {"flags", r.flags}, {"variant", r.variant}, {"kind", r.kind},
                    {"ns_per_eval", r.nanoseconds}, {"spread_ns", r.spread}, {"cycles_per_eval", r.cycles},
                    {"max_rel_error", r.maxRelative}, {"mean_rel_error", r.meanRelative},
                    {"instructions", r.instructions}});
    if (r.budget > 0 && r.kind == "double" && !(r.maxRelative <= r.budget)) {
      claimsHold = false;
      std::cerr << "brdf-bench: " << r.brdf << " " << r.variant << ": measured error " << r.maxRelative
                << " exceeds the budget " << r.budget << "\n";
    }
  }
  // Headlines: generated -O2 against the baseline at the first flag set.
  std::string summary;
  const std::string &flags = options.flagSets.front();
  auto find = [&](const std::string &brdf, const std::string &variant, const std::string &kind) -> const BenchRow * {
    for (const BenchRow &r : rows)
      if (r.brdf == brdf && r.flags == flags && r.variant == variant && r.kind == kind)
        return &r;
    return nullptr;
  };
  for (const char *kind : {"float", "batch"}) {
    double logSum = 0;
    unsigned n = 0;
    std::string detail;
    for (const BenchRow &r : rows)
      if (r.flags == flags && r.variant == "baseline" && r.kind == kind)
        if (const BenchRow *g = find(r.brdf, "O2", kind)) {
          logSum += std::log(g->nanoseconds / r.nanoseconds);
          ++n;
          detail += " " + r.brdf + " " + fmt("%.2f", g->nanoseconds / r.nanoseconds);
        }
    if (n)
      summary += std::string("generated -O2 / hand-written, ") + kind + " (`" + flags + "`): geometric mean " +
                 fmt("%.2f", std::exp(logSum / n)) + "x over " + std::to_string(n) + " BRDFs (" + detail.substr(1) + ")\n";
  }
  for (const BenchRow &r : rows)
    if (r.flags == flags && r.variant == "O2" && r.kind == "batch")
      if (const BenchRow *scalar = find(r.brdf, "O2", "float"))
        summary += r.brdf + ": eval_batch " + fmt("%.3g", r.nanoseconds) + " ns, " + fmt("%.3g", r.cycles) +
                   " cycles/eval; " + fmt("%.2f", scalar->nanoseconds / r.nanoseconds) +
                   "x eval<float>'s throughput; " + fmt("%.0f", 100 * (r.instructions / 16.0) / r.cycles) +
                   "% of a 16-lane issue bound (" + std::to_string(r.instructions) + " IR ops)\n";
  std::cout << md << "\n" << summary;
  if (auto dir = cl.value("--out-dir")) {
    std::filesystem::create_directories(*dir);
    std::vector<ParetoSeries> series;
    std::map<std::string, size_t> index;
    for (const BenchRow &r : rows) {
      if (r.flags != flags || r.kind != "batch")
        continue;
      if (!index.count(r.brdf)) {
        index[r.brdf] = series.size();
        series.push_back({r.brdf, {}});
      }
      series[index[r.brdf]].points.push_back({r.nanoseconds * 1e-9, r.maxRelative, r.variant});
    }
    for (auto [name, text] : {std::pair{"bench.md", md + "\n" + summary}, std::pair{"bench.csv", csv},
                              std::pair{"bench.json", jsonText(json)}})
      if (std::string e = writeFileAtomically(*dir + "/" + name, text); !e.empty())
        return fail("brdf-bench", e);
    for (const char *plot : {"pareto.svg", "pareto.png"})
      if (std::string e = drawParetoPlot(series, "eval_batch time against error (" + flags + ")", *dir + "/" + plot);
          !e.empty())
        return fail("brdf-bench", e);
  }
  return claimsHold ? 0 : 1;
}

int main(int argc, char **argv) { return runTool("brdf-bench", argc, argv, toolMain); }
