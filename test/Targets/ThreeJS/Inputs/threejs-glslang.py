#!/usr/bin/env python3
"""Validates the three.js target's GLSL with glslang, as three.js compiles it.

For every example at -O0 and -O2 it takes the vertex and fragment shaders
out of the ES module `brdf-emit --target=threejs` writes, puts in front of
each what three.js r187 prepends to a ShaderMaterial's code (Inputs/
three-prefix.vert and .frag: `#version 300 es`, the precision, its
uniforms, attributes, macros and colour-space functions; the browser test
web/test/threejs-render.mjs checks that three.js still prepends exactly
this), and runs `glslangValidator -l` on the pair: both stages compiled as
GLSL ES 3.00 and linked. Prints one line per example and a summary.

usage: threejs-glslang.py EXAMPLES_DIR WORK_DIR
"""
import glob, os, re, subprocess, sys

examples_dir, work = sys.argv[1], sys.argv[2]
here = os.path.dirname(os.path.abspath(__file__))
examples = sorted(glob.glob(os.path.join(examples_dir, '**', '*.brdf'), recursive=True))
os.makedirs(work, exist_ok=True)
prefix = {stage: open(os.path.join(here, 'three-prefix.' + stage)).read() for stage in ('vert', 'frag')}


def shader(module, name):
    """The text of `export const NAME = `...`;`, its template-literal escapes undone."""
    m = re.search(r'^export const %s = `((?:[^`\\]|\\.)*)`;$' % name, module, re.M | re.S)
    if not m:
        sys.exit('no %s in the module' % name)
    return re.sub(r'\\(.)', r'\1', m.group(1), flags=re.S)


failures, counts = 0, {}
for path in examples:
    stem = os.path.relpath(path, examples_dir)[:-5].replace('/', '-')
    for level in ('-O0', '-O2'):
        p = subprocess.run(['brdf-emit', level, '--target=threejs', path], capture_output=True, text=True)
        if p.returncode != 0:
            sys.exit('brdf-emit %s --target=threejs %s failed:\n%s' % (level, path, p.stderr))
        files = []
        for stage, name in (('vert', 'vertexShader'), ('frag', 'fragmentShader')):
            files.append(os.path.join(work, '%s%s.%s' % (stem, level, stage)))
            with open(files[-1], 'w') as f:
                f.write(prefix[stage] + shader(p.stdout, name))
        v = subprocess.run(['glslangValidator', '-l'] + files, capture_output=True, text=True)
        if v.returncode != 0:
            failures += 1
            print('FAILED threejs %s %s:\n%s' % (stem, level, (v.stdout + v.stderr).strip()))
        else:
            counts[level] = counts.get(level, 0) + 1
            print('ok threejs %s %s' % (stem, level))
for level in ('-O0', '-O2'):
    print('threejs %s: %d of %d examples accepted by glslang (GLSL ES 3.00, both stages, linked)' %
          (level, counts.get(level, 0), len(examples)))
print('%d failures' % failures)
sys.exit(1 if failures else 0)
