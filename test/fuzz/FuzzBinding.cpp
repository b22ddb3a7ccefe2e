// libFuzzer harness: any bytes as parameter bindings of one of the
// examples (the first byte picks it): lines of `--bind NAME=VALUE`, or, when
// the rest starts with '{', a studio preset ({"brdf": ..., "bind": {...}}).
//   --bind   what binds is in range and finite; the bound function verifies
//            and gives the generic function's value with those values (the
//            promise of docs/scenes.md); -O2 and every target then run on it.
//   preset   what applies is in range and finite, and the preset written
//            from those values applies again to the same values.
#include "FuzzOracles.h"
#include "brdf/Frontend.h"
#include "brdf/IRParser.h"
#include "brdf/IRPrinter.h"
#include "brdf/Interpreter.h"
#include "brdf/Pipeline.h"
#include "brdf/Specialization.h"
#include "brdf/StudioSession.h"
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

using namespace brdf;

struct Example {
  std::unique_ptr<SourceBuffer> source;
  std::unique_ptr<Function> f;
};

const std::vector<Example> &examples() {
  static std::vector<Example> all = [] {
    std::vector<std::string> paths;
    for (const auto &e : std::filesystem::recursive_directory_iterator(BRDF_SOURCE_DIR "/examples"))
      if (e.path().extension() == ".brdf")
        paths.push_back(e.path().string());
    std::sort(paths.begin(), paths.end()); // the first byte picks the same one every run
    std::vector<Example> out;
    for (const std::string &path : paths) {
      std::ifstream in(path);
      std::stringstream text;
      text << in.rdbuf();
      Example e;
      e.source = std::make_unique<SourceBuffer>(path, text.str());
      DiagnosticEngine diags(e.source.get());
      e.f = compileSource(*e.source, diags, {});
      if (e.f && !diags.hasErrors())
        out.push_back(std::move(e));
    }
    return out;
  }();
  return all;
}

std::unique_ptr<Function> copyOf(const Function &f) {
  SourceBuffer buffer("<copy>", printFunction(f));
  DiagnosticEngine diags(&buffer);
  return parseIR(buffer, diags);
}

void checkInRange(const Parameter &p, const Vec3d &v, const char *what) {
  for (unsigned k = 0; k < (p.kind == ParamKind::Color ? 3u : 1u); ++k) {
    if (!std::isfinite(v[k]))
      fuzz::failOracle(what, "parameter " + p.name + " got a value that is not finite");
    if (p.range && !(v[k] >= p.range->first && v[k] <= p.range->second))
      fuzz::failOracle(what, "parameter " + p.name + " got " + std::to_string(v[k]) + ", outside its range");
    if (p.kind == ParamKind::Bool && v[k] != 0 && v[k] != 1)
      fuzz::failOracle(what, "bool parameter " + p.name + " got " + std::to_string(v[k]));
  }
}

void checkBindings(const Function &generic, const std::vector<std::string> &lines) {
  std::unique_ptr<Function> bound = copyOf(generic);
  if (!applyBindings(lines, *bound))
    return;
  // The generic function's values with the bound ones in place.
  std::vector<Vec3d> genericValues = defaultParamValues(generic);
  for (const std::string &line : lines) {
    ParameterBinding b;
    if (!parseParameterAssignment(generic, line, b))
      fuzz::failOracle("applyBindings accepted an assignment that does not parse", line);
    genericValues[b.index] = {b.value[0], b.value[1], b.value[2]};
    checkInRange(generic.params[b.index], genericValues[b.index], "--bind accepted a value it must refuse");
  }
  fuzz::checkVerifiesAndRoundTrips(*bound);
  Interpreter<double> a(generic), b(*bound);
  std::vector<Vec3d> boundValues = defaultParamValues(*bound);
  for (size_t i = 0; i < bound->params.size(); ++i) // what stays a parameter keeps the generic value
    boundValues[i] = genericValues[size_t(generic.findParam(bound->params[i].name))];
  Vec3d i{0.3, 0.2, 0.9327379}, o{-0.4, 0.1, 0.9110434};
  Vec3d va = a.evaluate(i, o, genericValues), vb = b.evaluate(i, o, boundValues);
  for (int k = 0; k < 3; ++k)
    if (std::isfinite(va[size_t(k)]) && !(va[size_t(k)] == vb[size_t(k)]))
      fuzz::failOracle("the bound function's value is not the generic one's with those values",
                       std::to_string(va[size_t(k)]) + " vs " + std::to_string(vb[size_t(k)]));
  fuzz::checkOptimise(*bound, false);
}

void checkPreset(const Function &f, std::string_view json) {
  std::vector<Vec3d> values = defaultParamValues(f);
  if (!applyPreset(f, json, values))
    return;
  if (values.size() != f.params.size())
    fuzz::failOracle("applyPreset gave values for another number of parameters");
  for (size_t p = 0; p < f.params.size(); ++p)
    checkInRange(f.params[p], values[p], "a preset applied a value it must refuse");
  std::vector<Vec3d> again = defaultParamValues(f);
  std::string written = presetJson(f, values, "fuzz.brdf");
  if (Status reapplied = applyPreset(f, written, again); !reapplied)
    fuzz::failOracle("a written preset does not apply", reapplied.error() + "\n" + written);
  // A float's or bool's value is its first component (the others are
  // whatever defaultParamValues put there).
  for (size_t p = 0; p < f.params.size(); ++p)
    for (unsigned k = 0; k < (f.params[p].kind == ParamKind::Color ? 3u : 1u); ++k)
      if (!(again[p][k] == values[p][k]))
        fuzz::failOracle("a written preset applies to other values", written);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (size < 1 || size > 4096)
    return -1;
  const std::vector<Example> &all = examples();
  const Function &f = *all[data[0] % all.size()].f;
  std::string rest(reinterpret_cast<const char *>(data) + 1, size - 1);
  try {
    if (!rest.empty() && rest[0] == '{') {
      checkPreset(f, rest);
      return 0;
    }
    std::vector<std::string> lines;
    std::istringstream in(rest);
    for (std::string line; std::getline(in, line) && lines.size() < 64;)
      lines.push_back(line);
    checkBindings(f, lines);
  } catch (const std::exception &e) {
    fuzz::failOracle("an exception escaped the bindings", e.what());
  }
  return 0;
}
