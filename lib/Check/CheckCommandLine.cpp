#include "brdf/CheckCommandLine.h"
#include "brdf/ToolSupport.h"
#include <charconv>

namespace brdf {

Status checkOptionsFromCommandLine(const CommandLine &cl, CheckOptions &options, PassOptions &passOptions) {
  if (auto samples = cl.value("--samples"); samples && !parseWholeNumber(*samples, 4, 100000000, options.albedoSamples))
    return failure("--samples wants a whole number from 4 to 100000000, not '" + *samples + "'");
  options.halfPrecision = !cl.has("--no-fp16");
  options.gpuPrecision = cl.value("--precision") == "gpu";
  if (Status status = passOptionsFromCommandLine(cl, passOptions); !status)
    return status;
  options.sourceBound = std::max(kSourceAgreementBound, passOptions.maxRelativeError);
  return {};
}

Status checkAgainstSource(const Function &compiled, const Function &source, const std::string &compiledPath,
                               const std::string &sourcePath) {
  for (const Parameter &p : compiled.params) {
    int j = source.findParam(p.name);
    if (j < 0)
      return failure("--against: " + sourcePath + " has no parameter '" + p.name + "' that " + compiledPath +
                     " has: is it the program's source?");
    if (source.params[size_t(j)].kind != p.kind)
      return failure("--against: " + sourcePath + " declares '" + p.name + "' with another type than " + compiledPath +
                     " has: is it the program's source?");
  }
  return {};
}

} // namespace brdf
