#!/usr/bin/env python3
"""Round trip through BRDF Explorer: every example, written by
`brdf-emit --target=brdf-explorer`, read back by brdf-import, evaluates to
the original's values (brdf-eval, the interpreter) at many directions, and
writes the same parameters block again.

usage: round-trip.py WORK_DIR EXAMPLE.brdf...
"""
import math
import os
import random
import subprocess
import sys

REL_TOLERANCE = 1e-6  # the shader goes through text: 17 digits, float literals
ABS_TOLERANCE = 1e-12


def run(*command, stdin=None):
    result = subprocess.run(command, input=stdin, capture_output=True, text=True)
    if result.returncode != 0:
        raise RuntimeError(f"{' '.join(command)} failed:\n{result.stderr}")
    return result.stdout


def directions(count):
    rng = random.Random(17)
    lines = []
    while len(lines) < count:
        pair = []
        for _ in range(2):
            theta = math.acos(rng.uniform(0.05, 1.0))
            phi = rng.uniform(0, 2 * math.pi)
            pair += [math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi), math.cos(theta)]
        lines.append(" ".join(repr(x) for x in pair))
    return lines


def close(a, b):
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return abs(a - b) <= REL_TOLERANCE * max(abs(a), abs(b)) + ABS_TOLERANCE


def parameters_block(text):
    return text[text.index("::begin parameters"):text.index("::end parameters")]


def main():
    work, examples = sys.argv[1], sys.argv[2:]
    os.makedirs(work, exist_ok=True)
    dirs = directions(256)
    stdin = "\n".join(dirs) + "\n"
    failures, worst = 0, 0.0
    for example in examples:
        stem = os.path.splitext(os.path.basename(example))[0]
        explorer = os.path.join(work, stem + ".explorer.brdf")
        run("brdf-emit", "--target=brdf-explorer", example, "-o", explorer)
        imported = os.path.join(work, stem + ".imported.brdf")
        run("brdf-import", explorer, "-o", imported)
        # The file as BRDF Explorer wants it holds f_r: an @cosine formula
        # comes back divided by max(N.L, 1e-6).
        cosine = "@cosine" in open(explorer).read()
        original = run("brdf-eval", example, stdin=stdin).split("\n")
        back = run("brdf-eval", imported, stdin=stdin).split("\n")
        bad = 0
        for line, want, got in zip(dirs, original, back):
            scale = max(float(line.split()[2]), 1e-6) if cosine else 1.0
            for w, g in zip(want.split(), got.split()):
                w, g = float(w), float(g) * scale
                if not close(w, g):
                    bad += 1
                    if bad <= 3:
                        print(f"{example}: at {line}: {w} != {g}")
                elif not math.isnan(w) and max(abs(w), abs(g)) > 0:
                    worst = max(worst, abs(w - g) / max(abs(w), abs(g)))
        again = run("brdf-emit", "--target=brdf-explorer", imported)
        if parameters_block(again) != parameters_block(open(explorer).read()):
            print(f"{example}: the parameters block differs after the round trip")
            bad += 1
        if bad:
            failures += 1
    print(f"{len(examples) - failures} of {len(examples)} examples round-trip at {len(dirs)} directions; "
          f"largest relative difference {worst:.1e}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
