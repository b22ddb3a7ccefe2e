#!/usr/bin/env python3
"""Prints the argument-reduction table of the C++ target's vector sin, cos and
tan (targets/CPP/CppBatchRuntime.inc): for each float exponent field E (1..254;
a denormal uses E = 1), (2^(E-150) * 2/pi) mod 4 as three doubles hi + mid + lo,
hi and mid rounded down to 29 significant bits so that m * hi and m * mid are
exact for a 24-bit mantissa m (Payne and Hanek's reduction, one table row per
exponent instead of a bit string)."""
from fractions import Fraction

BITS = 600
def arctan_inverse(n):  # arctan(1/n) scaled by 2^BITS, Taylor series in integers
    scale = 1 << BITS
    total, term, k, sign = 0, scale // n, 1, 1
    while term:
        total += sign * (term // k)
        term //= n * n
        k += 2
        sign = -sign
    return total
pi = Fraction(4 * (4 * arctan_inverse(5) - arctan_inverse(239)), 1 << BITS)  # Machin
two_over_pi = 2 / pi

def round_down(v, bits):  # v > 0, to `bits` significant bits, toward zero
    if v == 0:
        return Fraction(0)
    e = v.numerator.bit_length() - v.denominator.bit_length()
    while Fraction(2) ** e > v: e -= 1
    while Fraction(2) ** (e + 1) <= v: e += 1
    scale = Fraction(2) ** (bits - 1 - e)
    return Fraction(int(v * scale)) / scale

rows = []
for E in range(1, 255):
    v = Fraction(2) ** (E - 150) * two_over_pi
    v -= 4 * int(v / 4)
    hi = round_down(v, 29)
    mid = round_down(v - hi, 29)
    lo = float(v - hi - mid)
    rows.append("{%s, %s, %s}" % (float(hi).hex(), float(mid).hex(), lo.hex()))
print(",\n".join(rows))
