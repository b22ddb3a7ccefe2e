#include "FuzzOracles.h"
#include "ShaderValidation.h"
#include "brdf/Diagnostic.h"
#include "brdf/IRParser.h"
#include "brdf/IRPrinter.h"
#include "brdf/IRVerifier.h"
#include "brdf/Interpreter.h"
#include "brdf/Pass.h"
#include "brdf/PassManager.h"
#include "brdf/Target.h"
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

namespace brdf::fuzz {

void failOracle(const char *what, const std::string &detail) {
  std::fprintf(stderr, "fuzz oracle failed: %s\n%s\n", what, detail.c_str());
  std::abort();
}

namespace {

std::unique_ptr<Function> copyOf(const Function &f) {
  SourceBuffer buffer("<copy>", printFunction(f));
  DiagnosticEngine diags(&buffer);
  std::unique_ptr<Function> copy = parseIR(buffer, diags);
  if (!copy || diags.hasErrors())
    failOracle("the printed IR does not parse", buffer.text());
  return copy;
}

void verifyOrFail(const Function &f, const char *when) {
  std::vector<VerifierError> errors = verifyFunction(f);
  if (!errors.empty())
    failOracle(when, errors.front().message + "\n" + printFunction(f));
}

// Operations whose value jumps: a last-bit difference between -O0 and
// -O2 may land on either side, so values are compared only without them.
bool isContinuous(const Function &f) {
  for (const auto &inst : f.body) {
    std::string_view name = opcodeName(inst->op);
    for (std::string_view jump : {"lt", "le", "gt", "ge", "eq", "ne", "select", "step", "floor", "ceil", "fract",
                                  "sign", "mod", "and", "or", "not", "approx"})
      if (name.substr(0, jump.size()) == jump)
        return false;
  }
  return true;
}

// The bound the -O0 / -O2 agreement is checked to: the passes rewrite
// (pow-reduce, fresnel-inline, instsimplify) but stay close to IEEE
// rounding of the same formula.
constexpr double kAgreementBound = 1e-6;

void checkAgreement(const Function &o0, const Function &o2) {
  if (!isContinuous(o0))
    return;
  Interpreter<double> a(o0), b(o2);
  std::vector<Vec3d> pa = defaultParamValues(o0), pb = defaultParamValues(o2);
  // Unit vectors, as the language defines I and O: the passes may use it
  // (instsimplify folds dot(I, I) to 1).
  Vec3d directions[][2] = {{{0.3, 0.2, 0.93}, {-0.4, 0.1, 0.91}},
                           {{0.0, 0.0, 1.0}, {0.6, 0.0, 0.8}},
                           {{-0.5, 0.5, 0.707}, {0.1, -0.7, 0.7}}};
  for (auto &d : directions)
    for (Vec3d &v : d) {
      double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      for (double &x : v)
        x /= length;
    }
  for (const auto &d : directions) {
    Vec3d va = a.evaluate(d[0], d[1], pa), vb = b.evaluate(d[0], d[1], pb);
    for (int k = 0; k < 3; ++k) {
      double x = va[size_t(k)], y = vb[size_t(k)];
      if (!std::isfinite(x) || !std::isfinite(y) || std::fabs(x) > 1e30)
        continue;
      if (std::fabs(x - y) > kAgreementBound * std::max(1.0, std::fabs(x)))
        failOracle("-O0 and -O2 disagree", std::to_string(x) + " vs " + std::to_string(y) + "\n" +
                                               printFunction(o0) + "\n" + printFunction(o2));
    }
  }
}

void checkShader(const std::string &target, const TargetOptions &options, const std::string &text) {
  using namespace brdf::test;
  if (options.emit != EmitKind::Shader || (target != "glsl" && target != "hlsl"))
    return;
  ShaderKind kind = options.stage == ShaderStage::Vertex ? ShaderKind::Vertex : ShaderKind::Fragment;
  ValidationResult r = validateShader(text, target == "glsl" ? ShaderLanguage::GLSL : ShaderLanguage::HLSL, kind);
  if (!r.ok)
    failOracle("glslang rejects a generated shader", r.log + "\n" + text);
}

void emitEverything(const Function &f) {
  const char *profiles[][4] = {{"glsl", "", "450", "es300"}, {"hlsl", "", nullptr}, {"cpp", "", nullptr},
                               {"brdf-explorer", "", nullptr}};
  for (const auto &row : profiles) {
    std::unique_ptr<Target> target = createTarget(row[0]);
    if (!target)
      failOracle("a registered target cannot be created", row[0]);
    for (int p = 1; p < 4 && row[p]; ++p)
      for (EmitKind kind : {EmitKind::Shader, EmitKind::Function, EmitKind::Reflection})
        for (ShaderStage stage : {ShaderStage::Fragment, ShaderStage::Vertex}) {
          TargetOptions options;
          options.emit = kind;
          options.stage = stage;
          options.profile = row[p];
          if (Expected<std::string> text = target->emit(f, options))
            checkShader(row[0], options, *text);
        }
  }
}

} // namespace

void checkVerifiesAndRoundTrips(const Function &f) {
  verifyOrFail(f, "the IR does not verify");
  std::string once = printFunction(f);
  std::unique_ptr<Function> copy = copyOf(f);
  std::string twice = printFunction(*copy);
  if (once != twice)
    failOracle("print -> parse -> print changed the IR", once + "\n---\n" + twice);
}

void checkOptimiseAndEmit(const Function &f, bool eachPass) {
  std::unique_ptr<Function> o2 = checkOptimise(f, eachPass);
  emitEverything(f);
  emitEverything(*o2);
}

std::unique_ptr<Function> checkOptimise(const Function &f, bool eachPass) {
  PassRunOptions verifyEach;
  verifyEach.verifyEach = true;
  if (eachPass)
    for (const PassInfo &info : registeredPasses()) {
      std::unique_ptr<Function> g = copyOf(f);
      PassManager pm;
      if (!pm.addPipeline(info.name))
        failOracle("a registered pass is not accepted by name", std::string(info.name));
      if (std::vector<std::string> failures = pm.run(*g, verifyEach); !failures.empty())
        failOracle("a pass broke the IR", failures.front());
      verifyOrFail(*g, "the IR does not verify after a pass");
    }
  std::unique_ptr<Function> o2 = copyOf(f), unguarded = copyOf(f);
  PassManager pm;
  pm.addOptimizationLevel(2);
  if (std::vector<std::string> failures = pm.run(*o2, verifyEach); !failures.empty())
    failOracle("-O2 broke the IR", failures.front());
  checkVerifiesAndRoundTrips(*o2);
  PassManager noGuard;
  PassOptions options;
  options.guard = false;
  noGuard.setPassOptions(options);
  noGuard.addOptimizationLevel(2);
  if (std::vector<std::string> failures = noGuard.run(*unguarded, verifyEach); !failures.empty())
    failOracle("-O2 --no-guard broke the IR", failures.front());
  checkAgreement(f, *unguarded);
  return o2;
}

} // namespace brdf::fuzz
