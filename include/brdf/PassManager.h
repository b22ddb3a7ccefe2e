// Runs a pipeline of passes: -passes=a,b,c or an -O level.
#pragma once
#include "brdf/Pass.h"
#include <iosfwd>
#include <string>

namespace brdf {

struct PassRunOptions {
  bool printAfterAll = false; // print the IR after every pass
  bool verifyEach = false;    // run the verifier after every pass
  std::ostream *log = nullptr; // where --print-after-all writes (stderr in tools)
};

class PassManager {
public:
  // Parses "a,b,c" (spaces allowed). Returns "" or an error that names the
  // unknown pass and lists the known ones.
  std::string addPipeline(std::string_view text);
  // -O0: nothing. -O1: constfold, cse, dce. -O2, -O3: that, repeated to a
  // fixed point (later passes join these levels; see docs/passes.md).
  void addOptimizationLevel(unsigned level);
  bool empty() const { return stages_.empty(); }

  // Returns verifier failures (with the pass that caused them); empty on success.
  std::vector<std::string> run(Function &f, const PassRunOptions &options = {}) const;

private:
  struct Stage {
    std::vector<std::string> passes;
    bool untilFixedPoint = false;
  };
  std::vector<Stage> stages_;
};

std::string knownPassList();

} // namespace brdf
