// The pass manager and the passes: each does what it says, and every pass
// and pipeline preserves the interpreter's value on every example
// (randomised differential test).
#include "TestHelpers.h"
#include "brdf/IRPrinter.h"
#include "brdf/PassManager.h"
#include <catch2/catch.hpp>
#include <random>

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
  REQUIRE(pm.addPipeline(pipeline).empty());
  PassRunOptions options;
  options.verifyEach = true;
  REQUIRE(pm.run(f, options).empty());
}

TEST_CASE("pass manager: unknown passes are named with the known ones", "[passes]") {
  PassManager pm;
  std::string error = pm.addPipeline("cse,frobnicate");
  CHECK(error.find("unknown pass 'frobnicate'") != std::string::npos);
  CHECK(error.find("constfold, cse, dce") != std::string::npos);
  CHECK(!PassManager().addPipeline(",").empty());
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

TEST_CASE("pipelines: every pass and -O level preserves the value on every example", "[passes][differential]") {
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> unit(0, 1);
  auto direction = [&] {
    double z = unit(rng), phi = 2 * M_PI * unit(rng), r = std::sqrt(1 - z * z);
    return Vec3d{r * std::cos(phi), r * std::sin(phi), z};
  };
  std::vector<std::string> pipelines = {"constfold", "cse", "dce", "constfold,cse,dce"};
  for (const PassInfo &p : registeredPasses())
    if (std::find(pipelines.begin(), pipelines.end(), std::string(p.name)) == pipelines.end())
      pipelines.push_back(std::string(p.name));
  for (const std::string &path : exampleFiles()) {
    Compiled reference = compile(readFile(path), path);
    REQUIRE(reference.function);
    std::vector<std::pair<Vec3d, Vec3d>> inputs;
    for (int i = 0; i < 200; ++i)
      inputs.push_back({direction(), direction()});
    auto check = [&](const Function &optimised, const std::string &label) {
      INFO(path << " " << label);
      Interpreter<double> a(*reference.function), b(optimised);
      auto params = defaultParamValues(*reference.function);
      for (auto &[wi, wo] : inputs) {
        Vec3d x = a.evaluate(wi, wo, params), y = b.evaluate(wi, wo, params);
        for (int k = 0; k < 3; ++k) {
          if (std::isnan(x[k])) {
            CHECK(std::isnan(y[k]));
            continue;
          }
          CHECK(relativelyClose(y[k], x[k], 1e-12));
        }
      }
    };
    for (const std::string &pipeline : pipelines) {
      Compiled c = compile(readFile(path), path);
      runPipeline(*c.function, pipeline);
      check(*c.function, pipeline);
    }
    for (unsigned level = 1; level <= 3; ++level) {
      Compiled c = compile(readFile(path), path);
      PassManager pm;
      pm.addOptimizationLevel(level);
      REQUIRE(pm.run(*c.function).empty());
      check(*c.function, "-O" + std::to_string(level));
      CHECK(c.function->body.size() <= reference.function->body.size());
    }
  }
}
