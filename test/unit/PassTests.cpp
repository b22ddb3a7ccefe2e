// The pass manager and the passes: each does what it says, and every pass
// and pipeline preserves the interpreter's value on every example
// (randomised differential test).
#include "TestHelpers.h"
#include "brdf/IRPrinter.h"
#include "brdf/PassManager.h"
#include "brdf/RangeAnalysis.h"
#include "brdf/StressSet.h"
#include <catch2/catch.hpp>
#include <map>
#include <random>
#include <set>

using namespace brdf;
using namespace brdf::test;

static size_t countOp(const Function &f, Opcode op) {
  size_t n = 0;
  for (const auto &inst : f.body)
    n += inst->op == op;
  return n;
}

static void runPipeline(Function &f, const std::string &pipeline) {
  PassManager pm;
  REQUIRE(pm.addPipeline(pipeline).ok());
  PassRunOptions options;
  options.verifyEach = true;
  REQUIRE(pm.run(f, options).empty());
}

TEST_CASE("pass manager: unknown passes are named with the known ones", "[passes]") {
  PassManager pm;
  Status added = pm.addPipeline("cse,frobnicate");
  CHECK_FALSE(added);
  CHECK(added.error().find("unknown pass 'frobnicate'") != std::string::npos);
  CHECK(added.error().find("constfold, instsimplify, cse, dce, fresnel-inline, pow-reduce") != std::string::npos);
  CHECK(!PassManager().addPipeline(",").ok());
}

TEST_CASE("cse: dot(N, H) and dot(H, N) are one value", "[passes][cse]") {
  Compiled c = compile("dot(N, H) * 2 + dot(H, N) * 3 + 2 * dot(N, H)\n");
  REQUIRE(c.function);
  CHECK(countOp(*c.function, Opcode::Dot) == 3);
  runPipeline(*c.function, "cse");
  CHECK(countOp(*c.function, Opcode::Dot) == 1);
  // 2 * x and x * 2 are one value too.
  CHECK(countOp(*c.function, Opcode::Mul) == 2);
}

TEST_CASE("cse: does not merge different constants or non-commutative operands", "[passes][cse]") {
  Compiled c = compile("a = dot(N, I)\nb = dot(N, O)\n(a - b) * (b - a) + a * 0 + b * -0\n");
  REQUIRE(c.function);
  runPipeline(*c.function, "constfold,cse");
  CHECK(countOp(*c.function, Opcode::Sub) == 2);
  CHECK(countOp(*c.function, Opcode::Const) == 2); // 0 and -0 stay apart
}

TEST_CASE("constfold: folds constants through the interpreter and resolves selects", "[passes][constfold]") {
  Compiled c = compile("x = pi * 2 + sqrt(4)\ny = 1 < 2 ? dot(N, I) : dot(N, O)\nx * y\n");
  REQUIRE(c.function);
  runPipeline(*c.function, "constfold,dce");
  CHECK(countOp(*c.function, Opcode::Select) == 0);
  CHECK(countOp(*c.function, Opcode::Sqrt) == 0);
  CHECK(c.function->usedBuiltins() == std::vector<Builtin>{Builtin::I, Builtin::N});
  bool found = false;
  for (const auto &inst : c.function->body)
    found |= inst->op == Opcode::Const && inst->constant[0] == 2 * M_PI + 2;
  CHECK(found);
}

TEST_CASE("dce: removes values that do not reach the result", "[passes][dce]") {
  Compiled c = compile("unused = sin(dot(N, O))\nd = dot(N, I)\nd\n");
  REQUIRE(c.function);
  runPipeline(*c.function, "dce");
  CHECK(countOp(*c.function, Opcode::Sin) == 0);
  CHECK(c.function->usedBuiltins() == std::vector<Builtin>{Builtin::I, Builtin::N});
}

// Random parameters inside their declared ranges (around the default where
// there is none), as the differential test samples them.
static std::vector<Vec3d> randomParams(const Function &f, std::mt19937_64 &rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Vec3d> values;
  for (const Parameter &p : f.params) {
    Vec3d v = p.defaultValue;
    for (int k = 0; k < (p.kind == ParamKind::Color ? 3 : 1); ++k) {
      if (p.kind == ParamKind::Bool)
        v[k] = unit(rng) < 0.5 ? 0 : 1;
      else if (p.range)
        v[k] = p.range->first + (p.range->second - p.range->first) * unit(rng);
      else if (p.kind == ParamKind::Color)
        v[k] = unit(rng);
      else
        v[k] = p.defaultValue[0] == 0 ? unit(rng) : p.defaultValue[0] * (0.5 + unit(rng));
    }
    if (p.kind != ParamKind::Color)
      v[1] = v[2] = v[0];
    values.push_back(v);
  }
  return values;
}

