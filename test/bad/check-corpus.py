#!/usr/bin/env python3
"""Runs every bad input through brdf-opt and brdf-emit and checks the
contract for bad input: exit status exactly 1 (never a signal, never 0),
'FILE:LINE:COL: error:' on stderr, and no output file (an existing one is
left untouched). Then runs extreme but valid inputs (deep nesting, a
120 000-line chain, a 5 MB file, random binary) and requires each either to
compile (exit 0 and a complete output) or to stop with an error (exit 1),
within a time limit.

usage: check-corpus.py CORPUS_DIR WORK_DIR
"""
import glob, os, random, re, subprocess, sys

corpus, work = sys.argv[1], sys.argv[2]
os.makedirs(work, exist_ok=True)
failures = []
checked = 0

def run(cmd, timeout=60):
    try:
        return subprocess.run(cmd, capture_output=True, text=True, errors='replace', timeout=timeout)
    except subprocess.TimeoutExpired:
        return None

def tools():
    return [['brdf-opt', '-O2'], ['brdf-emit', '--target=glsl'], ['brdf-emit', '--target=glsl', '--stage=vertex']]

def check_bad(path):
    global checked
    name = os.path.basename(path)
    for tool in tools():
        out = os.path.join(work, name + '.out')
        with open(out, 'w') as f:
            f.write('previous contents\n')
        p = run(tool + [path, '-o', out])
        label = '%s %s' % (' '.join(tool), name)
        checked += 1
        if p is None:
            failures.append(label + ': hung')
            continue
        if p.returncode != 1:
            failures.append('%s: exit status %d, want 1' % (label, p.returncode))
        if not re.search(re.escape(name) + r':\d+:\d+: error: ', p.stderr) and not re.search(
                re.escape(name) + r': error: ', p.stderr):
            failures.append('%s: no "%s:LINE:COL: error:" in %r' % (label, name, p.stderr[:200]))
        if open(out).read() != 'previous contents\n':
            failures.append(label + ': the existing output file was changed')
        leftovers = [f for f in os.listdir(work) if '.tmp.' in f]
        if leftovers:
            failures.append(label + ': left temporary files ' + ' '.join(leftovers))

def check_extreme(name, text, binary=False):
    global checked
    path = os.path.join(work, name)
    with open(path, 'wb' if binary else 'w') as f:
        f.write(text)
    for tool in tools():
        out = os.path.join(work, name + '.out')
        if os.path.exists(out):
            os.remove(out)
        p = run(tool + [path, '-o', out], timeout=120)
        label = '%s %s' % (' '.join(tool), name)
        checked += 1
        if p is None:
            failures.append(label + ': hung for 120 s')
        elif p.returncode == 0:
            if not os.path.exists(out) or os.path.getsize(out) == 0:
                failures.append(label + ': exit 0 without output')
        elif p.returncode == 1:
            if 'error' not in p.stderr or os.path.exists(out):
                failures.append(label + ': exit 1 without an error message, or with an output file')
        else:
            failures.append('%s: exit status %d (a crash?)' % (label, p.returncode))

bad = sorted(glob.glob(os.path.join(corpus, '*.brdf')) + glob.glob(os.path.join(corpus, '*.bir')) +
             glob.glob(os.path.join(corpus, 'Inputs', '*.brdf')))
for path in bad:
    check_bad(path)

rng = random.Random(2026)
check_extreme('deep-parens.brdf', 'x = ' + '(' * 100000 + '1' + ')' * 100000 + '\n')
check_extreme('deep-unary.brdf', 'x = ' + '-' * 100000 + '1\n')
check_extreme('deep-power.brdf', 'x = ' + '2^' * 100000 + '1\n')
check_extreme('deep-calls.brdf', 'x = ' + 'sin(' * 50000 + '1' + ')' * 50000 + '\n')
lines = ['v0 = dot(N, H)'] + ['v%d = v%d * dot(N, H) + %d' % (i, i - 1, i % 7) for i in range(1, 120000)]
check_extreme('chain-120000.brdf', '\n'.join(lines) + '\n')
big = ['x0 = dot(N, I)']
size = 0
i = 1
while size < 5 * 1024 * 1024:
    line = 'x%d = max(x%d, %d.5) * 0.5 + dot(N, H) / %d' % (i, i - 1, i % 10, i % 9 + 1)
    big.append(line)
    size += len(line) + 1
    i += 1
check_extreme('five-megabytes.brdf', '\n'.join(big) + '\n')
check_extreme('long-line.brdf', 'x = 1' + ' + 1' * 500000 + '\n')
check_extreme('unclosed-parens.brdf', 'x = ' + '(' * 100000 + '\n')
check_extreme('random-binary.brdf', bytes(rng.randrange(256) for _ in range(4096)), binary=True)
check_extreme('random-ascii.brdf', ''.join(rng.choice('abcNIOH()+-*/^.,;=<>!?:[]0123456789 \n#@"')
                                           for _ in range(20000)))

for f in failures:
    print('FAIL', f)
print('%d checks, %d failed' % (checked, len(failures)))
sys.exit(1 if failures else 0)
