// Specialisation: a program with parameters bound to constants computes
// what the generic program computes with those values, at every example,
// for random bindings (zeros included, so lobes really switch off); and
// its outputs still pass every target's validator.
#include "ShaderValidation.h"
#include "TestHelpers.h"
#include "brdf/PassManager.h"
#include "brdf/Specialization.h"
#include <catch2/catch.hpp>
#include <random>

using namespace brdf;
using namespace brdf::test;

namespace {
Vec3d direction(std::mt19937_64 &rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  double z = unit(rng), phi = 2 * M_PI * unit(rng), r = std::sqrt(std::max(0.0, 1 - z * z));
  return {r * std::cos(phi), r * std::sin(phi), z};
}

double inRange(const Parameter &p, std::mt19937_64 &rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  if (p.kind == ParamKind::Bool)
    return unit(rng) < 0.5 ? 0 : 1;
  double lo = p.range ? p.range->first : 0, hi = p.range ? p.range->second : std::max(1.0, 2 * p.defaultValue[0]);
  double u = unit(rng);
  if (u < 0.2 && lo <= 0 && 0 <= hi)
    return 0; // a switched-off lobe
  return lo + (hi - lo) * unit(rng);
}
} // namespace

TEST_CASE("specialisation: bound programs equal the generic program with those values", "[scene][differential]") {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> unit(0, 1);
  for (const std::string &path : exampleFiles()) {
    for (int trial = 0; trial < 20; ++trial) {
      Compiled generic = compile(readFile(path), path);
      REQUIRE(generic.function);
      Compiled special = compile(readFile(path), path);
      std::vector<ParameterBinding> bindings;
      std::vector<Vec3d> values = defaultParamValues(*generic.function);
      for (size_t i = 0; i < generic.function->params.size(); ++i) {
        const Parameter &p = generic.function->params[i];
        Vec3d v;
        for (int k = 0; k < 3; ++k)
          v[size_t(k)] = inRange(p, rng);
        if (p.kind != ParamKind::Color)
          v[1] = v[2] = v[0];
        values[i] = v;
        if (unit(rng) < 0.7)
          bindings.push_back({unsigned(i), v});
      }
      bindParameters(*special.function, bindings);
      PassManager pm;
      PassOptions options;
      options.assumeFinite = true;
      pm.setPassOptions(options);
      pm.addOptimizationLevel(2);
      PassRunOptions run;
      run.verifyEach = true;
      REQUIRE(pm.run(*special.function, run).empty());
      std::vector<Vec3d> remaining;
      for (const Parameter &p : special.function->params)
        remaining.push_back(values[size_t(generic.function->findParam(p.name))]);
      Interpreter<double> a(*generic.function), b(*special.function);
      unsigned mismatches = 0;
      for (int s = 0; s < 200; ++s) {
        Vec3d wi = direction(rng), wo = direction(rng);
        Vec3d x = a.evaluate(wi, wo, values), y = b.evaluate(wi, wo, remaining);
        for (int k = 0; k < 3; ++k)
          mismatches += !(std::isfinite(x[size_t(k)]) ? relativelyClose(y[size_t(k)], x[size_t(k)], 1e-12) ||
                                                            std::fabs(y[size_t(k)] - x[size_t(k)]) < 1e-300
                                                      : !std::isfinite(y[size_t(k)]));
      }
      INFO(path << " trial " << trial);
      CHECK(mismatches == 0);
      // Never larger than the generic program at the same level.
      Compiled genericO2 = compile(readFile(path), path);
      PassManager same;
      same.addOptimizationLevel(2);
      REQUIRE(same.run(*genericO2.function).empty());
      CHECK(special.function->body.size() <= genericO2.function->body.size());
      if (trial % 5 == 0) {
        std::string fs = emitWith(*special.function, "glsl", EmitKind::Shader, ShaderStage::Fragment);
        std::string ps = emitWith(*special.function, "hlsl", EmitKind::Shader, ShaderStage::Fragment);
        ValidationResult g = validateShader(fs, ShaderLanguage::GLSL, ShaderKind::Fragment);
        ValidationResult h = validateShader(ps, ShaderLanguage::HLSL, ShaderKind::Fragment);
        INFO(fs << g.log << ps << h.log);
        CHECK(g.ok);
        CHECK(h.ok);
      }
    }
  }
}