static Vec3d randomDirection(std::mt19937_64 &rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  double z = unit(rng), phi = 2 * M_PI * unit(rng), r = std::sqrt(std::max(0.0, 1 - z * z));
  return Vec3d{r * std::cos(phi), r * std::sin(phi), z};
}

// Compares `optimised` with `reference` at `samples` random directions and
// parameter sets: finite values to `tolerance` relative, non-finite values
// in the same places. Parameters are matched by name (dce may drop some).
static void expectSameValues(const Function &reference, const Function &optimised, const std::string &label,
                             double tolerance, unsigned samples, uint64_t seed) {
  std::mt19937_64 rng(seed);
  Interpreter<double> a(reference), b(optimised);
  Interpreter<long double> exact(reference);
  unsigned mismatches = 0;
  for (unsigned s = 0; s < samples; ++s) {
    Vec3d wi = randomDirection(rng), wo = randomDirection(rng);
    std::vector<Vec3d> params = randomParams(reference, rng), reduced;
    for (const Parameter &p : optimised.params)
      reduced.push_back(params.at(size_t(reference.findParam(p.name))));
    Vec3d x = a.evaluate(wi, wo, params), y = b.evaluate(wi, wo, reduced);
    auto xl = exact.evaluate({wi[0], wi[1], wi[2]}, {wo[0], wo[1], wo[2]}, params);
    for (int k = 0; k < 3; ++k) {
      // Equal to rounding: within the tolerance of the -O0 value, or (where
      // the formula itself cancels, as 1 - (1 - x)^5 at x -> 0) no farther
      // from the long double value than twice -O0's own rounding error.
      long double ownError = std::fabs((long double)x[k] - xl[k]);
      bool withinRounding = std::fabs((long double)y[k] - xl[k]) <= 2 * ownError + tolerance * std::fabs(xl[k]);
      bool same = std::isfinite(x[k]) ? std::isfinite(y[k]) && (relativelyClose(y[k], x[k], tolerance) || withinRounding)
                                      : !std::isfinite(y[k]);
      if (!same && mismatches++ < 3) {
        std::ostringstream at;
        at.precision(17);
        at << label << ": wi " << wi[0] << " " << wi[1] << " " << wi[2] << " wo " << wo[0] << " " << wo[1] << " "
           << wo[2] << " channel " << k << ": " << x[k] << " became " << y[k] << "; parameters";
        for (const Vec3d &v : params)
          at << " " << v[0];
        INFO(at.str());
        CHECK(same);
      }
    }
  }
  INFO(label);
  CHECK(mismatches == 0);
}

static std::unique_ptr<Function> optimised(const std::string &path, const std::string &pipeline, unsigned level,
                                           const PassOptions &options = {}) {
  Compiled c = compile(readFile(path), path);
  REQUIRE(c.function);
  PassManager pm;
  pm.setPassOptions(options);
  pm.addOptimizationLevel(level);
  if (!pipeline.empty())
    REQUIRE(pm.addPipeline(pipeline).ok());
  PassRunOptions run;
  run.verifyEach = true;
  REQUIRE(pm.run(*c.function, run).empty());
  return std::move(c.function);
}

TEST_CASE("pipelines: every pass and -O level preserves the value on every example", "[passes][differential]") {
  std::vector<std::string> pipelines;
  for (const PassInfo &p : registeredPasses())
    pipelines.push_back(std::string(p.name));
  pipelines.push_back("constfold,instsimplify,cse,dce");
  uint64_t seed = 20261214;
  for (const std::string &path : exampleFiles()) {
    Compiled reference = compile(readFile(path), path);
    REQUIRE(reference.function);
    for (const std::string &pipeline : pipelines)
      expectSameValues(*reference.function, *optimised(path, pipeline, 0), path + " -passes=" + pipeline, 1e-12,
                       2000, ++seed);
    for (unsigned level = 1; level <= 3; ++level) {
      auto f = optimised(path, "", level);
      expectSameValues(*reference.function, *f, path + " -O" + std::to_string(level), 1e-12, 2000, ++seed);
      // -O1 only shrinks; -O2 expands fresnel into IR on purpose.
      if (level == 1)
        CHECK(f->body.size() <= reference.function->body.size());
    }
  }
}

