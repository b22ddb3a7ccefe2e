#!/usr/bin/env python3
"""The numerics table of docs/numerics.md: per example, what brdf-check finds
unguarded (-O0), what the guard pass inserts (-O2 --remarks), the float
against double error, reciprocity, the maximum albedo and fp16's error.

usage: utils/numerics-table.py [--build DIR] [--update FILE] [EXAMPLE...]

Without --update prints the table (for the examples given, or all of them);
--update FILE replaces the text between <!-- numerics:begin --> and
<!-- numerics:end --> in FILE. The figures depend on the machine's libm and
on the albedo estimator's fixed seed, so no test compares them to the doc.
"""
import argparse, collections, glob, json, os, re, subprocess, sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..'))
BEGIN, END = '<!-- numerics:begin -->', '<!-- numerics:end -->'

def g(x):
    return '0' if x == 0 else '%.2g' % x

def check(tool, level, path, extra=()):
    r = subprocess.run([tool, level, '--json', '--samples=4096', *extra, path], capture_output=True, text=True)
    if r.returncode not in (0, 1):
        sys.exit('%s %s %s failed:\n%s' % (tool, level, path, r.stderr))
    return json.loads(r.stdout)

def guard_remarks(opt, path):
    r = subprocess.run([opt, '-O2', '--remarks', path, '-o', os.devnull], capture_output=True, text=True, check=True)
    kinds = collections.Counter()
    for line in r.stderr.splitlines():
        m = re.search(r':(\d+):\d+: remark: guard: (\w+)', line)
        if m:
            word = m.group(2)
            kinds[{'H': 'H', 'division': 'div', 'sqrt': 'sqrt', 'log': 'log', 'log2': 'log', 'inversesqrt': 'rsqrt',
                   'pow': 'pow', 'acos': 'acos', 'asin': 'asin', 'exp': 'exp', 'exp2': 'exp',
                   'normalize': 'normalize'}.get(word, word)] += 1
    return ', '.join('%s %d' % (k, n) if n > 1 else k for k, n in sorted(kinds.items())) or 'none'

def row(build, path):
    tool, opt = os.path.join(build, 'bin', 'brdf-check'), os.path.join(build, 'bin', 'brdf-opt')
    o0, o2 = check(tool, '-O0', path), check(tool, '-O2', path)
    s = o0['stress']
    bad = s['nan'] + s['positive_inf'] + s['negative_inf']
    lines = sorted({o['line'] for o in s['origins']})
    found = '%d of %d (line%s %s)' % (bad, s['evaluations'], 's' if len(lines) > 1 else '',
                                      ', '.join(map(str, lines))) if bad else 'none'
    fd = o2['precision']['float_vs_double_non_degenerate']
    whole = o2['precision']['float_vs_double']
    ph = o2['physics']
    # The largest channel of any angle's albedo (brdf-check's max albedo).
    best = max((a[c] for a in ph['albedo'] if a['samples'] > 1 for c in 'rgb'), key=lambda v: v['albedo'])
    half = o2['fp16']
    half16 = check(tool, '-O2', path, ['--precision=fp16'])['fp16']
    return '| `%s` | %s | %s | %s / %s | %s | %s ± %s%s | %s; %d → %d |' % (
        os.path.relpath(path, ROOT), found, guard_remarks(opt, path), g(fd['max_relative']), g(whole['max_relative']),
        g(ph['reciprocity_relative']), g(best['albedo']), g(best['sigma']), ' (gain)' if ph['energy_gain'] else '',
        g(half16['error']['max_relative']), half['non_finite'], half16['non_finite'])

def table(build, files):
    rows = ['| example | NaN/Inf at -O0 (where) | guards at -O2 | float vs double, max rel. (non-degenerate / all) '
            '| reciprocity, max rel. | max albedo ± σ | fp16: max rel. (non-degenerate); non-finite, float guards → fp16 guards |',
            '|---|---|---|---|---|---|---|']
    for i, f in enumerate(files):
        print('numerics-table: %d/%d %s' % (i + 1, len(files), os.path.relpath(f, ROOT)), file=sys.stderr)
        rows.append(row(build, f))
    return '\n'.join(rows)

def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--build', default=os.path.join(ROOT, 'build'))
    ap.add_argument('--update')
    ap.add_argument('examples', nargs='*')
    args = ap.parse_args()
    files = [os.path.abspath(f) for f in args.examples] or \
        sorted(glob.glob(os.path.join(ROOT, 'examples', '**', '*.brdf'), recursive=True))
    text = table(os.path.abspath(args.build), files)
    if not args.update:
        print(text)
        return 0
    doc = open(args.update).read()
    if BEGIN not in doc or END not in doc:
        print('%s has no %s ... %s markers' % (args.update, BEGIN, END), file=sys.stderr)
        return 1
    open(args.update, 'w').write(doc[:doc.index(BEGIN) + len(BEGIN)] + '\n' + text + '\n' + doc[doc.index(END):])
    print('updated ' + args.update)
    return 0

if __name__ == '__main__':
    sys.exit(main())
