// The issue bound of a compiled eval_batch loop: the fewest core cycles per
// evaluation its instructions can take on a model of the core's vector
// pipes, counted from the object code (objdump's disassembly), not from the
// IR. brdf-bench reports it beside the measured cycles.
//
// The model (measured on the development machine, an AMD Zen 5 core, by
// independent chains of each instruction; docs/tools/brdf-bench.md):
// multiplies and FMAs issue 2 a cycle, adds, subtractions, minima and
// maxima 2 a cycle on other pipes, and every vector instruction but a plain
// load or store takes one of 4 pipes; a 512-bit vdivps occupies the divider
// 2.5 cycles, vsqrtps 4.5, vdivpd 4.0, vsqrtpd 7.5, a 256-bit one half of
// that and a 128-bit or scalar one a quarter. The bound of a loop is the
// largest of (multiplies / 2, adds / 2, divider cycles, vector
// instructions / 4); it ignores latency, so a loop bound by its dependency
// chains runs slower than its bound.
#pragma once
#include <cstddef>
#include <optional>
#include <string>

namespace brdf {

struct LoopIssueCount {
  std::size_t instructions = 0; // all of the loop's instructions
  std::size_t vector = 0;       // on the vector pipes (not a plain load or store)
  std::size_t multiplies = 0;   // vmul*, vfmadd* and the other FMAs
  std::size_t adds = 0;         // vadd*, vsub*, vmin*, vmax*
  double dividerCycles = 0;     // vdiv*, vsqrt* by their widths
  // Jumps inside the loop besides the one that closes it (pow's
  // whole-exponent branch and its squaring loop): then the count holds code
  // an iteration may skip or repeat, and cycles() is no bound.
  std::size_t jumpsInside = 0;
  // Cycles per iteration of the loop at the model's limits (a bound for a
  // straight-line loop: jumpsInside == 0).
  double cycles() const;
};

// The largest loop (the longest range closed by a backward jump that holds
// no return) of the first function in `disassembly` (objdump -d -C output)
// whose name contains `function`; nullopt when there is none. Code the
// compiler placed outside that range (a branch's cold side) is not counted.
std::optional<LoopIssueCount> largestLoopIssueCount(const std::string &disassembly, const std::string &function);

} // namespace brdf
