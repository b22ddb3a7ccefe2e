#!/usr/bin/env python3
"""The Godot target checked by the real Godot 3 engine (docs/targets/godot.md).

For every example, every-operation.brdf and test/godot/Inputs, at -O0 and -O2: brdf-emit --target=godot --profile=3
writes the shader; Godot 3 (godot3, under xvfb-run: Mesa llvmpipe) compiles
it and renders a sphere lit by one omni light (render.gd); any SHADER ERROR
the engine prints fails the check; the frame is compared with brdf-render
(OpenGL backend) of the same BRDF, camera and light: PSNR >= 35 dB.
Prints one row per example and level. Exits 77 (skipped) with the reason
where godot3 or xvfb-run is missing.

usage: godot-check.py SOURCE_DIR BUILD_DIR [--only NAME,...] [--keep DIR]
"""
import argparse
import json, math, os, shutil, struct, subprocess, sys, tempfile, zlib

MIN_PSNR = 35.0
SIZE = 256


def read_png(path):
    """8-bit RGB or RGBA PNG (stb's and Godot's) -> (width, height, [r, g, b, ...])."""
    data = open(path, 'rb').read()
    if data[:8] != b'\x89PNG\r\n\x1a\n':
        raise ValueError(f'{path}: not a PNG')
    pos, idat = 8, b''
    while pos < len(data):
        length, kind = struct.unpack('>I4s', data[pos:pos + 8])
        chunk = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b'IHDR':
            width, height, depth, colour = struct.unpack('>IIBB', chunk[:10])
            if depth != 8 or colour not in (2, 6):
                raise ValueError(f'{path}: only 8-bit RGB and RGBA are read')
        elif kind == b'IDAT':
            idat += chunk
    channels = 3 if colour == 2 else 4
    raw, stride = zlib.decompress(idat), width * channels
    previous, rgb, at = bytearray(stride), [], 0
    for _ in range(height):
        kind, line = raw[at], bytearray(raw[at + 1:at + 1 + stride])
        at += 1 + stride
        for x in range(stride):
            a = line[x - channels] if x >= channels else 0
            b = previous[x]
            c = previous[x - channels] if x >= channels else 0
            if kind == 1:
                line[x] = (line[x] + a) & 255
            elif kind == 2:
                line[x] = (line[x] + b) & 255
            elif kind == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        for x in range(width):
            rgb.extend(line[x * channels:x * channels + 3])
        previous = line
    return width, height, rgb


def psnr(a, b):
    if len(a) != len(b):
        raise ValueError('the images differ in size')
    mse = sum((x - y) ** 2 for x, y in zip(a, b)) / len(a)
    return math.inf if mse == 0 else 10 * math.log10(255 ** 2 / mse)


