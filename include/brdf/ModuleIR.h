// The IR inside a brdfc::Module, for the project's own tools that are
// built on the public API and also draw or render the IR (the studio).
// Internal, like every header of include/brdf/: not installed, so the
// public Module stays opaque to users.
#pragma once
#include "brdf/Function.h"
#include "brdfc/Module.h"

namespace brdf {

Function &moduleFunction(brdfc::Module &module);
const Function &moduleFunction(const brdfc::Module &module);

} // namespace brdf
