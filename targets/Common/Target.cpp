// What every target shares through its base class (include/brdf/Target.h):
// the refusal of a kind it does not write, before the target sees it.
#include "brdf/Target.h"

namespace brdf {

std::string_view emitKindName(EmitKind kind) {
  switch (kind) {
  case EmitKind::Shader: return "shader";
  case EmitKind::Function: return "function";
  case EmitKind::Reflection: return "reflection";
  case EmitKind::Material: return "material";
  }
  return "shader";
}

std::string Target::unsupportedKind(EmitKind kind) const {
  std::string written;
  for (EmitKind k : {EmitKind::Shader, EmitKind::Function, EmitKind::Reflection, EmitKind::Material})
    if (supports(k))
      written += (written.empty() ? "" : ", ") + std::string(emitKindName(k));
  return "the " + std::string(name()) + " target writes no --emit=" + std::string(emitKindName(kind)) +
         " (it writes " + written + ")";
}

Expected<std::string> Target::emit(const Function &f, const TargetOptions &options) const {
  if (!supports(options.emit))
    return failure(unsupportedKind(options.emit));
  return generate(f, options);
}

} // namespace brdf
