#!/usr/bin/env python3
"""The instruction-count table of docs/derivatives.md: for every example and
every BRDF of test/Derivative/Inputs, the instructions of the -O2 program
alone and with its gradient (brdf-opt -O2 --gradient: every float and
colour parameter), and the partials' count.

usage: bench/derivative-table.py [--build DIR] [--check | --write]

Without --check or --write it prints the table. --write puts it into
docs/derivatives.md between the derivative-table markers; --check exits 1
when the document's table differs from a fresh run.
"""
import argparse, glob, os, subprocess, sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..'))
DOC = os.path.join(ROOT, 'docs', 'derivatives.md')
BEGIN = '<!-- derivative-table: written by bench/derivative-table.py; do not edit by hand -->'
END = '<!-- end derivative-table -->'


def instructions(build, path, gradient):
    args = [os.path.join(build, 'bin', 'brdf-opt'), '-O2', path] + (['--gradient'] if gradient else [])
    out = subprocess.run(args, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f'{path}: brdf-opt failed:\n{out.stderr}')
    lines = out.stdout.splitlines()
    return sum(1 for l in lines if l.startswith('  %')), sum(1 for l in lines if l.startswith('  partial '))


def table(build):
    files = [(f, 'example') for f in sorted(glob.glob(os.path.join(ROOT, 'examples', '*.brdf')))]
    files += [(f, 'not in examples/') for f in sorted(glob.glob(os.path.join(ROOT, 'test', 'Derivative', 'Inputs', '*.brdf')))]
    lines = ['| BRDF | | partials | value | value + gradient | ratio |', '|---|---|---:|---:|---:|---:|']
    for path, kind in files:
        value, _ = instructions(build, path, False)
        both, partials = instructions(build, path, True)
        name = os.path.relpath(path, ROOT)
        lines.append(f'| `{name}` | {kind} | {partials} | {value} | {both} | {both / value:.2f} |')
    return '\n'.join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--build', default=os.path.join(ROOT, 'build'))
    group = ap.add_mutually_exclusive_group()
    group.add_argument('--check', action='store_true')
    group.add_argument('--write', action='store_true')
    args = ap.parse_args()
    fresh = table(args.build)
    if not (args.check or args.write):
        print(fresh)
        return
    doc = open(DOC).read()
    start, end = doc.index(BEGIN) + len(BEGIN), doc.index(END)
    if args.check:
        if doc[start:end].strip() != fresh.strip():
            sys.exit('docs/derivatives.md: the instruction-count table differs from a fresh run; '
                     'bench/derivative-table.py --write updates it')
        print('derivative-table: docs/derivatives.md agrees')
        return
    open(DOC, 'w').write(doc[:start] + '\n' + fresh + '\n' + doc[end:])


if __name__ == '__main__':
    main()
