#include "brdf/CheckCommandLine.h"
#include "brdf/ToolSupport.h"
#include <charconv>

namespace brdf {

std::string checkOptionsFromCommandLine(const CommandLine &cl, CheckOptions &options, PassOptions &passOptions) {
  if (auto samples = cl.value("--samples"); samples && !parseWholeNumber(*samples, 4, 100000000, options.albedoSamples))
    return "--samples wants a whole number from 4 to 100000000, not '" + *samples + "'";
  options.halfPrecision = !cl.has("--no-fp16");
  if (std::string error = passOptionsFromCommandLine(cl, passOptions); !error.empty())
    return error;
  options.sourceBound = std::max(kSourceAgreementBound, passOptions.maxRelativeError);
  return "";
}

std::string checkAgainstSource(const Function &compiled, const Function &source, const std::string &compiledPath,
                               const std::string &sourcePath) {
  for (const Parameter &p : compiled.params) {
    int j = source.findParam(p.name);
    if (j < 0)
      return "--against: " + sourcePath + " has no parameter '" + p.name + "' that " + compiledPath +
             " has: is it the program's source?";
    if (source.params[size_t(j)].kind != p.kind)
      return "--against: " + sourcePath + " declares '" + p.name + "' with another type than " + compiledPath +
             " has: is it the program's source?";
  }
  return "";
}

} // namespace brdf
