"""Checks brdf-plot --kind=slice's CSV for slice-lobe.brdf: each cell is
cos(theta_h)^10 (1 + 3 cos(theta_d)) at its centre, where both directions
are above the horizon; at phi_d = 0, I is at or below it exactly where
theta_h + theta_d >= 90 (I.z = cos(theta_h + theta_d)).
usage: check-slice.py FILE.csv PHI_D"""
import csv, math, sys

rows = list(csv.DictReader(open(sys.argv[1])))
phi_d = float(sys.argv[2])
worst, undefined, bad = 0.0, 0, []
for r in rows:
    th, td, v = float(r['theta_h']), float(r['theta_d']), float(r['value'])
    if phi_d == 0 and th + td >= 90:
        undefined += 1
        if not math.isnan(v):
            bad.append(f'theta_h {th} theta_d {td}: {v}, expected undefined')
        continue
    want = math.cos(math.radians(th)) ** 10 * (1 + 3 * math.cos(math.radians(td)))
    err = abs(v - want) / want
    worst = max(worst, err)
    if not err <= 1e-9:
        bad.append(f'theta_h {th} theta_d {td}: {v}, expected {want}')
print(f'{len(rows)} cells, {undefined} undefined, worst relative error {worst:.1e}')
for b in bad[:5]:
    print('FAIL', b)
sys.exit(1 if bad else 0)
