#!/usr/bin/env python3
"""Times text emission alone: the same generated formula as
bench/gpu-and-compile.py's scaling table (a chain of terms, about N IR
nodes at -O0), compiled and optimised once through the Python module, then
each target's emit() timed, best of R runs. Compilation, the passes and
process start-up are outside the timing.

usage: bench/emit-time.py BUILD_DIR [NODES] [REPEATS]
"""
import os, sys, time

build = sys.argv[1]
nodes = int(sys.argv[2]) if len(sys.argv) > 2 else 100000
repeats = int(sys.argv[3]) if len(sys.argv) > 3 else 5
sys.path.insert(0, os.path.join(build, 'python'))
import brdfc

lines = ['param k = 0.5 in [0, 1]', 't0 = N.I']
for i in range(1, nodes // 8):
    lines.append('t%d = t%d * 0.999 + sqrt(abs(N.H * k + %g)) * O.H' % (i, i - 1, i * 1e-4))
lines.append('t%d' % (nodes // 8 - 1))
compiler = brdfc.Compiler()
m = compiler.compile('\n'.join(lines) + '\n', 'big.brdf')
at_o0 = m.instruction_count
compiler.optimize(m, '-O2')
print('| target | IR instructions (-O0 / -O2) | emit, best of %d | output |' % repeats)
print('|---|---:|---:|---:|')
for target in ('glsl', 'hlsl', 'cpp', 'wgsl'):
    best = float('inf')
    for _ in range(repeats):
        start = time.perf_counter()
        text = compiler.emit(m, target)
        best = min(best, time.perf_counter() - start)
    print('| %s | %d / %d | %.1f ms | %.1f MB |' % (target, at_o0, m.instruction_count, best * 1e3, len(text) / 1e6))