TEST_CASE("pipelines: running a pipeline twice changes nothing the second time", "[passes][idempotence]") {
  for (const std::string &path : exampleFiles()) {
    for (unsigned level = 1; level <= 3; ++level) {
      INFO(path << " -O" << level);
      auto f = optimised(path, "", level);
      std::string once = printFunction(*f);
      PassManager again;
      again.addOptimizationLevel(level);
      REQUIRE(again.run(*f).empty());
      CHECK(printFunction(*f) == once);
    }
  }
}

TEST_CASE("pipelines: the paper's Blinn-Phong at -O2 has no repeated dot and no dead value", "[passes]") {
  auto f = optimised(BRDF_SOURCE_DIR "/examples/paper/blinn-phong-params.brdf", "", 2);
  std::set<std::pair<const Instruction *, const Instruction *>> dots;
  std::map<const Instruction *, unsigned> uses;
  for (const auto &inst : f->body) {
    if (inst->op == Opcode::Dot)
      CHECK(dots.insert(std::minmax(inst->operands[0], inst->operands[1])).second);
    for (unsigned k = 0; k < inst->numOperands; ++k)
      ++uses[inst->operands[k]];
  }
  ++uses[f->result];
  for (const auto &inst : f->body)
    CHECK(uses[inst] > 0);
}

static std::unique_ptr<Function> run(const std::string &source, const std::string &pipeline,
                                     const PassOptions &options = {}) {
  Compiled c = compile(source);
  REQUIRE(c.function);
  PassManager pm;
  pm.setPassOptions(options);
  REQUIRE(pm.addPipeline(pipeline).ok());
  PassRunOptions o;
  o.verifyEach = true;
  REQUIRE(pm.run(*c.function, o).empty());
  return std::move(c.function);
}

TEST_CASE("instsimplify: identities exact in IEEE arithmetic", "[passes][instsimplify]") {
  const std::string cleanup = "instsimplify,cse,dce";
  CHECK(countOp(*run("dot(N, I) * 1 + 0\n", cleanup), Opcode::Mul) == 0);
  CHECK(countOp(*run("dot(N, I) * 1 + 0\n", cleanup), Opcode::Add) == 0);
  CHECK(countOp(*run("-(-dot(N, I))\n", cleanup), Opcode::Neg) == 0);
  CHECK(countOp(*run("max(dot(N, I), dot(N, I))\n", "cse," + cleanup), Opcode::Max) == 0);
  CHECK(countOp(*run("x = dot(N, I)\nx / 4\n", cleanup), Opcode::Div) == 0); // 1/4 is exact
  CHECK(countOp(*run("x = dot(N, I)\nx / 3\n", cleanup), Opcode::Div) == 1); // 1/3 is not
  CHECK(countOp(*run("x = dot(N, I)\nx / 0\n", cleanup), Opcode::Div) == 1);
}

TEST_CASE("instsimplify: x * 0 only where x is provably finite", "[passes][instsimplify]") {
  // N.I is in [-1, 1]; N.H is NaN when I = -O, so its product with 0 stays.
  CHECK(countOp(*run("dot(N, I) * 0 + 1\n", "instsimplify,dce"), Opcode::Dot) == 0);
  CHECK(countOp(*run("dot(N, H) * 0 + 1\n", "instsimplify,dce"), Opcode::Dot) == 1);
  CHECK(countOp(*run("param k = 2 in [0, 10]\nk * 0 + 1\n", "instsimplify,dce"), Opcode::Param) == 0);
  CHECK(countOp(*run("param k = 2\nk * 0 + 1\n", "instsimplify,dce"), Opcode::Param) == 1); // no range: could be inf
  CHECK(countOp(*run("(1 / dot(N, I)) * 0\n", "instsimplify,dce"), Opcode::Div) == 1);
}

