#!/usr/bin/env python3
"""Instruction counts of every example at -O0 and -O2, as a Markdown table.

usage: utils/instruction-counts.py [--build DIR] [--update FILE | --check FILE]

Without options prints the table. --update FILE replaces the text between
the markers <!-- instruction-counts:begin --> and <!-- instruction-counts:end -->
in FILE (docs/passes.md); --check FILE exits 1 when that text is stale.
"""
import argparse, glob, os, re, subprocess, sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..'))
BEGIN, END = '<!-- instruction-counts:begin -->', '<!-- instruction-counts:end -->'

def count(opt, level, path):
    out = subprocess.run([opt, level, path], capture_output=True, text=True, check=True).stdout
    lines = out.splitlines()
    instructions = sum(1 for l in lines if re.match(r'\s+%', l))
    dots = sum(1 for l in lines if re.search(r'= dot ', l))
    pows = sum(1 for l in lines if re.search(r'= pow ', l))
    return instructions, dots, pows

def table(build):
    opt = os.path.join(build, 'bin', 'brdf-opt')
    files = sorted(glob.glob(os.path.join(ROOT, 'examples', '**', '*.brdf'), recursive=True))
    rows = ['| example | -O0 | -O2 | dot -O0 → -O2 | pow -O0 → -O2 |', '|---|---:|---:|---|---|']
    for f in files:
        a, b = count(opt, '-O0', f), count(opt, '-O2', f)
        rows.append('| `%s` | %d | %d | %d → %d | %d → %d |' % (os.path.relpath(f, ROOT), a[0], b[0], a[1], b[1], a[2], b[2]))
    return '\n'.join(rows)

def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--build', default=os.path.join(ROOT, 'build'))
    ap.add_argument('--update')
    ap.add_argument('--check')
    args = ap.parse_args()
    text = table(os.path.abspath(args.build))
    target = args.update or args.check
    if not target:
        print(text)
        return 0
    doc = open(target).read()
    if BEGIN not in doc or END not in doc:
        print('%s has no %s ... %s markers' % (target, BEGIN, END), file=sys.stderr)
        return 1
    new = doc[:doc.index(BEGIN) + len(BEGIN)] + '\n' + text + '\n' + doc[doc.index(END):]
    if args.check:
        if new != doc:
            print('%s: the instruction-count table is stale; run utils/instruction-counts.py --update %s'
                  % (target, target), file=sys.stderr)
            return 1
        print('up to date')
        return 0
    open(target, 'w').write(new)
    print('updated ' + target)
    return 0

if __name__ == '__main__':
    sys.exit(main())
