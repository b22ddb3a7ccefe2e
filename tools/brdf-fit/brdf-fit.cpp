// brdf-fit: fits a BRDF's parameters to measured data (MERL .binary tables,
// CSV samples) with Ceres Solver, the Jacobian from the formula's own
// derivative. See docs/tools/brdf-fit.md and docs/fitting.md.
#include "brdf/Fit.h"
#include "brdf/Derivative.h"
#ifdef BRDF_HAVE_FIT_REPORT
#include "brdf/FitReport.h"
#endif
#include "brdf/BrdfExplorerImport.h"
#include "brdf/JsonText.h"
#include "brdf/ModuleLoader.h"
#include "brdf/NumberFormat.h"
#include "brdf/OutputFile.h"
#include "brdf/ToolSupport.h"
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <charconv>
#include <filesystem>
#include <iostream>
#include <thread>

using namespace brdf;

static const char *kUsage =
    "usage: brdf-fit MODEL DATA... [--params a,b,...] [--loss=l2|rel|log|cosine-weighted]\n"
    "                [--starts N] [--subsample N] [--max-iterations N] [--threads N]\n"
    "                [--compiler=CXX | --interpret] [--report=DIR] [-o FIT.json] [-q]\n"
    "\n"
    "Fits MODEL's parameters (a .brdf or .bir) to the measurements in DATA: MERL\n"
    "tables (.binary) or CSV samples (lines 'wi.x wi.y wi.z wo.x wo.y wo.z r g b').\n"
    "Ceres Solver minimises the loss within the parameters' declared ranges from\n"
    "several starts, with the Jacobian from the formula's derivative. Prints the\n"
    "fitted values, the residual per channel and the solver's summary.\n"
    "\n"
    "options:\n"
    "  --params a,b,...      the parameters to fit (default: every float and colour one)\n"
    "  --loss=KIND           l2 (default): m - d; rel: (m - d) / max(d, 1e-3);\n"
    "                        log: log(1 + m) - log(1 + d); cosine-weighted: (m - d) cos(theta_i)\n"
    "  --starts N            the defaults, then N - 1 Halton points in the ranges (default 4)\n"
    "  --subsample N         every N-th sample only (default 1: all)\n"
    "  --max-iterations N    per start (default 100)\n"
    "  --threads N           evaluation threads (default: the machine's cores)\n"
    "  --compiler=CXX        the C++ compiler that builds the model's generated code\n"
    "                        (eval_grad) for the evaluations (default c++; if it fails,\n"
    "                        the interpreter evaluates, with a note)\n"
    "  --interpret           evaluate with the reference interpreter instead\n"
    "  -o FILE               write the fit as JSON: the values in the binding form that\n"
    "                        --bind and scene files read, the residuals, every start and\n"
    "                        the solver's report (docs/fitting.md)\n"
    "  --report=DIR          the fit to a MERL table as a person looks at it: theta_h\n"
    "                        slices of table and fit at theta_d 1, 30, 60 (slices.png), a\n"
    "                        sphere of each (measured.png, fit.png) and report.md\n"
    "  -q                    no progress on standard error\n";

static Status positiveNumber(const CommandLine &cl, const char *name, unsigned &value) {
  auto text = cl.value(name);
  if (!text)
    return {};
  unsigned v = 0;
  auto r = std::from_chars(text->data(), text->data() + text->size(), v);
  if (r.ec != std::errc() || r.ptr != text->data() + text->size() || v == 0)
    return failure(std::string(name) + " takes a whole number >= 1, not '" + *text + "'");
  value = v;
  return {};
}

static nlohmann::json bindingOf(const Function &f, unsigned index, const Vec3d &v) {
  if (f.params[index].kind == ParamKind::Color)
    return nlohmann::json::array({v[0], v[1], v[2]});
  return v[0];
}

static std::string bindOption(const Function &f, unsigned index, const Vec3d &v) {
  const Parameter &p = f.params[index];
  if (p.kind == ParamKind::Color)
    return p.name + "=" + formatFull(v[0]) + "," + formatFull(v[1]) + "," + formatFull(v[2]);
  return p.name + "=" + formatFull(v[0]);
}

