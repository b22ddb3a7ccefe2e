"""Checks brdf-plot --kind=lobe3d's CSV (curve,theta_o,phi_o,radius).
  check-lobe.py FILE.csv constant VALUE     every radius is VALUE (to 1e-12)
  check-lobe.py FILE.csv peak THETA VALUE   the largest radius is VALUE (to
                                            1e-9), at theta_o = THETA, phi_o = 0"""
import csv, math, sys

rows = [(float(r['theta_o']), float(r['phi_o']), float(r['radius'])) for r in csv.DictReader(open(sys.argv[1]))]
mode = sys.argv[2]
if mode == 'constant':
    want = float(sys.argv[3])
    worst = max(abs(r - want) / want for _, _, r in rows)
    print(f'{len(rows)} points, worst relative difference from {want:.6g}: {worst:.1e}')
    sys.exit(0 if worst <= 1e-12 else 1)
theta, want = float(sys.argv[3]), float(sys.argv[4])
t, p, r = max(rows, key=lambda x: x[2])
ok = t == theta and p == 0 and abs(r - want) <= 1e-9 * want
print(f'{len(rows)} points, largest radius {r:.9g} at theta_o {t:g}, phi_o {p:g}' + ('' if ok else f'; expected {want:.9g} at {theta:g}, 0'))
sys.exit(0 if ok else 1)
