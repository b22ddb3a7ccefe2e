#!/usr/bin/env python3
"""The summary of docs/performance.md from one fresh run (bench/fresh-run.sh):
issue #14's targets with the figure each reached and whether it is met, and
the per-BRDF table of both compilers, then the run's SPIR-V, compile-time
and scaling tables.

usage: utils/performance-summary.py RUN_DIR [--update FILE]

RUN_DIR holds what bench/fresh-run.sh writes: g++/bench.json and
clang++/bench.json (brdf-bench --out-dir), gpu-and-compile.md
(bench/gpu-and-compile.py) and machine.txt. Without --update prints the
Markdown; --update FILE replaces the text between <!-- performance:begin -->
and <!-- performance:end --> in FILE. The verdicts are computed here from the
figures, never written by hand, so the summary cannot claim more than the
run measured.
"""
import argparse, json, math, os, re, sys

BEGIN, END = '<!-- performance:begin -->', '<!-- performance:end -->'
COMPILERS = ('g++', 'clang++')
FLAGS = '-O3 -march=native'

# Issue #14's targets.
GGX_OVER_HAND_SIMD = 1.25
ANY_OVER_HAND_SIMD = 1.5
BATCH_SPEED_UP = 8.0
FLOAT_OVER_HAND = 1.0
COMPILE_SHARE_OF_GLSLANG = 0.05
SCALING_EXPONENT = 1.05


def load_bench(path):
    """{(brdf, variant, kind): ns} at FLAGS."""
    rows = json.load(open(path))
    return {(r['brdf'], r['variant'], r['kind']): r['ns_per_eval'] for r in rows if r['flags'] == FLAGS}


def geometric_mean(values):
    return math.exp(sum(math.log(v) for v in values) / len(values)) if values else float('nan')


def verdict(ok):
    return '**met**' if ok else '**not met**'


def x(v):
    return '%.2fx' % v


def ns(v):
    return '%.3g' % v


def parse_gpu(text):
    """SPIR-V rows {example: (o0, o2, hand or None)}, the worst compile share
    and the scaling rows [(nodes, ms)] of gpu-and-compile.py's Markdown."""
    spirv, compile_rows, scaling, section = {}, [], [], None
    for line in text.splitlines():
        if line.startswith('## '):
            section = line
            continue
        cells = [c.strip() for c in line.strip().strip('|').split('|')] if line.startswith('|') else None
        if not cells or cells[0].startswith('---') or cells[0] in ('example', 'IR nodes (-O0)'):
            continue
        if 'SPIR-V' in section:
            hand = None if cells[3] == '-' else int(cells[3])
            spirv[cells[0].strip('`')] = (int(cells[1]), int(cells[2]), hand)
        elif 'Compile time' in section:
            compile_rows.append((cells[0].strip('`'), float(cells[4].rstrip('%')) / 100))
        elif 'Scaling' in section:
            scaling.append((int(cells[0]), float(cells[1].split()[0])))
    return spirv, compile_rows, scaling