static int toolMain(int argc, char **argv) {
  enableBrdfExplorerImport();
  std::vector<OptionSpec> specs = {{"--params", true}, {"--loss", true},           {"--starts", true},
                                   {"--subsample", true}, {"--max-iterations", true}, {"--threads", true},
                                   {"-o", true},        {"-q", false},                {"--compiler", true},
                                   {"--interpret", false}, {"--report", true}};
  int status;
  auto cl = parseToolCommandLine("brdf-fit", argc, argv, specs, kUsage, status);
  if (!cl)
    return status;
  const std::vector<std::string> &inputs = cl->positional();
  if (inputs.size() < 2)
    return fail("brdf-fit", inputs.empty() ? "no model: give MODEL.brdf and the measured DATA files"
                                           : "no data: give MERL .binary tables or CSV files after the model");
  FitOptions options;
  options.threads = std::max(1u, std::thread::hardware_concurrency());
  unsigned subsample = 1;
  std::string error;
  if (auto loss = cl->value("--loss")) {
    Expected<FitLoss> named = fitLossNamed(*loss);
    if (named)
      options.loss = *named;
    else
      error = named.error();
  }
  for (auto [name, value] : {std::pair<const char *, unsigned *>{"--starts", &options.starts},
                             {"--subsample", &subsample},
                             {"--max-iterations", &options.maxIterations},
                             {"--threads", &options.threads}})
    if (error.empty())
      error = positiveNumber(*cl, name, *value).error();
  if (auto params = cl->value("--params"); params && error.empty()) {
    Expected<std::vector<std::string>> names = parameterNameList("--params", *params);
    if (names)
      options.params = *names;
    else
      error = names.error();
  }
  options.compiler = cl->value("--compiler").value_or("c++");
  if (cl->has("--interpret"))
    options.compiler.clear();
  if (error.empty() && cl->has("--interpret") && cl->value("--compiler"))
    error = "--interpret evaluates without a compiler: give --compiler or --interpret, not both";
  std::string output = cl->value("-o").value_or("");
  for (const std::string &input : inputs)
    if (error.empty() && !output.empty())
      error = refuseOutputOverInput(output, input).error();
  // What would fail after the fit fails before it.
  if (error.empty() && cl->value("--report") &&
      !(inputs.size() > 1 && inputs[1].size() > 7 && inputs[1].compare(inputs[1].size() - 7, 7, ".binary") == 0))
    error = "--report shows a fit to a MERL table: the first data file must be a .binary table";
  if (error.empty() && !output.empty()) {
    std::filesystem::path parent = std::filesystem::path(output).parent_path();
    if (!parent.empty() && !std::filesystem::is_directory(parent))
      error = "-o " + output + ": the directory " + parent.string() + " does not exist";
  }
  if (!error.empty())
    return fail("brdf-fit", error);
  options.warning = [](const std::string &line) { std::cerr << "brdf-fit: warning: " << line << "\n"; };
  if (!cl->has("-q"))
    options.progress = [](const std::string &line) { std::cerr << "brdf-fit: " << line << "\n"; };

  LoadedModule m = loadModule(inputs[0], std::cerr);
  if (!m.function)
    return 1;
  if (Expected<std::vector<unsigned>> chosen = gradientParameters(*m.function, options.params); !chosen)
    return fail("brdf-fit", "--params: " + chosen.error());
  else if (chosen->empty())
    return fail("brdf-fit", "'" + m.function->name + "' has no float or colour parameter to fit");
  std::vector<MeasuredSample> data;
  for (size_t i = 1; i < inputs.size(); ++i) {
    Expected<std::vector<MeasuredSample>> read = readMeasuredSamples(inputs[i]);
    if (!read)
      return fail("brdf-fit", read.error());
    for (size_t k = 0; k < read->size(); k += subsample)
      data.push_back((*read)[k]);
  }
  if (options.progress)
    options.progress(fmt::format("{} samples from {} file{}; fitting with {} start{}", data.size(), inputs.size() - 1,
                                 inputs.size() == 2 ? "" : "s", options.starts, options.starts == 1 ? "" : "s"));
  Expected<FitResult> fit = fitBrdf(*m.function, data, options);
  if (!fit)
    return fail("brdf-fit", fit.error());
  const Function &f = *m.function;
  const FitStart &best = fit->starts[fit->best];

  std::string text = fmt::format("{}: {} samples, loss {}\n", f.name, fit->samples, fitLossName(options.loss));
  nlohmann::json bind = nlohmann::json::object(), bindOptions = nlohmann::json::array();
  for (unsigned index : fit->fitted) {
    const Vec3d &v = fit->values[index];
    text += "  " + f.params[index].name + " = " +
            (f.params[index].kind == ParamKind::Color ? fmt::format("{:.6g}, {:.6g}, {:.6g}", v[0], v[1], v[2])
                                                      : fmt::format("{:.6g}", v[0])) +
            "\n";
    bind[f.params[index].name] = bindingOf(f, index, v);
    bindOptions.push_back(bindOption(f, index, v));
  }
  text += fmt::format("residual rms r g b: {:.4g} {:.4g} {:.4g} (relative {:.4g} {:.4g} {:.4g})\n", fit->rms[0],
                      fit->rms[1], fit->rms[2], fit->relativeRms[0], fit->relativeRms[1], fit->relativeRms[2]);
  text += fmt::format("best of {} starts: start {}, cost {:.6g}, {} iterations ({})\n", fit->starts.size(),
                      fit->best + 1, best.cost, best.iterations, best.termination);
  text += fmt::format("{:.2f} s, {:.3g} evaluations (value and gradient), {:.3g} per second, by {}\n", fit->seconds,
                      fit->evaluations, fit->evaluations / std::max(fit->seconds, 1e-9), fit->evaluator);
  if (fit->nonFinite)
    text += fmt::format("note: the model was not finite at {} residuals, which count as 0\n", fit->nonFinite);
  std::cout << text;
  if (auto report = cl->value("--report")) {
#ifdef BRDF_HAVE_FIT_REPORT
    const std::string &table = inputs[1];
    Expected<MerlTable> merl = MerlTable::read(table);
    if (!merl)
      return fail("brdf-fit", "--report: " + merl.error());
    if (Status written = writeFitReport(*report, f, *fit, *merl, table.substr(table.find_last_of('/') + 1)); !written)
      return fail("brdf-fit", "--report: " + written.error());
    if (options.progress)
      options.progress("report written to " + *report + "/report.md");
#else
    return fail("brdf-fit", "--report needs the plot and render parts, which this build lacks (docs/dependencies.md)");
#endif
  }
  if (output.empty())
    return 0;

  nlohmann::json j;
  j["model"] = inputs[0];
  j["brdf"] = f.name;
  j["data"] = std::vector<std::string>(inputs.begin() + 1, inputs.end());
  j["samples"] = fit->samples;
  j["loss"] = std::string(fitLossName(options.loss));
  j["bind"] = bind;
  j["bind_options"] = bindOptions;
  j["residual"] = {{"rms", {fit->rms[0], fit->rms[1], fit->rms[2]}},
                   {"relative_rms", {fit->relativeRms[0], fit->relativeRms[1], fit->relativeRms[2]}}};
  nlohmann::json starts = nlohmann::json::array();
  for (const FitStart &s : fit->starts) {
    nlohmann::json start;
    for (size_t k = 0; k < fit->components.size(); ++k) {
      start["initial"][fit->components[k]] = s.initial[k];
      start["final"][fit->components[k]] = s.final[k];
    }
    start["cost"] = s.cost;
    start["iterations"] = s.iterations;
    start["termination"] = s.termination;
    starts.push_back(start);
  }
  j["starts"] = starts;
  j["best_start"] = fit->best + 1; // counting from 1, as the text says "start N"
  j["solver"] = {{"name", "Ceres Solver, Levenberg-Marquardt, box-constrained"}, {"report", fit->report}};
  j["seconds"] = fit->seconds;
  j["evaluations"] = fit->evaluations;
  j["evaluator"] = fit->evaluator;
  j["non_finite_residuals"] = fit->nonFinite;
  Status written = writeFileAtomically(output, jsonText(j));
  return written ? 0 : fail("brdf-fit", written.error());
}

int main(int argc, char **argv) { return runTool("brdf-fit", argc, argv, toolMain); }
