"""Checks that each argument is a PNG file with a non-empty image (its
signature and IHDR), and prints 'N PNG files' or the first that is not."""
import struct, sys

for path in sys.argv[1:]:
    data = open(path, 'rb').read()
    if data[:8] != b'\x89PNG\r\n\x1a\n' or data[12:16] != b'IHDR':
        sys.exit(f'{path}: not a PNG file')
    width, height = struct.unpack('>II', data[16:24])
    if width == 0 or height == 0:
        sys.exit(f'{path}: an empty image')
print(f'{len(sys.argv) - 1} PNG files')
