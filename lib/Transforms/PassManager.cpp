#include "brdf/PassManager.h"
#include "brdf/IRPrinter.h"
#include "brdf/IRVerifier.h"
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

std::string PassManager::addPipeline(std::string_view text) {
  Stage stage;
  size_t start = 0;
  while (start <= text.size()) {
    size_t comma = text.find(',', start);
    std::string name = trim(text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (name.empty())
      return "empty pass name in the pipeline '" + std::string(text) + "'";
    if (!createPass(name))
      return "unknown pass '" + name + "'; the known passes are: " + knownPassList();
    stage.passes.push_back(name);
    if (comma == std::string_view::npos)
      break;
    start = comma + 1;
  }
  stages_.push_back(std::move(stage));
  return "";
}

void PassManager::addOptimizationLevel(unsigned level) {
  if (level == 0)
    return;
  Stage stage;
  stage.passes = {"constfold", "cse", "dce"};
  stage.untilFixedPoint = level >= 2;
  stages_.push_back(std::move(stage));
}

std::vector<std::string> PassManager::run(Function &f, const PassRunOptions &options) const {
  std::vector<std::string> failures;
  for (const Stage &stage : stages_) {
    // A fixed point is reached in a handful of rounds; the bound only
    // guards against two passes that undo each other.
    for (unsigned round = 0; round < (stage.untilFixedPoint ? 16u : 1u); ++round) {
      bool changed = false;
      for (const std::string &name : stage.passes) {
        auto pass = createPass(name);
        changed |= pass->run(f);
        if (options.printAfterAll && options.log)
          *options.log << "; *** IR after " << name << " ***\n" << printFunction(f);
        if (options.verifyEach)
          for (const VerifierError &problem : verifyFunction(f))
            failures.push_back("after pass '" + name + "': " + problem.message);
        if (!failures.empty())
          return failures;
      }
      if (!changed)
        break;
    }
  }
  return failures;
}

} // namespace brdf
