#include "ApiInternals.h"
#include "brdf/IRPrinter.h"
#include "brdf/ModuleIR.h"

namespace brdfc {

Module::Module(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Module::~Module() = default;
Module::Module(Module &&) noexcept = default;
Module &Module::operator=(Module &&) noexcept = default;

const std::string &Module::name() const { return impl_->function->name; }
std::string Module::ir() const { return brdf::printFunction(*impl_->function); }
size_t Module::instructionCount() const { return impl_->function->body.size(); }

} // namespace brdfc

namespace brdf {

Function &moduleFunction(brdfc::Module &module) { return *module.impl().function; }
const Function &moduleFunction(const brdfc::Module &module) { return *module.impl().function; }

} // namespace brdf
