#include "brdfc/Module.h"
#include "brdf/IRPrinter.h"

namespace brdfc {

Module::Module(std::unique_ptr<brdf::Function> function, std::shared_ptr<const brdf::SourceBuffer> source)
    : function_(std::move(function)), source_(std::move(source)) {}

std::string Module::ir() const { return brdf::printFunction(*function_); }

} // namespace brdfc
