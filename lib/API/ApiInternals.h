// What the public API (include/brdfc/) holds on the compiler's side, and
// the conversions between its types and the libraries': only lib/API sees
// both, so the installed headers need none of the compiler's.
#pragma once
#include "brdf/Diagnostic.h"
#include "brdf/Function.h"
#include "brdf/Pipeline.h"
#include "brdf/Target.h"
#include "brdfc/Compiler.h"
#include <memory>

namespace brdfc {

struct Module::Impl {
  std::unique_ptr<brdf::Function> function;
  std::shared_ptr<const brdf::SourceBuffer> source;
};

struct Diagnostics::Source {
  std::shared_ptr<const brdf::SourceBuffer> buffer;
};

Diagnostics publicDiagnostics(const std::vector<brdf::Diagnostic> &list,
                              std::shared_ptr<const brdf::SourceBuffer> source);
brdf::TargetOptions internalOptions(const EmitOptions &options);
brdf::Pipeline internalPipeline(const Pipeline &pipeline);

} // namespace brdfc