TEST_CASE("instsimplify: builtin and frame identities", "[passes][instsimplify]") {
  auto f = run("dot(N, N) + dot(I, I) + length(O) + dot(N, T) + dot(B, N) + dot(T, B)\n", "instsimplify,constfold,dce");
  REQUIRE(f->result->op == Opcode::Const);
  CHECK(f->result->constant[0] == 3);
  CHECK(countOp(*run("dot(H, H)\n", "instsimplify"), Opcode::Dot) == 1); // NaN at I = -O stays NaN
  auto r = run("dot(N, R)\n", "instsimplify,cse,dce");
  CHECK(r->usedBuiltins() == std::vector<Builtin>{Builtin::I, Builtin::N});
  Vec3d wi = unitVector(40, 10);
  CHECK(relativelyClose(evaluateAt(*r, wi, {0, 0, 1})[0], wi[2], 1e-15));
}

TEST_CASE("instsimplify: sqrt(x * x) becomes abs(x) only under fast math", "[passes][instsimplify]") {
  const std::string source = "x = dot(N, I) - 2\nsqrt(x * x)\n";
  CHECK(countOp(*run(source, "instsimplify,dce"), Opcode::Sqrt) == 1);
  PassOptions fast;
  fast.fastMath = true;
  auto f = run(source, "instsimplify,dce", fast);
  CHECK(countOp(*f, Opcode::Sqrt) == 0);
  CHECK(countOp(*f, Opcode::Abs) == 1);
}

TEST_CASE("dce keeps the interface; prune-interface removes parameters nothing reads", "[passes][dce]") {
  const char *source = "param unused = 3\nparam k = 2\nparam gone = 1\nx = gone * 2\nk * dot(N, I)\n";
  CHECK(run(source, "dce")->params.size() == 3);
  auto f = run(source, "dce,prune-interface");
  REQUIRE(f->params.size() == 1);
  CHECK(f->params[0].name == "k");
  CHECK(evaluateAt(*f, {0, 0, 1}, {0, 0, 1})[0] == 2);
}

TEST_CASE("fresnel-inline: Schlick as three products", "[passes][fresnel]") {
  auto f = run("param f0: color = rgb(0.9, 0.6, 0.3)\nfresnel(f0, dot(O, H))\n", "fresnel-inline");
  CHECK(countOp(*f, Opcode::Fresnel) == 0);
  CHECK(countOp(*f, Opcode::Pow) == 0);
  CHECK(countOp(*f, Opcode::Mul) == 4); // m*m, m2*m2, m4*m, (1 - f0) * m5
  Compiled reference = compile("param f0: color = rgb(0.9, 0.6, 0.3)\nfresnel(f0, dot(O, H))\n");
  expectSameValues(*reference.function, *f, "schlick", 1e-12, 2000, 7);
}

// Cook & Torrance (1982) Eq. 8, written out independently of the pass.
static double dielectricFresnel(double f0, double c) {
  double eta = (1 + std::sqrt(f0)) / (1 - std::sqrt(f0));
  double g = std::sqrt(eta * eta + c * c - 1);
  double a = (g - c) / (g + c), b = (c * (g + c) - 1) / (c * (g - c) + 1);
  return 0.5 * a * a * (1 + b * b);
}

TEST_CASE("fresnel-inline: --fresnel=exact is the dielectric Fresnel reflectance", "[passes][fresnel]") {
  PassOptions exact;
  exact.fresnel = FresnelExpansion::Exact;
  for (double f0 : {0.02, 0.04, 0.5, 0.9}) {
    auto f = run("fresnel(" + std::to_string(f0) + ", dot(O, H))\n", "fresnel-inline", exact);
    CHECK(countOp(*f, Opcode::Fresnel) == 0);
    double parsed = std::stod(std::to_string(f0));
    for (double theta : {0.0, 30.0, 60.0, 85.0, 89.9}) {
      Vec3d wi = unitVector(theta, 0), wo = unitVector(theta, 180); // H = N, O.H = cos theta
      double c = std::cos(theta * M_PI / 180);
      CHECK(relativelyClose(evaluateAt(*f, wi, wo)[0], dielectricFresnel(parsed, c), 1e-12));
    }
    // At normal incidence it is f0 itself.
    CHECK(relativelyClose(evaluateAt(*f, {0, 0, 1}, {0, 0, 1})[0], parsed, 1e-12));
  }
}

