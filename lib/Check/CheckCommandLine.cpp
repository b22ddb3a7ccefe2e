#include "brdf/CheckCommandLine.h"
#include "brdf/ToolSupport.h"
#include <charconv>

namespace brdf {

std::string checkOptionsFromCommandLine(const CommandLine &cl, CheckOptions &options, PassOptions &passOptions) {
  if (auto samples = cl.value("--samples")) {
    unsigned n = 0;
    auto [ptr, ec] = std::from_chars(samples->data(), samples->data() + samples->size(), n);
    if (ec != std::errc() || ptr != samples->data() + samples->size() || n < 4 || n > 100000000)
      return "--samples wants a whole number from 4 to 100000000, not '" + *samples + "'";
    options.albedoSamples = n;
  }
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
