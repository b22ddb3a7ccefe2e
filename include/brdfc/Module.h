// A compiled BRDF: its verified IR (which Compiler::optimize rewrites in
// place) and the source it came from.
#pragma once
#include "brdf/Function.h"
#include <memory>
#include <string>

namespace brdfc {

class Module {
public:
  Module(std::unique_ptr<brdf::Function> function, std::shared_ptr<const brdf::SourceBuffer> source);

  // From @name, or the stem of the display name it was compiled as.
  const std::string &name() const { return function_->name; }
  // The textual IR (.bir), as brdf-opt prints it.
  std::string ir() const;
  // Instructions in the body: what optimisation reduces.
  size_t instructionCount() const { return function_->body.size(); }
  const brdf::Function &function() const { return *function_; }
  brdf::Function &function() { return *function_; }
  const std::shared_ptr<const brdf::SourceBuffer> &source() const { return source_; }

private:
  std::unique_ptr<brdf::Function> function_;
  std::shared_ptr<const brdf::SourceBuffer> source_;
};

} // namespace brdfc