def material_errors(tools, example, level, log):
    """What is wrong with the parameters Godot read from the .tres: each
    parameter of the reflection, at its default, as the engine holds it."""
    reflection = json.loads(subprocess.run([os.path.join(tools, 'brdf-emit'), '--target=godot', '--profile=3', level,
                                            '--emit=reflection', example], capture_output=True, text=True,
                                           check=True).stdout)
    held = {}
    for line in log.splitlines():
        if line.startswith('render.gd: shader_param '):
            key, _, value = line[len('render.gd: shader_param '):].partition(' = ')
            held[key] = [float(v) for v in value.strip('()').split(',')]
    errors = []
    for p in reflection['parameters']:
        want = p['default'] if isinstance(p['default'], list) else [float(p['default'])]
        got = held.get(p['uniform'])
        if got is None or len(got) != len(want) or any(abs(g - w) > 1e-6 * max(1, abs(w)) for g, w in zip(got, want)):
            errors.append(f"the material holds {p['uniform']} = {got}, not its default {want}")
    return errors


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('source')
    parser.add_argument('build')
    parser.add_argument('--only', default='', help='comma-separated example names (file stems)')
    parser.add_argument('--keep', help='write the images here')
    args = parser.parse_args()
    godot, xvfb = shutil.which('godot3'), shutil.which('xvfb-run')
    if not godot or not xvfb:
        print('SKIP: ' + ('godot3 is not installed (apt-get install godot3)' if not godot
                          else 'xvfb-run is not installed (apt-get install xvfb)'))
        return 77
    tools = os.path.join(args.build, 'bin')
    examples = sorted(os.path.join(d, f) for d, _, files in os.walk(os.path.join(args.source, 'examples'))
                      for f in files if f.endswith('.brdf'))
    # And BRDFs that are not examples: every operation of the language, and
    # forms from papers with the names Godot is strict about.
    examples += [os.path.join(args.source, 'test', 'Targets', 'GLSL', 'Inputs', 'every-operation.brdf')]
    inputs = os.path.join(args.source, 'test', 'godot', 'Inputs')
    examples += sorted(os.path.join(inputs, f) for f in os.listdir(inputs) if f.endswith('.brdf'))
    only = set(filter(None, args.only.split(',')))
    if only:
        examples = [e for e in examples if os.path.splitext(os.path.basename(e))[0] in only]
    work = tempfile.mkdtemp(prefix='brdf-godot-')
    # An empty project: render.gd builds the scene itself.
    with open(os.path.join(work, 'project.godot'), 'w') as f:
        f.write('config_version=4\n\n[application]\nconfig/name="brdfc-godot-check"\n\n'
                '[rendering]\nquality/driver/driver_name="GLES3"\n')
    # Godot runs a script from inside its project only.
    shutil.copy(os.path.join(args.source, 'test', 'godot', 'render.gd'), work)
    failures, worst = [], math.inf
    print(f'{"BRDF":48} {"-O":>3} {"PSNR (dB)":>10}')
    for example in examples:
        name = os.path.relpath(example, args.source)
        for level in ('-O0', '-O2'):
            base = name.replace('/', '_').replace('.', '_') + level.replace('-', '_')
            stem = os.path.join(work, base)
            # -O0 renders the shader itself; -O2 the material file
            # (--emit=material: the shader inside, the parameters set),
            # loaded as Godot loads a .tres.
            material = level == '-O2'
            output = stem + ('.tres' if material else '.shader')
            emit = subprocess.run([os.path.join(tools, 'brdf-emit'), '--target=godot', '--profile=3', level,
                                   '--emit=' + ('material' if material else 'shader'), example, '-o', output],
                                  capture_output=True, text=True)
            render = subprocess.run([os.path.join(tools, 'brdf-render'), level, f'--size={SIZE}', example,
                                     '-o', stem + '.reference.png'], capture_output=True, text=True)
            if emit.returncode or render.returncode:
                failures.append(f'{name} {level}: brdf-emit or brdf-render failed:\n{emit.stderr}{render.stderr}')
                continue
            # The material by its name alone: Godot would take an argument
            # ending in .tres for a scene to run.
            source = ['--material', base] if material else ['--shader', output]
            engine = subprocess.run([xvfb, '-a', godot, '--path', work, '-s', 'render.gd', '--resolution',
                                     f'{SIZE}x{SIZE}', *source, '--out', stem + '.godot.png'],
                                    capture_output=True, text=True, timeout=120)
            log = engine.stdout + engine.stderr
            errors = [line for line in log.splitlines()
                      if any(e in line for e in ('SHADER ERROR', 'SCRIPT ERROR', 'Failed loading', 'Parse Error'))]
            if material and not errors:
                errors = material_errors(tools, example, level, log)
            if engine.returncode or errors or not os.path.exists(stem + '.godot.png'):
                failures.append(f'{name} {level}: Godot failed (exit {engine.returncode}):\n' +
                                '\n'.join(errors or log.splitlines()[-15:]))
                continue
            _, _, got = read_png(stem + '.godot.png')
            _, _, want = read_png(stem + '.reference.png')
            value = psnr(got, want)
            worst = min(worst, value)
            print(f'{name:48} {level[2:]:>3} {value:10.1f}', flush=True)
            if value < MIN_PSNR:
                failures.append(f'{name} {level}: PSNR {value:.1f} dB against brdf-render, below {MIN_PSNR} dB')
    if args.keep:
        os.makedirs(args.keep, exist_ok=True)
        for f in os.listdir(work):
            if f.endswith('.png') or f.endswith('.shader'):
                shutil.copy(os.path.join(work, f), args.keep)
    shutil.rmtree(work, ignore_errors=True)
    for f in failures:
        print('FAIL: ' + f)
    if failures:
        return 1
    print(f'godot-check: {len(examples)} BRDFs at -O0 and -O2 compile and render in Godot 3 with no error; '
          f'lowest PSNR {worst:.1f} dB against brdf-render (at least {MIN_PSNR})')
    return 0


if __name__ == '__main__':
    sys.exit(main())
