#!/usr/bin/env python3
"""The sampling table of docs/sampling.md, from one run of brdf-check
--sampling over every example and every BRDF of test/Sampling/Inputs.

usage: bench/sampling-table.py [--build DIR] [--samples N] [--check | --write]

Per BRDF: the strategy, the smallest chi-square p-value of its 9 tests (3
parameter sets x 3 outgoing angles), the worst gap between pdf's integral
and the share of samples above the surface (in standard errors), and the
variance ratios (cosine sampling over the sampler; > 1: the sampler is
better) for the whole BRDF and for each recognised lobe on its summands
alone, as min-max over the 9 tests. The p-values are judged at 0.01 over
every test of the table (Sidak).

Without --check or --write it prints the table. --write puts it into
docs/sampling.md between the sampling-table markers; --check exits 1 when
the document's table differs from a fresh run (the checks are seeded, so a
run gives the same numbers on every machine with the same libm).
"""
import argparse, glob, json, os, subprocess, sys
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..'))
DOC = os.path.join(ROOT, 'docs', 'sampling.md')
BEGIN = '<!-- sampling-table: written by bench/sampling-table.py; do not edit by hand -->'
END = '<!-- end sampling-table -->'


def corpus():
    files = sorted(glob.glob(os.path.join(ROOT, 'examples', '*.brdf')))
    held_out = sorted(glob.glob(os.path.join(ROOT, 'test', 'Sampling', 'Inputs', '*.brdf')))
    return [(f, 'example') for f in files] + [(f, 'not in examples/') for f in held_out]


def check(build, path, samples):
    out = subprocess.run([os.path.join(build, 'bin', 'brdf-check'), '--sampling', '--json',
                          f'--sampling-samples={samples}', path], capture_output=True, text=True)
    if out.returncode not in (0, 1) or not out.stdout.strip():
        sys.exit(f'{path}: brdf-check --sampling failed:\n{out.stderr}')
    return json.loads(out.stdout)


def span(values, digits=3):
    if not values:
        return '-'
    lo, hi = min(values), max(values)
    fmt = lambda v: f'{v:.{digits}g}'
    return fmt(lo) if fmt(lo) == fmt(hi) else f'{fmt(lo)}–{fmt(hi)}'


def table(build, samples):
    files = corpus()
    with ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        reports = list(pool.map(lambda f: check(build, f[0], samples), files))
    tests = sum(len(r['checks']) for r in reports)
    level = 1 - (1 - 0.01) ** (1 / tests)
    lines = [f'{len(files)} BRDFs, {tests} tests of {samples} directions each; chi-square judged at '
             f'{level:.3g} per test (0.01 over all of them, Šidák).', '',
             '| BRDF | | strategy | smallest p | worst \\|integral − above\\| / σ | variance ratio, whole BRDF | '
             'variance ratio, each lobe alone |',
             '|---|---|---|---|---|---|---|']
    failed = 0
    for (path, kind), r in zip(files, reports):
        checks = r['checks']
        p_min = min(c['p'] for c in checks)
        gaps = [abs(c['pdf_integral'] - c['above_fraction']) / max(c['above_sigma'], 1e-300) for c in checks]
        whole = [c['variance_cosine'] / c['variance_sampler'] if c['variance_sampler'] > 0 else 1.0 for c in checks]
        lobes = {}
        for c in checks:
            for lobe in c['lobes_alone']:
                lobes.setdefault(lobe['lobe'], []).append(lobe['variance_ratio'])
        lobe_text = ', '.join(f'{name} {span(values)}' for name, values in lobes.items()) or '-'
        verdict = '' if p_min >= level else ' (fails)'
        failed += p_min < level
        lines.append(f'| `{os.path.basename(path)}` | {kind} | {r["strategy"]} | {p_min:.3g}{verdict} | '
                     f'{max(gaps):.2f} | {span(whole)} | {lobe_text} |')
    lines.append('')
    lines.append(f'{failed} of {len(files)} BRDFs fail the chi-square test at that level.')
    return '\n'.join(lines) + '\n'


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--build', default=os.path.join(ROOT, 'build'))
    parser.add_argument('--samples', type=int, default=200000)
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument('--check', action='store_true')
    mode.add_argument('--write', action='store_true')
    args = parser.parse_args()
    text = table(args.build, args.samples)
    if not args.check and not args.write:
        sys.stdout.write(text)
        return
    doc = open(DOC).read()
    begin, end = doc.index(BEGIN) + len(BEGIN), doc.index(END)
    if args.write:
        open(DOC, 'w').write(doc[:begin] + '\n' + text + doc[end:])
        return
    if doc[begin:end].strip() != text.strip():
        sys.exit('docs/sampling.md: the sampling table differs from a fresh run: run bench/sampling-table.py --write')
    print('docs/sampling.md: the sampling table is what brdf-check --sampling gives')


if __name__ == '__main__':
    main()
