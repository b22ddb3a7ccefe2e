#!/usr/bin/env python3
"""Writes COUNT random *valid* .brdf programs (typed expressions over the
builtins, declared parameters of every kind, user functions, @name and
@cosine), so that a fuzzer starts past the parser and the type checker.

usage: generate-programs.py SEED COUNT OUT_DIR
"""
import os, random, sys

seed, count, out = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
rng = random.Random(seed)
os.makedirs(out, exist_ok=True)
VECTORS = ['N', 'I', 'O', 'H', 'R', 'T', 'B']

def number():
    return rng.choice(['0.5', '1', '2', '0.04', '3.14159', 'pi', '1e-3', '10', '0.25'])

def scalar(depth, names):
    if depth <= 0 or rng.random() < 0.25:
        return rng.choice([number(), 'dot(%s, %s)' % (rng.choice(VECTORS), rng.choice(VECTORS))] + names)
    d = depth - 1
    choice = rng.randrange(10)
    if choice == 0:
        return '(%s %s %s)' % (scalar(d, names), rng.choice('+-*/'), scalar(d, names))
    if choice == 1:
        return '%s(%s)' % (rng.choice(['sqrt', 'exp', 'abs', 'sin', 'cos', 'log', 'saturate']), scalar(d, names))
    if choice == 2:
        return 'pow(%s, %s)' % (scalar(d, names), scalar(d, names))
    if choice == 3:
        return 'max(%s, %s)' % (scalar(d, names), scalar(d, names))
    if choice == 4:
        return 'mix(%s, %s, %s)' % (scalar(d, names), scalar(d, names), scalar(d, names))
    if choice == 5:
        return 'dot(%s, %s)' % (vector(d, names), vector(d, names))
    if choice == 6:
        return 'length(%s)' % vector(d, names)
    if choice == 7:
        return '%s[%d]' % (vector(d, names), rng.randrange(3))
    if choice == 8:
        return '-%s' % scalar(d, names)
    return '%s^%s' % (scalar(d, names), rng.choice(['2', '5', '0.5', number()]))

def vector(depth, names):
    if depth <= 0 or rng.random() < 0.3:
        return rng.choice(VECTORS)
    d = depth - 1
    choice = rng.randrange(5)
    if choice == 0:
        return 'normalize(%s + %s)' % (vector(d, names), vector(d, names))
    if choice == 1:
        return '(%s * %s)' % (scalar(d, names), vector(d, names))
    if choice == 2:
        return 'rgb(%s, %s, %s)' % (scalar(d, names), scalar(d, names), scalar(d, names))
    if choice == 3:
        return 'cross(%s, %s)' % (vector(d, names), vector(d, names))
    return 'reflect(%s, %s)' % (vector(d, names), vector(d, names))

for k in range(count):
    lines, names = [], []
    if rng.random() < 0.5:
        lines.append('@name "generated %d"' % k)
    if rng.random() < 0.2:
        lines.append('@cosine')
    for p in range(rng.randrange(4)):
        name = 'p%d' % p
        kind = rng.randrange(3)
        if kind == 0:
            lines.append('param %s = 0.5 in [0, 1]' % name)
            names.append(name)
        elif kind == 1:
            lines.append('param %s: bool = true' % name)
            names.append(name)
        else:
            lines.append('param %s: color = rgb(0.8, 0.5, 0.2)' % name)
    if rng.random() < 0.4:
        lines.append('F(x, y) = %s' % scalar(2, ['x', 'y']))
        names.append('F(%s, %s)' % (number(), scalar(1, [])))
    for v in range(rng.randrange(3)):
        lines.append('v%d = %s' % (v, scalar(3, names)))
        names.append('v%d' % v)
    lines.append(scalar(4, names) if rng.random() < 0.6 else vector(3, names))
    with open(os.path.join(out, 'generated-%04d.brdf' % k), 'w') as f:
        f.write('\n'.join(lines) + '\n')