TEST_CASE("fresnel-inline: --fresnel=sg stays within its documented bound of Schlick", "[passes][fresnel]") {
  PassOptions sg;
  sg.fresnel = FresnelExpansion::SphericalGaussian;
  auto f = run("fresnel(0, dot(O, H))\n", "fresnel-inline", sg); // f0 = 0: the weight alone
  double worst = 0;
  for (int i = 0; i <= 10000; ++i) {
    double theta = 90.0 * i / 10000;
    Vec3d wi = unitVector(theta, 0), wo = unitVector(theta, 180);
    double c = std::cos(theta * M_PI / 180);
    worst = std::max(worst, std::fabs(evaluateAt(*f, wi, wo)[0] - std::pow(1 - c, 5)));
  }
  // docs/passes.md: |sg - (1 - c)^5| <= 0.0038 for c in [0, 1] (measured
  // 0.00377), so |F_sg - F_schlick| <= 0.0038 (1 - f0).
  CHECK(worst <= 0.0038);
  CHECK(worst > 0.001); // it is an approximation: the bound is not vacuous
}

TEST_CASE("pow-reduce: the addition chains are valid and shortest", "[passes][pow]") {
  // OEIS A003313: the length of the shortest addition chain for n.
  const unsigned shortest[33] = {0, 0, 1, 2, 2, 3, 3, 4, 3, 4, 4, 5, 4, 5, 5, 5, 4,
                                 5, 5, 6, 5, 6, 6, 6, 5, 6, 6, 6, 6, 7, 6, 7, 5};
  for (unsigned n = 1; n <= 32; ++n) {
    INFO("n = " << n);
    auto f = run("pow(dot(N, I) + 2, " + std::to_string(n) + ")\n", "pow-reduce,dce");
    CHECK(countOp(*f, Opcode::Pow) == 0);
    CHECK(countOp(*f, Opcode::Mul) == shortest[n]);
    double x = unitVector(33, 0)[2] + 2;
    CHECK(relativelyClose(evaluateAt(*f, unitVector(33, 0), {0, 0, 1})[0], std::pow(x, n), 1e-14));
  }
}

TEST_CASE("pow-reduce: negative, half and trivial exponents; vec3; exp(log(x))", "[passes][pow]") {
  // -3 is neg(3) until constfold folds it.
  auto inverse = run("pow(dot(N, I), -3)\n", "constfold,pow-reduce,dce");
  CHECK(countOp(*inverse, Opcode::Pow) == 0);
  CHECK(countOp(*inverse, Opcode::Div) == 1);
  CHECK(countOp(*run("pow(dot(N, I), 0.5)\n", "pow-reduce,dce"), Opcode::Sqrt) == 1);
  CHECK(countOp(*run("pow(dot(N, I), -0.5)\n", "constfold,pow-reduce,dce"), Opcode::InverseSqrt) == 1);
  CHECK(run("pow(dot(N, H), 0)\n", "pow-reduce,dce")->result->op == Opcode::Const);
  CHECK(countOp(*run("pow(dot(N, I), 1)\n", "pow-reduce,dce"), Opcode::Pow) == 0);
  CHECK(countOp(*run("pow(dot(N, I), 2.5)\n", "pow-reduce,dce"), Opcode::Pow) == 1);
  CHECK(countOp(*run("pow(dot(N, I), 33)\n", "pow-reduce,dce"), Opcode::Pow) == 1);
  CHECK(countOp(*run("param c = 3\npow(dot(N, I), c)\n", "pow-reduce,dce"), Opcode::Pow) == 1);
  auto v = run("param kd: color = rgb(0.5, 0.25, 2)\npow(kd, 3)\n", "pow-reduce,dce");
  CHECK(countOp(*v, Opcode::Pow) == 0);
  CHECK(evaluateAt(*v, {0, 0, 1}, {0, 0, 1}) == Vec3d{0.125, 0.015625, 8});
  auto el = run("exp(log(dot(N, I))) + exp2(log2(dot(N, O)))\n", "pow-reduce,dce");
  CHECK(countOp(*el, Opcode::Exp) + countOp(*el, Opcode::Log) + countOp(*el, Opcode::Exp2) == 0);
  // A negative base to an integer power: the real value, as the interpreter gives.
  auto neg = run("pow(dot(N, I) - 2, 3)\n", "pow-reduce,dce");
  CHECK(relativelyClose(evaluateAt(*neg, {0, 0, 1}, {0, 0, 1})[0], -1, 1e-15));
}

