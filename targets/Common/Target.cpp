// What every target shares through its base class (include/brdf/Target.h):
// the refusal of a kind it does not write, before the target sees it, and
// the IR expansion of every composite operation its table does not spell.
#include "brdf/Target.h"
#include "OperationTable.h"
#include "brdf/Expansions.h"

namespace brdf {

std::string_view emitKindName(EmitKind kind) {
  switch (kind) {
  case EmitKind::Shader: return "shader";
  case EmitKind::Function: return "function";
  case EmitKind::Reflection: return "reflection";
  case EmitKind::Material: return "material";
  case EmitKind::Gradient: return "gradient";
  }
  return "shader";
}

std::string Target::unsupportedKind(EmitKind kind) const {
  std::string written;
  for (EmitKind k : {EmitKind::Shader, EmitKind::Function, EmitKind::Reflection, EmitKind::Material, EmitKind::Gradient})
    if (supports(k))
      written += (written.empty() ? "" : ", ") + std::string(emitKindName(k));
  return "the " + std::string(name()) + " target writes no --emit=" + std::string(emitKindName(kind)) +
         " (it writes " + written + ")";
}

Expected<std::string> Target::emit(const Function &f, const TargetOptions &options) const {
  if (!supports(options.emit))
    return failure(unsupportedKind(options.emit));
  // Only --emit=gradient prints the partials; anywhere else their code is
  // dead, and goes.
  if (!f.partials.empty() && options.emit != EmitKind::Gradient)
    return emit(withoutPartials(f), options);
  // A composite the target has no spelling for reaches it as its expansion
  // (Lowering Expand in Opcodes.def), on a copy: the caller's IR keeps it.
  auto unspelled = [&](Opcode op) { return operations().form(op).empty(); };
  if (!needsExpansion(f, unspelled))
    return generate(f, options);
  Function expanded = cloneFunction(f);
  expandOperations(expanded, unspelled);
  return generate(expanded, options);
}

} // namespace brdf
