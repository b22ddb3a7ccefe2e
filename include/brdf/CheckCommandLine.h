// brdf-check's options as a command line gives them, for the tool and for
// anything else that runs the same check from the same words.
#pragma once
#include "brdf/Expected.h"
#include "brdf/CommandLine.h"
#include "brdf/NumericCheck.h"
#include "brdf/Pass.h"
#include <string>

namespace brdf {

// --samples, --no-fp16 and the bound against the source (1e-6, or the
// --max-rel-error budget, which `passOptions` returns). Fails with the error.
Status checkOptionsFromCommandLine(const CommandLine &cl, CheckOptions &options, PassOptions &passOptions);

// Fails saying why `source` (the file --against names) cannot be the program's
// source: a parameter of `compiled` it lacks, or declares with another type.
Status checkAgainstSource(const Function &compiled, const Function &source, const std::string &compiledPath,
                               const std::string &sourcePath);

} // namespace brdf
