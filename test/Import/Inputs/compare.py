#!/usr/bin/env python3
"""Compares two brdf-eval outputs line by line, relative tolerance 1e-6
(the same formula, in another order, its literals as GLSL floats). usage: compare.py WANT GOT"""
import math
import sys

want, got = open(sys.argv[1]).read().split("\n"), open(sys.argv[2]).read().split("\n")
if len(want) != len(got):
    sys.exit(f"{len(want)} lines against {len(got)}")
for n, (w_line, g_line) in enumerate(zip(want, got), 1):
    for w, g in zip(map(float, w_line.split()), map(float, g_line.split())):
        if not (math.isnan(w) and math.isnan(g)) and abs(w - g) > 1e-6 * max(abs(w), abs(g)) + 1e-15:
            sys.exit(f"line {n}: {w_line} != {g_line}")
print(f"{len(want) - 1} directions agree")
