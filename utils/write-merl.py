#!/usr/bin/env python3
"""Writes a synthetic table in MERL's .binary format from a BRDF model, for
testing readers and fits (docs/fitting.md). Written from MERL's format
description, independently of brdfc's reader (lib/Fit/MeasuredData.cpp):
its own cell-to-direction mapping, its own scaling, its own file writer.

usage: utils/write-merl.py MODEL OUT.binary [--param NAME=VALUE]...
                           [--noise SIGMA] [--invalid FRACTION] [--seed N]
                           [--brdf-eval PATH]

The table holds 90 theta_h x 90 theta_d x 180 phi_d cells per channel, red
then green then blue, each value divided by MERL's channel scale (1/1500,
1.15/1500, 1.66/1500) as the database stores it. Cell (h, d, p) stands at
its centre in index space: theta_h = ((h + 0.5) / 90)^2 pi/2 (MERL's
non-linear index), theta_d = (d + 0.5) / 90 pi/2, phi_d = (p + 0.5) / 180 pi,
phi_h = 0. The model's value there comes from brdf-eval (the reference
interpreter). --noise multiplies each value by (1 + SIGMA g), g a standard
normal draw; --invalid marks that fraction of the cells -1, as unmeasured
cells are; a cell with a direction below the surface is -1 too.
"""
import argparse, math, os, random, struct, subprocess, sys
from concurrent.futures import ThreadPoolExecutor

TH, TD, PD = 90, 90, 180
SCALE = (1.0 / 1500, 1.15 / 1500, 1.66 / 1500)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('model')
    ap.add_argument('out')
    ap.add_argument('--param', action='append', default=[])
    ap.add_argument('--noise', type=float, default=0.0)
    ap.add_argument('--invalid', type=float, default=0.0)
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--brdf-eval', default='brdf-eval')
    args = ap.parse_args()
    rng = random.Random(args.seed)
    cells = TH * TD * PD
    above, lines = [], []
    # The difference vector (theta_d, phi_d) in the half vector's frame and
    # the outgoing one (its mirror about the half vector), turned by
    # theta_h about y; the sines and cosines shared along each axis.
    phis = [((p + 0.5) / PD * math.pi) for p in range(PD)]
    cos_phi, sin_phi = [math.cos(x) for x in phis], [math.sin(x) for x in phis]
    for h in range(TH):
        theta_h = ((h + 0.5) / TH) ** 2 * (math.pi / 2)
        c, s = math.cos(theta_h), math.sin(theta_h)
        for d in range(TD):
            theta_d = (d + 0.5) / TD * (math.pi / 2)
            st, dz = math.sin(theta_d), math.cos(theta_d)
            base = (h * TD + d) * PD
            for p in range(PD):
                dx, dy = st * cos_phi[p], st * sin_phi[p]
                wiz, woz = dz * c - dx * s, dz * c + dx * s
                if wiz > 0 and woz > 0:
                    above.append(base + p)
                    lines.append('%.12g %.12g %.12g %.12g %.12g %.12g' %
                                 (dx * c + dz * s, dy, wiz, -dx * c + dz * s, -dy, woz))
    # brdf-eval reads at most 64 MiB at a time: a few runs, two at once.
    cmd = [args.brdf_eval, '--normalize'] + [f'--param={p}' for p in args.param] + [args.model]
    chunk = 200000

    def evaluate(start):
        run = subprocess.run(cmd, input='\n'.join(lines[start:start + chunk]) + '\n', capture_output=True, text=True)
        if run.returncode != 0:
            sys.exit(f'write-merl: brdf-eval failed:\n{run.stderr}')
        # A .bir with partials prints a '# r g b NAME...' line and them: the
        # value is the first three numbers.
        out = [l for l in run.stdout.split('\n') if not l.startswith('#')]
        return out[:len(lines[start:start + chunk])]

    with ThreadPoolExecutor(max_workers=2) as pool:
        outputs = [line for part in pool.map(evaluate, range(0, len(lines), chunk)) for line in part]
    values = [[-1.0] * cells for _ in range(3)]
    for index, line in zip(above, outputs):
        rgb = [float(x) for x in line.split()[:3]]
        if rng.random() < args.invalid:
            continue
        for c in range(3):
            v = rgb[c] * (1 + args.noise * rng.gauss(0, 1)) if args.noise > 0 else rgb[c]
            values[c][index] = max(v, 0.0) / SCALE[c]
    tmp = args.out + '.tmp'
    with open(tmp, 'wb') as f:
        f.write(struct.pack('<3i', TH, TD, PD))
        for c in range(3):
            f.write(struct.pack(f'<{cells}d', *values[c]))
    os.replace(tmp, args.out)
    print(f'write-merl: {args.out}: {len(above)} cells above the surface of {cells}')


if __name__ == '__main__':
    main()
