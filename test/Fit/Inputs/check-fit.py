"""Reads brdf-fit's JSON (argv[1]) and compares each fitted value with the
truth given as NAME=VALUE (a colour NAME=r,g,b) after it, within argv[2]
relative (or that much absolute for a value below 0.05). Prints one line per
value and 'recovered' or 'NOT recovered'."""
import json, sys

fit = json.load(open(sys.argv[1]))
bound = float(sys.argv[2])
ok = True
for assignment in sys.argv[3:]:
    name, value = assignment.split('=')
    truth = [float(v) for v in value.split(',')]
    got = fit['bind'][name]
    got = got if isinstance(got, list) else [got]
    for t, g in zip(truth, got):
        error = abs(g - t) / max(abs(t), 0.05)
        ok &= error <= bound
        print(f'{name}: {g:.4f} (true {t:g}), error {100 * error:.2f}% (bound {100 * bound:g}%)')
print('recovered' if ok else 'NOT recovered')
