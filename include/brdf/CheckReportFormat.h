// brdf-check's report as text and as JSON, and its verdict: in the library
// so that every front end (the tool, the studio's check pane, the API)
// says the same thing in the same words.
#pragma once
#include "brdf/NumericCheck.h"
#include <string>

namespace brdf {

// What the report says about the run beyond the measurements.
struct CheckReportContext {
  std::string file;        // the program's source file
  std::string level;       // "-O2"
  size_t instructions = 0; // in the checked program
  unsigned albedoSamples = 0;
  bool halfPrecision = true; // the fp16 section is present
  bool strictEnergy = false; // --strict-energy: an energy gain fails the verdict
  // Why the bound against the source is what it is ("no approximation asked
  // for", "the --max-rel-error budget").
  std::string boundReason;
  unsigned gpuTrials = 8; // CheckOptions::gpuTrials, for the GPU section's heading
};

struct CheckVerdict {
  size_t nonFinite = 0; // NaN or Inf evaluations on the stress set
  bool differsFromSource = false;
  bool energyFails = false; // only under strictEnergy
  bool failed() const { return nonFinite || differsFromSource || energyFails; }
};

CheckVerdict checkVerdict(const CheckReport &r, const CheckReportContext &context);

// The report brdf-check prints, ending with the verdict line.
std::string formatCheckReportText(const CheckReport &r, const CheckReportContext &context);
// The same as one JSON object (docs/tools/brdf-check.md); undefined
// statistics are null.
std::string formatCheckReportJson(const CheckReport &r, const CheckReportContext &context);

} // namespace brdf
