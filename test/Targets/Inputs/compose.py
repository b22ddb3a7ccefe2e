#!/usr/bin/env python3
"""Puts every example, at -O0 and at -O2, into ONE GLSL fragment shader and
ONE HLSL pixel shader (each BRDF under its own --prefix, its parameters as
uniforms and, for a second copy, as a struct), and every example's C++
header into ONE translation unit; then validates the shaders with glslang
and compiles the translation unit. Prints one line per artefact and a
summary.

usage: compose.py EXAMPLES_DIR WORK_DIR
"""
import glob, json, os, subprocess, sys

examples = sorted(glob.glob(os.path.join(sys.argv[1], '**', '*.brdf'), recursive=True))
work = sys.argv[2]
os.makedirs(work, exist_ok=True)
failures = 0

def emit(*args):
    p = subprocess.run(['brdf-emit'] + list(args), capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit('brdf-emit %s failed:\n%s' % (' '.join(args), p.stderr))
    return p.stdout

def shader(target):
    vec3 = 'vec3' if target == 'glsl' else 'float3'
    functions, calls = [], []
    for i, path in enumerate(examples):
        for level in ('0', '2'):
            for params in ('uniforms', 'struct'):
                prefix = 'b%d_O%s_%s_' % (i, level, params[0])
                common = ['--target=' + target, '-O' + level, '--prefix=' + prefix, '--params=' + params, path]
                functions.append(emit('--emit=function', *common))
                reflection = json.loads(emit('--emit=reflection', *common))
                args = ', '.join(reflection['builtins'])
                if params == 'struct':
                    args += ', ' + prefix + 'parameters'
                    functions.append('uniform ' if target == 'glsl' else 'cbuffer %sBuffer { ' % prefix)
                    functions[-1] += reflection['parameter_struct'] + ' ' + prefix + 'parameters;' + (
                        '\n' if target == 'glsl' else ' };\n')
                calls.append('%s(%s)' % (reflection['function'], args))
    body = ' + '.join(calls)
    if target == 'glsl':
        return ('#version 330 core\n' + '\n'.join(functions) +
                'in vec3 I; in vec3 O; in vec3 N; in vec3 T; in vec3 B;\nout vec4 color;\n'
                'void main() { color = vec4(%s, 1.0); }\n' % body)
    return ('\n'.join(functions) +
            'float4 main(float3 I : TEXCOORD0, float3 O : TEXCOORD1, float3 N : TEXCOORD2, float3 T : TEXCOORD3,\n'
            '            float3 B : TEXCOORD4) : SV_Target { return float4(%s, 1.0); }\n' % body)

for target, flags in (('glsl', []), ('hlsl', ['--hlsl'])):
    path = os.path.join(work, 'all.' + ('frag' if target == 'glsl' else 'hlsl'))
    with open(path, 'w') as f:
        f.write(shader(target))
    p = subprocess.run(['brdf-validate-shader'] + flags + ['frag', path], capture_output=True, text=True)
    print('%s: %d BRDFs in one shader: %s' % (target, 4 * len(examples), 'accepted' if p.returncode == 0 else 'REJECTED'))
    if p.returncode != 0:
        print(p.stdout + p.stderr)
        failures += 1

headers = []
for i, path in enumerate(examples):
    header = os.path.join(work, 'b%d.h' % i)
    with open(header, 'w') as f:
        f.write(emit('--target=cpp', '-O2', '--prefix=b%d_' % i, path))
    headers.append(header)
tu = os.path.join(work, 'all.cpp')
with open(tu, 'w') as f:
    f.write(''.join('#include "%s"\n' % h for h in headers))
p = subprocess.run(['c++', '-std=c++17', '-Wall', '-Wextra', '-Werror', '-fsyntax-only', tu], capture_output=True,
                   text=True)
print('cpp: %d headers in one translation unit: %s' % (len(headers), 'compiled' if p.returncode == 0 else 'FAILED'))
if p.returncode != 0:
    print(p.stderr[:4000])
    failures += 1
print('%d failures' % failures)
