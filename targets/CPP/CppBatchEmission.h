// The entry points of a generated C++ header: the shading body once, as
// detail::shade<Real>, instantiated by eval<Real> for one direction pair
// and by eval_batch / eval_batch_soa for BRDF_DETAIL_LANES pairs at a time
// (CppBatchRuntime.inc holds the lane types and their math).
#pragma once
#include "brdf/Function.h"
#include <string>
#include <vector>

namespace brdf {

// The lane selection and the intrinsic headers, for the header's #includes.
const char *cppBatchIncludes();
// The scalar Vec3 and functions (CppPrelude.inc).
const char *cppPrelude();
// The lane types, their math and the batch drivers (CppBatchRuntime.inc).
const char *cppBatchRuntime();
// The sampling routines (CppSampling.inc).
const char *cppSampling();
// The installed <brdfc/runtime/cpp.h>'s BRDFC_CPP_RUNTIME_VERSION, as C++
// text ("0x1234abcdu"): a header that includes it checks it.
const char *cppRuntimeVersion();
// detail::shade, eval, eval_batch and eval_batch_soa around `body` (the
// emitter's statements of f, indented four spaces), which refers to the
// builtins `printed` holds (indexed by Builtin).
std::string cppEntryPoints(const std::string &body, const std::vector<bool> &printed);
// `template <class Real> Vec3<Real> name(I, O, p)` around `body`, with the
// builtins `printed` holds defined in the local frame: detail::shade, and
// the sampler's per-lobe functions.
std::string cppDirectionFunction(const std::string &name, const std::string &body, const std::vector<bool> &printed,
                                 const std::string &extraParameters = "");

} // namespace brdf
