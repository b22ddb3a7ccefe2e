#!/usr/bin/env python3
"""Writes the inputs of test/bad/limits.test into DIR: each just past one
of the limits of docs/reliability.md."""
import os, sys

d = sys.argv[1]
def write(name, text):
    with open(os.path.join(d, name), 'w') as f:
        f.write(text)

write('big.brdf', ('# ' + 'x' * 1000 + '\n') * (70 * 1024) + '1\n')  # 70 MiB of short lines
write('line.brdf', '1\n# ' + 'x' * (1 << 20) + '\n')                # one line of 1 MiB + 2
write('params.brdf', ''.join('param p%d = 1\n' % i for i in range(65537)) + 'p0\n')
write('params.bir', 'brdf "p" {\n' + ''.join('  param @p%d: float = 1\n' % i for i in range(65537)) +
      '  %x = param float @p0\n  ret %x\n}\n')
write('ir.bir', 'brdf "x" {\n  %N = input vec3 N\n  %I = input vec3 I\n  %d = dot float %N, %I\n' +
      ''.join('  %%a%d = mul float %%d, %%d\n' % i for i in range(999998)) + '  ret %a0\n}\n')
# User functions that call each other 299 deep: past the 256 nesting limit.
write('nesting.brdf', 'F0(x) = x * 0.5\n' + ''.join('F%d(x) = F%d(x)\n' % (i, i - 1) for i in range(1, 300)) +
      'F299(N.I)\n')
