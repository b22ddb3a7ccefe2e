"""Compares two files of numbers line by line: the same '#' header lines,
and every number within a relative tolerance (argv[3]) of the other's,
with an absolute floor of 1e-12. Prints 'agree: N numbers' or the first
difference."""
import sys

def lines(path):
    with open(path) as f:
        return [l.split() for l in f if l.strip()]

a, b, tolerance = lines(sys.argv[1]), lines(sys.argv[2]), float(sys.argv[3])
if len(a) != len(b):
    sys.exit(f"{len(a)} lines against {len(b)}")
count = 0
for n, (x, y) in enumerate(zip(a, b), 1):
    if x and x[0] == '#':
        if x != y:
            sys.exit(f"line {n}: header {' '.join(x)} against {' '.join(y)}")
        continue
    if len(x) != len(y):
        sys.exit(f"line {n}: {len(x)} numbers against {len(y)}")
    for u, v in zip(map(float, x), map(float, y)):
        if abs(u - v) > max(tolerance * max(abs(u), abs(v)), 1e-12):
            sys.exit(f"line {n}: {u!r} against {v!r}")
        count += 1
print(f"agree: {count} numbers")
