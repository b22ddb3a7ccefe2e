// A compiled BRDF: its verified IR (which Compiler::optimize rewrites in
// place) and the source it came from. Opaque: the IR is the compiler's
// own, reached through Compiler, ir() and instructionCount().
#pragma once
#include <cstddef>
#include <memory>
#include <string>

namespace brdfc {

class Module {
public:
  ~Module();
  Module(Module &&) noexcept;
  Module &operator=(Module &&) noexcept;

  // From @name, or the stem of the display name it was compiled as.
  const std::string &name() const;
  // The textual IR (.bir), as brdf-opt prints it.
  std::string ir() const;
  // Instructions in the body: what optimisation reduces.
  size_t instructionCount() const;

  // The compiler's side; defined in lib/API, where Compiler makes one.
  struct Impl;
  explicit Module(std::unique_ptr<Impl> impl);
  Impl &impl() { return *impl_; }
  const Impl &impl() const { return *impl_; }

private:
  std::unique_ptr<Impl> impl_;
};

} // namespace brdfc
