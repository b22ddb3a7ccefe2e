// The C++ header's spelling of the call-like operations (CppOperations.def),
// for the printer and for the test that every opcode has one.
#pragma once
#include "OperationTable.h"

namespace brdf {

const OperationTable &cppOperations();

} // namespace brdf