TEST_CASE("guard: at non-degenerate points guarded and unguarded -O2 agree to 1e-12", "[passes][guard]") {
  // Non-degenerate: both directions within 85 degrees of N, |I + O| > 1e-3
  // (StressSet.h's isNonDegenerate). The issue asks for 1e-6; the guards'
  // epsilons are far below any value met there, so they agree to rounding.
  uint64_t seed = 8585;
  PassOptions unguarded;
  unguarded.guard = false;
  for (const std::string &path : exampleFiles()) {
    auto guarded = optimised(path, "", 2), plain = optimised(path, "", 2, unguarded);
    Interpreter<double> a(*plain), b(*guarded);
    std::mt19937_64 rng(++seed);
    std::uniform_real_distribution<double> unit(0, 1);
    double cos85 = std::cos(85 * M_PI / 180), worst = 0;
    unsigned compared = 0;
    while (compared < 2000) {
      auto direction = [&] {
        double z = cos85 + (1 - cos85) * unit(rng), phi = 2 * M_PI * unit(rng), r = std::sqrt(1 - z * z);
        return Vec3d{r * std::cos(phi), r * std::sin(phi), z};
      };
      Vec3d wi = direction(), wo = direction();
      if (!isNonDegenerate(wi, wo))
        continue;
      std::vector<Vec3d> params = randomParams(*plain, rng);
      Vec3d x = a.evaluate(wi, wo, params), y = b.evaluate(wi, wo, params);
      for (int k = 0; k < 3; ++k) {
        REQUIRE(std::isfinite(x[k]));
        worst = std::max(worst, std::fabs(x[k] - y[k]) / std::max(std::fabs(x[k]), 1e-300));
      }
      ++compared;
    }
    INFO(path << ": worst relative difference " << worst);
    CHECK(worst <= 1e-12);
  }
}

TEST_CASE("guard: -O2 is finite on the whole stress set, -O0 is not", "[passes][guard]") {
  unsigned unguardedWithNaN = 0;
  for (const std::string &path : exampleFiles()) {
    for (unsigned level : {0u, 2u}) {
      auto f = optimised(path, "", level);
      Interpreter<double> interp(*f);
      StressSet set = buildStressSet(*f, defaultParamValues(*f));
      size_t bad = 0;
      for (const ParameterConfiguration &config : set.configurations)
        for (const DirectionPair &p : set.pairs) {
          Vec3d v = interp.evaluate(p.wi, p.wo, config.values);
          bad += !(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]));
        }
      INFO(path << " -O" << level << ": " << bad << " of " << set.size() << " non-finite");
      if (level == 2)
        CHECK(bad == 0);
      else
        unguardedWithNaN += bad > 0;
    }
  }
  // Most of the corpus divides by a cosine somewhere: the stress set must find it.
  CHECK(unguardedWithNaN >= 10);
}

TEST_CASE("range analysis: what the language guarantees", "[analysis]") {
  Compiled c = compile("param a = 0.5 in [0.25, 2]\n"
                       "d = dot(N, I)\nsq = d * d\nm = 1 - sq\nq = a * a + 1\nhalf = normalize(I + O)\n"
                       "s = I + O\nacos(d) + m + q + dot(half, N) + dot(s, s)\n");
  REQUIRE(c.function);
  auto ranges = computeRanges(*c.function);
  auto named = [&](const char *name) -> const ValueRange & {
    for (const auto &inst : c.function->body)
      if (inst->name == name)
        return ranges.at(inst);
    FAIL("no value named " << name);
    throw;
  };
  // Rounding widens dot(N, I) a little beyond [-1, 1]: that is why acos needs a clamp.
  CHECK(named("d").value.lo < -1);
  CHECK(named("d").value.lo > -1.00001);
  CHECK(named("sq").value.lo == 0);
  CHECK(named("m").value.lo < 0);     // 1 - d^2 can round below 0
  CHECK(named("q").value.lo >= 1.0625 * (1 - 1e-5));
  CHECK(!named("q").mayBeZero());
  CHECK(named("s").length.lo == 0);   // I + O vanishes at I = -O
  CHECK(named("s").length.hi <= 2 * (1 + 1e-5));
  CHECK(named("half").length.lo == 1);
}
