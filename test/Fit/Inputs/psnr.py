"""PSNR in dB between two PFM images (brdf-render -o X.pfm) after the
encoding a PNG gets: clamp to [0, 1], the sRGB curve, 8 bits. Prints
'PSNR D dB over N pixels'."""
import math, struct, sys

def read_pfm(path):
    with open(path, 'rb') as f:
        assert f.readline().strip() == b'PF'
        w, h = map(int, f.readline().split())
        scale = float(f.readline())
        data = struct.unpack(('<' if scale < 0 else '>') + f'{3 * w * h}f', f.read(12 * w * h))
    return w, h, data

def srgb8(v):
    v = min(max(v, 0.0), 1.0)
    v = 12.92 * v if v <= 0.0031308 else 1.055 * v ** (1 / 2.4) - 0.055
    return round(v * 255)

(wa, ha, a), (wb, hb, b) = read_pfm(sys.argv[1]), read_pfm(sys.argv[2])
assert (wa, ha) == (wb, hb), 'the images differ in size'
mse = sum((srgb8(x) - srgb8(y)) ** 2 for x, y in zip(a, b)) / len(a)
print(f'PSNR {99 if mse == 0 else 10 * math.log10(255 ** 2 / mse):.1f} dB over {wa * ha} pixels')
