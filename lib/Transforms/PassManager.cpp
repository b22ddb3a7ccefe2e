#include "brdf/PassManager.h"
#include "brdf/IRPrinter.h"
#include "brdf/IRVerifier.h"
#include <algorithm>
#include <chrono>
#include <ostream>

namespace brdf {

std::string knownPassList() {
  std::string list;
  for (const PassInfo &info : registeredPasses())
    list += (list.empty() ? "" : ", ") + std::string(info.name);
  return list;
}

static std::string trim(std::string_view s) {
  size_t b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string_view::npos ? "" : std::string(s.substr(b, e - b + 1));
}

Status PassManager::addPipeline(std::string_view text) {
  Stage stage;
  size_t start = 0;
  while (start <= text.size()) {
    size_t comma = text.find(',', start);
    std::string name = trim(text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (name.empty())
      return failure("empty pass name in the pipeline '" + std::string(text) + "'");
    if (!createPass(name))
      return failure("unknown pass '" + name + "'; the known passes are: " + knownPassList());
    stage.passes.push_back(name);
    if (comma == std::string_view::npos)
      break;
    start = comma + 1;
  }
  stages_.push_back(std::move(stage));
  return {};
}

void PassManager::addOptimizationLevel(unsigned level) {
  if (level == 0)
    return;
  Stage stage;
  stage.passes = {"constfold", "instsimplify", "cse", "dce"};
  if (level >= 2) {
    // cancel after cse, which makes the two N.I of a quotient one value;
    // guard after both: it sees x * x as a square, and no division that
    // cancels keeps a guard.
    stage.passes = {"constfold", "instsimplify", "fresnel-inline", "pow-reduce", "cse", "cancel", "dce"};
    if (passOptions_.guard)
      stage.passes.insert(stage.passes.begin() + 6, "guard");
    stage.untilFixedPoint = true;
  }
  stages_.push_back(std::move(stage));
  if (level >= 2 && passOptions_.maxRelativeError > 0)
    stages_.push_back({{"approx", "constfold", "cse", "dce"}, false});
}

// -DBRDF_VERIFY_EACH=ON (the default of a Debug build): the verifier after
// every pass, whatever the tool asked for.
#ifdef BRDF_VERIFY_EACH
constexpr bool kVerifyEachPass = true;
#else
constexpr bool kVerifyEachPass = false;
#endif

std::vector<std::string> PassManager::run(Function &f, const PassRunOptions &options) const {
  std::vector<std::string> failures;
  std::vector<std::pair<std::string, double>> seconds; // per pass name, in first-run order
  for (const Stage &stage : stages_) {
    // A fixed point is reached in a handful of rounds; the bound only
    // guards against two passes that undo each other.
    for (unsigned round = 0; round < (stage.untilFixedPoint ? 16u : 1u); ++round) {
      bool changed = false;
      for (const std::string &name : stage.passes) {
        auto pass = createPass(name, passOptions_);
        size_t before = f.body.size();
        auto start = std::chrono::steady_clock::now();
        changed |= pass->run(f);
        double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        auto slot = std::find_if(seconds.begin(), seconds.end(), [&](auto &p) { return p.first == name; });
        if (slot == seconds.end())
          seconds.push_back({name, elapsed});
        else
          slot->second += elapsed;
        if (options.stats && options.log)
          *options.log << "; stats: " << name << ": " << before << " -> " << f.body.size() << " instructions\n";
        if (options.printAfterAll && options.log)
          *options.log << "; *** IR after " << name << " ***\n" << printFunction(f);
        if (options.verifyEach || kVerifyEachPass)
          for (const VerifierError &problem : verifyFunction(f))
            failures.push_back("after pass '" + name + "': " + problem.message);
        if (!failures.empty())
          return failures;
      }
      if (!changed)
        break;
    }
  }
  if (options.timePasses && options.log) {
    double total = 0;
    for (auto &[name, t] : seconds)
      total += t;
    *options.log << "; time-passes: total " << total * 1e3 << " ms\n";
    for (auto &[name, t] : seconds)
      *options.log << ";   " << name << ": " << t * 1e3 << " ms\n";
  }
  return failures;
}

} // namespace brdf
