#!/bin/sh
# One fresh run of every figure issue #14's summary in docs/performance.md
# stands on, into OUT (default docs/performance/run):
#   OUT/g++/, OUT/clang++/   brdf-bench --out-dir (bench.md, .csv, .json,
#                            pareto.svg, pareto.png) of every example,
#                            generated and hand-written, scalar and SIMD
#   OUT/gpu-and-compile.md   SPIR-V counts, compile time against glslang,
#                            scaling to 10^6 IR nodes
#   OUT/machine.txt          the CPU, the compilers and the commit
# then utils/performance-summary.py OUT prints the targets table.
# Run it on a quiet machine: under 4 minutes on two cores. BUILD (default
# build) is a configured and built tree.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/docs/performance/run}
build=${BUILD:-$root/build}
mkdir -p "$out"
cd "$root"
{
  echo "$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1), $(nproc) cores"
  echo "$(g++ --version | head -1), $(clang++ --version | head -1)"
  echo "commit $(git rev-parse --short HEAD)$(git diff --quiet HEAD -- lib include targets tools || echo ' with local changes'), $(date -u +%Y-%m-%d)"
} > "$out/machine.txt"
variants=O0,O2,E1e-2,E1e-3,E1e-4,baseline,simd
"$build/bin/brdf-bench" --variants=$variants --flags="-O3 -march=native" --out-dir="$out/g++" examples
"$build/bin/brdf-bench" --cxx=clang++ --variants=$variants --flags="-O3 -march=native" --out-dir="$out/clang++" examples
python3 bench/gpu-and-compile.py --build "$build" > "$out/gpu-and-compile.md.tmp"
mv "$out/gpu-and-compile.md.tmp" "$out/gpu-and-compile.md"
python3 utils/performance-summary.py "$out"
