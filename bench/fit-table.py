#!/usr/bin/env python3
"""The accuracy and timing table of docs/fitting.md, from one run: for each
model, a synthetic MERL table at known parameters (utils/write-merl.py),
clean and with 1% noise and 5% of the cells invalid, fitted on the whole
table with brdf-fit (4 starts, both cores; l2 loss, and log for the noisy
tables); the worst relative error of the
recovered parameters, the residual, the time and the evaluations per
second.

usage: bench/fit-table.py [--build DIR] [--subsample N] [--write]

--write puts the table into docs/fitting.md between the fit-table markers
(timings vary from run to run and machine to machine, so no test compares
them; the machine and date are written with them).
"""
import argparse, datetime, json, os, platform, subprocess, sys, tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..'))
DOC = os.path.join(ROOT, 'docs', 'fitting.md')
BEGIN = '<!-- fit-table: written by bench/fit-table.py; do not edit by hand -->'
END = '<!-- end fit-table -->'

# model, truth (as --param), parameters fitted (None: all)
CASES = [
    ('examples/ggx.brdf', {'alpha': '0.2', 'f0': '0.6', 'kd': '0.1,0.2,0.3'}, None),
    ('examples/ward-isotropic.brdf', {'alpha': '0.15', 'rho_s': '0.12', 'rho_d': '0.3,0.2,0.1'}, None),
    ('examples/cook-torrance.brdf', {'m': '0.25', 'ks': '0.6', 'f0': '0.3', 'kd': '0.2,0.3,0.4'}, None),
    ('examples/blinn-phong-normalized.brdf', {'shininess': '120', 'ks': '0.4', 'kd': '0.3,0.2,0.1'}, None),
    ('test/Sampling/Inputs/beckmann-spizzichino.brdf', {'m': '0.3', 'rs': '0.5', 'rd': '0.3'}, None),
]


def worst_error(fit, truth):
    worst, where = 0.0, ''
    for name, value in truth.items():
        t = [float(v) for v in value.split(',')]
        g = fit['bind'][name]
        g = g if isinstance(g, list) else [g]
        for a, b in zip(t, g):
            e = abs(a - b) / max(abs(a), 0.05)
            if e >= worst:
                worst, where = e, name
    return worst, where


def run_case(build, tmp, model, truth, params, noisy, subsample):
    """The table's rows: the l2 fit, and for noisy data the log fit too."""
    table = os.path.join(tmp, 'table.binary')
    cmd = [sys.executable, os.path.join(ROOT, 'utils', 'write-merl.py'), '--brdf-eval',
           os.path.join(build, 'bin', 'brdf-eval'), os.path.join(ROOT, model), table]
    cmd += [f'--param={k}={v}' for k, v in truth.items()]
    if noisy:
        cmd += ['--noise', '0.01', '--invalid', '0.05', '--seed', '7']
    subprocess.run(cmd, check=True, capture_output=True)
    rows = []
    for loss in ('l2', 'log') if noisy else ('l2',):
        out = os.path.join(tmp, 'fit.json')
        fit_cmd = [os.path.join(build, 'bin', 'brdf-fit'), '-q', os.path.join(ROOT, model), table, '-o', out,
                   '--subsample', str(subsample), f'--loss={loss}']
        if params:
            fit_cmd += ['--params', ','.join(params)]
        subprocess.run(fit_cmd, check=True, capture_output=True)
        fit = json.load(open(out))
        error, where = worst_error(fit, truth)
        best = fit['starts'][fit['best_start'] - 1]
        rows.append(f"| `{model}` | {'1%, 5% invalid' if noisy else 'none'} | {loss} | {fit['samples']} | "
                    f"{100 * error:.3g}% ({where}) | {max(fit['residual']['relative_rms']):.3g} | "
                    f"{best['iterations']} | {fit['seconds']:.1f} s | "
                    f"{fit['evaluations'] / fit['seconds'] / 1e6:.2f} M |")
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--build', default=os.path.join(ROOT, 'build'))
    ap.add_argument('--subsample', type=int, default=1)
    ap.add_argument('--write', action='store_true')
    args = ap.parse_args()
    lines = [f'{datetime.date.today().isoformat()}, {platform.machine()}, {os.cpu_count()} cores; '
             f'`bench/fit-table.py` (every sample{"" if args.subsample == 1 else f" of {args.subsample}"}, 4 starts; '
             'noisy tables fitted with l2 and with log). Error: the worst parameter, relative (absolute below 0.05); residual: the worst '
             'channel\'s RMS relative to the data\'s; iterations: the best start\'s; evaluations: value and '
             'gradient, all starts, per second of the whole fit.', '',
             '| model | noise | loss | samples | worst parameter error | relative residual | iterations | time | evaluations/s |',
             '|---|---|---|---:|---:|---:|---:|---:|---:|']
    with tempfile.TemporaryDirectory() as tmp:
        for model, truth, params in CASES:
            for noisy in (False, True):
                for row in run_case(args.build, tmp, model, truth, params, noisy, args.subsample):
                    lines.append(row)
                    print(row, file=sys.stderr)
    table = '\n'.join(lines)
    if not args.write:
        print(table)
        return
    doc = open(DOC).read()
    start, end = doc.index(BEGIN) + len(BEGIN), doc.index(END)
    open(DOC, 'w').write(doc[:start] + '\n' + table + '\n' + doc[end:])


if __name__ == '__main__':
    main()
