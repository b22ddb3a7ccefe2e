// Shared helpers for the unit tests: compile a snippet, evaluate it, list
// the examples.
#pragma once
#include "brdf/Diagnostic.h"
#include "brdf/Frontend.h"
#include "brdf/Interpreter.h"
#include "brdf/Target.h"
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace brdf::test {

struct Compiled {
  std::unique_ptr<SourceBuffer> source;
  std::unique_ptr<DiagnosticEngine> diags;
  std::unique_ptr<Function> function;
  std::string messages; // the rendered diagnostics
};

inline Compiled compile(const std::string &text, const std::string &name = "test.brdf") {
  Compiled c;
  c.source = std::make_unique<SourceBuffer>(name, text);
  c.diags = std::make_unique<DiagnosticEngine>(c.source.get());
  c.function = compileSource(*c.source, *c.diags, FrontendOptions{.defaultName = "test"});
  c.messages = c.diags->str();
  return c;
}

inline Vec3d evaluateAt(const Function &f, const Vec3d &wi, const Vec3d &wo) {
  Interpreter<double> interpreter(f);
  return interpreter.evaluate(wi, wo, defaultParamValues(f));
}

inline Vec3d unitVector(double thetaDegrees, double phiDegrees) {
  double t = thetaDegrees * 3.14159265358979323846 / 180, p = phiDegrees * 3.14159265358979323846 / 180;
  return {std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)};
}

inline std::string readFile(const std::string &path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Every .brdf under examples/, sorted.
inline std::vector<std::string> exampleFiles() {
  std::vector<std::string> files;
  for (const auto &entry : std::filesystem::recursive_directory_iterator(BRDF_SOURCE_DIR "/examples"))
    if (entry.path().extension() == ".brdf")
      files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

// One target's output, failing the test on an emitter error.
inline std::string emitWith(const Function &f, const std::string &target, EmitKind kind, ShaderStage stage,
                            const std::string &profile = "") {
  auto t = createTarget(target);
  REQUIRE(t);
  TargetOptions options;
  options.emit = kind;
  options.stage = stage;
  options.profile = profile;
  Expected<std::string> text = t->emit(f, options);
  INFO(target << ": " << text.error());
  REQUIRE(text);
  return *text;
}

inline bool relativelyClose(double a, double b, double tolerance) {
  return std::fabs(a - b) <= tolerance * std::max(std::fabs(b), 1e-300);
}

} // namespace brdf::test
