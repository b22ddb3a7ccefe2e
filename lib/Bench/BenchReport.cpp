#include "brdf/BenchReport.h"
#include "brdf/JsonText.h"
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <map>
#include <nlohmann/json.hpp>

namespace brdf {

namespace {

std::string headlines(const std::vector<BenchRow> &rows, const std::string &flags) {
  std::string summary;
  auto find = [&](const std::string &brdf, const std::string &variant, const std::string &kind) -> const BenchRow * {
    for (const BenchRow &r : rows)
      if (r.brdf == brdf && r.flags == flags && r.variant == variant && r.kind == kind)
        return &r;
    return nullptr;
  };
  // Generated -O2 against the baselines, as a geometric mean per kind:
  // the scalar ones (float, batch) and the SIMD kernels (batch).
  for (auto [variant, kind] : {std::pair{"baseline", "float"}, {"baseline", "batch"}, {"simd", "batch"}}) {
    double logSum = 0;
    unsigned n = 0;
    std::string detail;
    for (const BenchRow &r : rows)
      if (r.flags == flags && r.variant == variant && r.kind == kind)
        if (const BenchRow *g = find(r.brdf, "O2", kind)) {
          logSum += std::log(g->nanoseconds / r.nanoseconds);
          ++n;
          detail += fmt::format(" {} {:.2f}", r.brdf, g->nanoseconds / r.nanoseconds);
        }
    if (n)
      summary += fmt::format("generated -O2 / hand-written{}, {} (`{}`): geometric mean {:.2f}x over {} BRDFs ({})\n",
                             std::string(variant) == "simd" ? " SIMD" : "", kind, flags, std::exp(logSum / n), n,
                             detail.substr(1));
  }
  for (const BenchRow &r : rows)
    if (r.flags == flags && r.variant == "O2" && r.kind == "batch")
      if (const BenchRow *scalar = find(r.brdf, "O2", "float"))
        summary += fmt::format("{}: eval_batch {:.3g} ns, {:.3g} cycles/eval; {:.2f}x eval<float>'s throughput; {}\n",
                               r.brdf, r.nanoseconds, r.cycles, scalar->nanoseconds / r.nanoseconds,
                               r.issueBoundCycles > 0 ? fmt::format("issue bound {:.3g} cycles/eval (its loop's "
                                                                    "object code), {:.0f}% of it",
                                                                    r.issueBoundCycles, 100 * r.issueBoundCycles / r.cycles)
                               : r.loopJumps > 0
                                   ? fmt::format("no issue bound: its loop branches ({} jumps inside)", r.loopJumps)
                                   : std::string("no issue bound: no objdump, or no loop found"));
  return summary;
}

} // namespace

BenchReport makeBenchReport(const std::vector<BenchRow> &rows, const std::string &flags) {
  BenchReport report;
  report.markdown = "| BRDF | flags | variant | kind | ns/eval | ± (MAD) | cycles/eval | max rel. error | mean rel. "
                    "error | IR instructions |\n"
                    "|---|---|---|---|---:|---:|---:|---:|---:|---:|\n";
  report.csv = "brdf,flags,variant,kind,ns_per_eval,spread_ns,cycles_per_eval,max_rel_error,mean_rel_error,"
               "instructions,issue_bound_cycles\n";
  nlohmann::ordered_json json = nlohmann::ordered_json::array();
  std::map<std::string, size_t> series;
  for (const BenchRow &r : rows) {
    report.markdown += fmt::format("| {} | `{}` | {} | {} | {:.3g} | {:.2g} | {:.3g} | {:.2g} | {:.2g} | {} |\n", r.brdf,
                                   r.flags, r.variant, r.kind, r.nanoseconds, r.spread, r.cycles, r.maxRelative,
                                   r.meanRelative, r.instructions ? std::to_string(r.instructions) : "-");
    report.csv += fmt::format("{},\"{}\",{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{},{:.6g}\n", r.brdf, r.flags,
                              r.variant, r.kind, r.nanoseconds, r.spread, r.cycles, r.maxRelative, r.meanRelative,
                              r.instructions, r.issueBoundCycles);
    json.push_back({{"brdf", r.brdf}, {"flags", r.flags}, {"variant", r.variant}, {"kind", r.kind},
                    {"ns_per_eval", r.nanoseconds}, {"spread_ns", r.spread}, {"cycles_per_eval", r.cycles},
                    {"max_rel_error", r.maxRelative}, {"mean_rel_error", r.meanRelative},
                    {"instructions", r.instructions}, {"issue_bound_cycles", r.issueBoundCycles}});
    if (r.budget > 0 && r.kind == "double" && !(r.maxRelative <= r.budget))
      report.brokenClaims.push_back(fmt::format("{} {}: measured error {:g} exceeds the budget {:g}", r.brdf,
                                                r.variant, r.maxRelative, r.budget));
    if (r.flags == flags && r.kind == "batch") {
      auto [at, added] = series.try_emplace(r.brdf, report.pareto.size());
      if (added)
        report.pareto.push_back({r.brdf, {}});
      report.pareto[at->second].points.push_back({r.nanoseconds * 1e-9, r.maxRelative, r.variant});
    }
  }
  report.json = jsonText(json);
  report.summary = headlines(rows, flags);
  return report;
}

Status benchOptionsFromCommandLine(const CommandLine &cl, BenchOptions &options) {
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
    return failure("no input (see --help)");
  if (Status e = parseBenchVariants(cl.value("--variants").value_or("O0,O2,E1e-2,E1e-3,E1e-4,baseline"),
                                    options.variants);
      !e)
    return e;
  if (!cl.values("--flags").empty())
    options.flagSets = cl.values("--flags");
  const char *cxx = std::getenv("CXX");
  options.compiler = cl.value("--cxx").value_or(cxx && *cxx ? cxx : "c++");
  options.baselineDir = cl.value("--baselines").value_or("bench/baselines");
  options.workDir = cl.value("--work-dir").value_or("");
  if (auto r = cl.value("--repetitions"); r && !parseWholeNumber(*r, 1, 10000, options.repetitions))
    return failure("--repetitions wants 1 to 10000, not '" + *r + "'");
  return {};
}

} // namespace brdf
