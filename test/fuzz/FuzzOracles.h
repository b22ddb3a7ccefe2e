// What every fuzz harness checks of a function it got past the front end
// or the .bir parser: each failure is a defect, reported by abort() so
// that libFuzzer saves the input.
#pragma once
#include "brdf/Function.h"
#include <memory>

namespace brdf::fuzz {

// Stops the run with `what` on stderr (libFuzzer records the input).
[[noreturn]] void failOracle(const char *what, const std::string &detail = "");

// The function verifies; print -> parse -> print gives the same text.
void checkVerifiesAndRoundTrips(const Function &f);

// -O2 (and each registered pass alone when `eachPass`) with the IR verified
// after every pass; then every target, kind, stage and profile emits
// without an exception, GLSL and HLSL shaders are accepted by glslang, and
// the interpreter at -O0 and at -O2 --no-guard agree at a few directions
// (docs/reliability.md gives the bound).
void checkOptimiseAndEmit(const Function &f, bool eachPass);

// checkOptimiseAndEmit without the targets: for the harnesses whose new
// surface ends in the IR (the importer, bindings), where fuzz-frontend and
// fuzz-ir already send every kind of IR through every target, and
// glslang's validation would be most of the time. Returns the -O2 IR.
std::unique_ptr<Function> checkOptimise(const Function &f, bool eachPass);

} // namespace brdf::fuzz
