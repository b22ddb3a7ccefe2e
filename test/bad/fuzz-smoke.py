#!/usr/bin/env python3
"""A deterministic smoke fuzz of the tools: random token soups as .brdf
sources and random mutations of a valid .bir, through brdf-opt and
brdf-emit. Every run must exit 0 with output or 1 with an error, within
10 s. (Longer runs: raise COUNT.)

usage: fuzz-smoke.py SEED COUNT WORK_DIR
"""
import os, random, subprocess, sys

seed, count, work = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
os.makedirs(work, exist_ok=True)
rng = random.Random(seed)
tokens = ['N', 'I', 'O', 'H', 'R', 'T', 'B', 'n', 'x', 'y', 'ks', 'c', 'pi', 'true', 'param', 'color', 'bool', 'in',
          '@name', '@cosine', '"s"', '(', ')', '[', ']', ',', '=', '+', '-', '*', '/', '^', '.', '<', '<=', '==',
          '!=', '&&', '||', '!', '?', ':', ';', '\n', '\\\n', '1', '0', '2.5', '.5', '1e3', '1e999', 'dot', 'pow',
          'fresnel', 'rgb', 'mix', 'clamp', 'G1', 'G1(x)', 'normalize', 'luminance', '#c\n', '$']
base = ('brdf "x" source "x.brdf" {\n  param @k: float = 0.5 in [0, 1]\n  %N = input vec3 N\n  %I = input vec3 I\n'
        '  %0 = dot float %N, %I  !1:5\n  %k = param float @k\n  %1 = mul float %0, %k\n  %2 = splat vec3 %1\n'
        '  ret %2  !1:1\n}\n')
failures = 0
runs = 0
for i in range(count):
    if i % 2 == 0:
        text, name = ' '.join(rng.choice(tokens) for _ in range(rng.randint(1, 40))), 'case.brdf'
    else:
        s = list(base)
        for _ in range(rng.randint(1, 6)):
            k = rng.randrange(len(s))
            op = rng.randrange(3)
            if op == 0:
                del s[k]
            elif op == 1:
                s.insert(k, rng.choice('%@!:,()[]{}0123456789.-e vec3floatdotsplat\n"'))
            else:
                s[k] = rng.choice('%@!:,()[]{}0123456789.-e \n"x')
        text, name = ''.join(s), 'case.bir'
    path = os.path.join(work, name)
    open(path, 'w').write(text)
    for tool in (['brdf-opt', '-O2', '--verify-each'], ['brdf-emit', '--target=glsl'], ['brdf-emit', '--target=cpp']):
        runs += 1
        try:
            p = subprocess.run(tool + [path], capture_output=True, text=True, timeout=10)
        except subprocess.TimeoutExpired:
            print('FAIL hang: %s on %r' % (tool[0], text))
            failures += 1
            continue
        ok = (p.returncode == 0 and p.stdout) or (p.returncode == 1 and 'error' in p.stderr)
        if not ok:
            print('FAIL exit %d: %s on %r' % (p.returncode, ' '.join(tool), text))
            failures += 1
print('%d runs, %d failed' % (runs, failures))
sys.exit(1 if failures else 0)
