#!/usr/bin/env python3
"""Prints the tables and polynomials of the C++ target's vector log2 and exp2
interiors (targets/CPP/CppBatchRuntime.inc), which pow, exp, exp2, log and
log2 share, and the error bound of each polynomial.

log2: a float's bits less OFF (0x3f330000, about 0.699) split x = 2^k z with z
in [OFF, 2 OFF); the top 4 bits of z's mantissa after that subtraction pick
one of 16 subintervals, each with a centre c whose reciprocal is rounded to
24 bits, so that r = z/c - 1 = z invc - 1 is exact without a fused
multiply-add (24 x 24 bits fit a double; the subtraction is exact by
Sterbenz). The subinterval holding 1 takes c = 1, so that log2 is exact at 1
and relative near it. log2 x = k + log2 c + r q(r), q a fit of
log2(1 + r)/r over the largest |r| of any subinterval.

exp2: x = n + f, n the nearest integer, |f| <= 1/2, 2^f = 1 + f p(f), p a fit
of (2^f - 1)/f.

The fits interpolate at Chebyshev nodes (near-minimax), in 60-digit decimal
arithmetic; the printed bounds are the largest relative errors, over 20001
points, of the polynomials with their coefficients rounded to double."""
import math
from decimal import Decimal, getcontext
from fractions import Fraction

getcontext().prec = 60
LN2 = Decimal(2).ln()
OFF = 0x3f330000

def float_of_bits(b):
    import struct
    return struct.unpack('<f', struct.pack('<I', b))[0]

def round_to_bits(v, bits):  # a Fraction to `bits` significant bits, to nearest
    m, e = math.frexp(float(v))
    scale = Fraction(2) ** (bits - e)
    return Fraction(round(v * scale)) / scale

def log2_dec(v):
    return Decimal(v.numerator).ln() / LN2 - Decimal(v.denominator).ln() / LN2

# ---- the log2 table
table, r_lo, r_hi = [], Fraction(0), Fraction(0)
for i in range(16):
    lo = Fraction(float_of_bits(OFF + (i << 19)))
    hi = Fraction(float_of_bits(OFF + ((i + 1) << 19) - 1))
    if lo <= 1 <= hi:
        invc = Fraction(1)
    else:
        invc = round_to_bits(2 / (lo + hi), 24)
    r_lo = min(r_lo, lo * invc - 1)
    r_hi = max(r_hi, hi * invc - 1)
    logc = -log2_dec(invc)
    table.append((invc, logc))

def fit(g, a, b, degree):
    """Coefficients (Fractions of doubles) of the polynomial of `degree`
    interpolating g at the Chebyshev nodes of [a, b]."""
    n = degree + 1
    xs = [Fraction((a + b) / 2 + (b - a) / 2 * math.cos((2 * j + 1) * math.pi / (2 * n))) for j in range(n)]
    rows = [[x ** k for k in range(n)] + [g(x)] for x in xs]
    for c in range(n):  # Gauss-Jordan in exact arithmetic
        p = max(range(c, n), key=lambda r: abs(rows[r][c]))
        rows[c], rows[p] = rows[p], rows[c]
        for r in range(n):
            if r != c and rows[r][c]:
                f = rows[r][c] / rows[c][c]
                rows[r] = [u - f * v for u, v in zip(rows[r], rows[c])]
    return [Fraction(float(rows[k][n] / rows[k][k])) for k in range(n)]

def dec(x):  # a Fraction as a 60-digit Decimal
    return Decimal(x.numerator) / Decimal(x.denominator)

def log2_over(x):  # log2(1 + x)/x
    if x == 0:
        return Fraction(1 / LN2)
    return Fraction((dec(1 + x).ln() / LN2) / dec(x))

def exp2_over(x):  # (2^x - 1)/x
    if x == 0:
        return Fraction(LN2)
    return Fraction(((dec(x) * LN2).exp() - 1) / dec(x))

def worst(coefficients, g, a, b, points=20001):
    e = 0
    for j in range(points):
        x = a + (b - a) * Fraction(j, points - 1)
        p = sum(c * x ** k for k, c in enumerate(coefficients))
        want = g(x)
        e = max(e, abs(p - want) / abs(want))
    return float(e)

def main():
    import sys
    log_degree = int(sys.argv[1]) if len(sys.argv) > 1 else 7
    exp_degree = int(sys.argv[2]) if len(sys.argv) > 2 else 8
    q = fit(log2_over, r_lo, r_hi, log_degree)
    p = fit(exp2_over, Fraction(-1, 2), Fraction(1, 2), exp_degree)
    print("// r in [%s, %s]" % (float(r_lo), float(r_hi)))
    print("// log2 q: degree %d, relative error %.3g (2^%.1f)" % (log_degree, worst(q, log2_over, r_lo, r_hi),
                                                               math.log2(worst(q, log2_over, r_lo, r_hi))))
    ep = worst(p, exp2_over, Fraction(-1, 2), Fraction(1, 2))
    print("// exp2 p: degree %d, relative error %.3g (2^%.1f)" % (exp_degree, ep, math.log2(ep)))
    print("inverse centres: {" + ", ".join(float(invc).hex() for invc, _ in table) + "}")
    print("log2 of centres: {" + ", ".join(float(logc).hex() for _, logc in table) + "}")
    print("q: {" + ", ".join(float(c).hex() for c in q) + "}")
    print("p: {" + ", ".join(float(c).hex() for c in p) + "}")

main()
