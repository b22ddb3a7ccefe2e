// Runs a pipeline of passes: -passes=a,b,c or an -O level.
#pragma once
#include "brdf/Expected.h"
#include "brdf/Pass.h"
#include <iosfwd>
#include <string>

namespace brdf {

struct PassRunOptions {
  bool printAfterAll = false; // print the IR after every pass
  bool verifyEach = false;    // run the verifier after every pass
  bool stats = false;         // print each pass's instruction counts before and after
  bool timePasses = false;    // print the time spent in each pass
  std::ostream *log = nullptr; // where the above write (stderr in tools)
};

class PassManager {
public:
  // Parses "a,b,c" (spaces allowed). Fails naming the unknown pass and
  // listing the known ones.
  Status addPipeline(std::string_view text);
  // -O0: nothing. -O1: constfold, instsimplify, cse, dce. -O2: those with
  // fresnel-inline, pow-reduce and guard (unless the pass options turn
  // guard off: set them first), repeated to a fixed point. -O3: as -O2.
  void addOptimizationLevel(unsigned level);
  // Options every pass is created with (--fresnel, --fast-math).
  void setPassOptions(const PassOptions &options) { passOptions_ = options; }
  bool empty() const { return stages_.empty(); }

  // Returns verifier failures (with the pass that caused them); empty on success.
  std::vector<std::string> run(Function &f, const PassRunOptions &options = {}) const;

private:
  struct Stage {
    std::vector<std::string> passes;
    bool untilFixedPoint = false;
  };
  std::vector<Stage> stages_;
  PassOptions passOptions_;
};

std::string knownPassList();

} // namespace brdf