def summarise(run_dir):
    bench = {c: load_bench(os.path.join(run_dir, c, 'bench.json')) for c in COMPILERS}
    spirv, compile_rows, scaling = parse_gpu(open(os.path.join(run_dir, 'gpu-and-compile.md')).read())
    machine = open(os.path.join(run_dir, 'machine.txt')).read().strip()
    brdfs = sorted({k[0] for b in bench.values() for k in b})
    out = ['From one run of `bench/fresh-run.sh` (%s). The verdicts below are computed from' % machine.replace('\n', '; '),
           'the figures by `utils/performance-summary.py`; "batch" is `eval_batch`, "float"',
           '`eval<float>` called once per evaluation, both at `%s`.' % FLAGS, '',
           '| target | reached |', '|---|---|']

    def per_compiler(cell):
        return '| ' + '; '.join('%s: %s' % (c, cell(bench[c])) for c in COMPILERS) + ' |'

    def simd_ratio(b, brdf):
        return b[(brdf, 'O2', 'batch')] / b[(brdf, 'simd', 'batch')]

    def ggx_cell(b):
        r = simd_ratio(b, 'ggx')
        return '%s, %s' % (x(r), verdict(r <= GGX_OVER_HAND_SIMD))

    def simd_cell(b):
        kernels = [k[0] for k in b if k[1:] == ('simd', 'batch')]
        ratios = sorted(((simd_ratio(b, k), k) for k in kernels), reverse=True)
        worst = ', '.join('%s %s' % (k, x(r)) for r, k in ratios)
        return '%s (%s)' % (verdict(all(r <= ANY_OVER_HAND_SIMD for r, _ in ratios)), worst)

    def speed_up_cell(b):
        ups = {k: b[(k, 'O2', 'float')] / b[(k, 'O2', 'batch')] for k in brdfs if (k, 'O2', 'batch') in b}
        misses = sorted((v, k) for k, v in ups.items() if v < BATCH_SPEED_UP)
        text = '%d of %d' % (len(ups) - len(misses), len(ups))
        if misses:
            text += '; below: ' + ', '.join('%s %s' % (k, x(v)) for v, k in misses)
        return '%s: %s' % (text, verdict(not misses))

    def float_cell(b):
        pairs = [(k, b[(k, 'O2', 'float')] / b[(k, 'baseline', 'float')]) for k in brdfs if (k, 'baseline', 'float') in b]
        mean = geometric_mean([r for _, r in pairs])
        return '%s over %d (%s): %s' % (x(mean), len(pairs), ', '.join('%s %.2f' % p for p in pairs),
                                        verdict(mean <= FLOAT_OVER_HAND))

    out.append('| GGX `eval_batch` <= %gx the hand AVX-512 kernel ' % GGX_OVER_HAND_SIMD + per_compiler(ggx_cell))
    out.append('| every BRDF with a hand kernel <= %gx it ' % ANY_OVER_HAND_SIMD + per_compiler(simd_cell))
    out.append('| `eval_batch` >= %gx `eval<float>`, every BRDF ' % BATCH_SPEED_UP + per_compiler(speed_up_cell))
    out.append('| `eval<float>` <= %gx the hand scalar baseline (geometric mean) ' % FLOAT_OVER_HAND +
               per_compiler(float_cell))
    worst = max(compile_rows, key=lambda r: r[1])
    out.append('| compile time, one process, <= %d%% of glslang on the same shader | %.1f%% at worst (%s): %s |' % (
        COMPILE_SHARE_OF_GLSLANG * 100, worst[1] * 100, worst[0], verdict(worst[1] <= COMPILE_SHARE_OF_GLSLANG)))
    # The target's range, 10^4 to 10^6 nodes: the first row from 10^4 on to the last.
    low = next(r for r in scaling if r[0] >= 10000)
    high = scaling[-1]
    exponent = math.log(high[1] / low[1]) / math.log(high[0] / low[0])
    out.append('| growth exponent <= %.2f from 10^4 to 10^6 nodes | %.2f (%d nodes %.0f ms, %d nodes %.0f ms): %s |' % (
        SCALING_EXPONENT, exponent, low[0], low[1], high[0], high[1], verdict(exponent <= SCALING_EXPONENT)))
    with_hand = [(e, v) for e, v in sorted(spirv.items()) if v[2] is not None]
    over = [(e, v) for e, v in with_hand if v[1] > v[2]]
    listing = ', '.join('%s %d against %d' % (os.path.splitext(os.path.basename(e))[0], v[1], v[2]) for e, v in with_hand)
    out.append('| SPIR-V after `spirv-opt -O` <= the hand-written GLSL | %d of %d (%s): %s |' % (
        len(with_hand) - len(over), len(with_hand), listing, verdict(not over)))
    out += ['', '| BRDF | ' + ' | '.join('%s float ns | %s batch ns | %s speed-up | %s / hand scalar | %s / hand SIMD' %
                                         ((c,) * 5) for c in COMPILERS) + ' |',
            '|---|' + '---:|' * 10]
    for k in brdfs:
        cells = []
        for c in COMPILERS:
            b = bench[c]
            f, batch = b.get((k, 'O2', 'float')), b.get((k, 'O2', 'batch'))
            hand, simd = b.get((k, 'baseline', 'float')), b.get((k, 'simd', 'batch'))
            cells += [ns(f), ns(batch), x(f / batch), x(f / hand) if hand else '-', x(batch / simd) if simd else '-']
        out.append('| %s | %s |' % (k, ' | '.join(cells)))
    # The GPU-side and compile-speed tables as the run wrote them, one
    # heading level down.
    gpu = open(os.path.join(run_dir, 'gpu-and-compile.md')).read()
    out += ['', re.sub(r'^## ', '### ', gpu, flags=re.M).strip()]
    return '\n'.join(out) + '\n'


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('run_dir')
    ap.add_argument('--update')
    args = ap.parse_args()
    text = summarise(args.run_dir)
    if not args.update:
        sys.stdout.write(text)
        return 0
    doc = open(args.update, encoding='utf-8').read()
    if BEGIN not in doc or END not in doc:
        sys.exit('%s has no %s ... %s block' % (args.update, BEGIN, END))
    head, rest = doc.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    open(args.update, 'w', encoding='utf-8').write(head + BEGIN + '\n' + text + END + tail)
    return 0


if __name__ == '__main__':
    sys.exit(main())
