#!/usr/bin/env python3
"""Validates the Unity and Unreal targets' output with a real front end:
glslang's HLSL front end, then spirv-val on the SPIR-V it makes.

For every example at -O0 and -O2 it writes the target's files, a tiny pixel
shader that uses them the way the engine does, and runs
`glslangValidator -D -V -S frag -e main HARNESS` and `spirv-val`:

- unity: the harness includes the Custom Function file twice (the include
  guard) and calls NAME_float and NAME_half with the parameters from a
  constant buffer, as Shader Graph's generated code does.
- unreal: the harness includes the .ush and wraps the Custom node's Code in
  the function Unreal generates for the node (FMaterialPixelParameters
  first, then the inputs the reflection lists, MaterialFloat types).

Then every example's file, at both levels, goes into ONE harness (each BRDF
under its own --prefix, the shared helpers guarded): a graph with many
BRDFs compiles. Prints one line per harness and a summary.

usage: engine-harness.py unity|unreal EXAMPLES_DIR WORK_DIR
"""
import glob, json, os, subprocess, sys

target, examples_dir, work = sys.argv[1], sys.argv[2], sys.argv[3]
examples = sorted(glob.glob(os.path.join(examples_dir, '**', '*.brdf'), recursive=True))
os.makedirs(work, exist_ok=True)
failures = 0


def emit(*args):
    p = subprocess.run(['brdf-emit', '--target=' + target] + list(args), capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit('brdf-emit --target=%s %s failed:\n%s' % (target, ' '.join(args), p.stderr))
    return p.stdout


def write(name, text):
    path = os.path.join(work, name)
    with open(path, 'w') as f:
        f.write(text)
    return path


def validate(harness):
    """glslang's HLSL front end (glslang 12 needs -V with -D), then spirv-val."""
    spv = harness[:-5] + '.spv'
    steps = [['glslangValidator', '-D', '-V', '-S', 'frag', '-e', 'main', harness, '-o', spv], ['spirv-val', spv]]
    for step in steps:
        p = subprocess.run(step, capture_output=True, text=True)
        if p.returncode != 0:
            return (p.stdout + p.stderr).strip()
    return None


VARYINGS = ['I', 'O', 'N', 'T', 'B']  # the interface's directions, in the function's order


def hlsl_type(t, precision='float'):
    return precision + ('3' if t == 'float3' else '')


def parameter_buffer(prefix, inputs):
    """The parameters' values, as the engine's own constant buffer holds them (PREFIX + name)."""
    members = [a for a in inputs if a['name'] not in VARYINGS]
    if not members:
        return ''
    return 'cbuffer %sHarnessParameters\n{\n%s};\n' % (
        prefix, ''.join('  %s %s%s;\n' % (a['type'], prefix, a['name']) for a in members))


def pixel_input(count):
    return 'struct HarnessInput\n{\n  float4 position : SV_Position;\n%s};\n' % ''.join(
        '  float3 %s : TEXCOORD%d;\n' % (v, k) for k, v in enumerate(VARYINGS[:count]))


def arguments(inputs, prefix):
    return ', '.join('normalize(input.%s)' % a['name'] if a['name'] in VARYINGS else prefix + a['name']
                     for a in inputs)


def unity_calls(reflection, prefix):
    """Declarations and statements that call NAME_float and NAME_half, adding into `value`."""
    node = reflection['custom_function']
    args = arguments(node['inputs'], prefix)
    decls = parameter_buffer(prefix, node['inputs'])
    body = ('  { float3 f; %s_float(%s, f); value += f; }\n'
            '  { half3 h; %s_half(%s, h); value += h; }\n') % (node['name'], args, node['name'], args)
    return decls, body


def unreal_calls(reflection, code, index, prefix):
    """Unreal's wrapper around a Custom node's Code, and its call."""
    node = reflection['custom_node']
    wrapper = 'CustomExpression%d' % index
    params = ''.join(', %s %s' % ('MaterialFloat3' if a['type'] == 'float3' else 'MaterialFloat', a['name'])
                     for a in node['inputs'])
    decls = parameter_buffer(prefix, node['inputs'])
    decls += 'MaterialFloat3 %s(FMaterialPixelParameters Parameters%s)\n{\n%s}\n' % (wrapper, params, code)
    body = '  value += %s(parameters, %s);\n' % (wrapper, arguments(node['inputs'], prefix))
    return decls, body


UNREAL_PRELUDE = ('// What Unreal\'s material template gives a Custom node\'s code.\n'
                  '#define MaterialFloat float\n#define MaterialFloat3 float3\n'
                  'struct FMaterialPixelParameters\n{\n  float3 WorldNormal;\n};\n\n')


def harness(includes, decls, body, varyings):
    text = UNREAL_PRELUDE if target == 'unreal' else ''
    text += ''.join('#include "%s"\n' % os.path.basename(i) for i in includes) + '\n'
    text += pixel_input(varyings) + '\n' + decls + '\n'
    text += 'float4 main(HarnessInput input) : SV_Target\n{\n  float3 value = float3(0.0, 0.0, 0.0);\n'
    if target == 'unreal':
        text += '  FMaterialPixelParameters parameters;\n  parameters.WorldNormal = normalize(input.N);\n'
    return text + body + '  return float4(value, 1.0);\n}\n'


def files_for(stem, args, index, prefix):
    """Writes the target's files for one BRDF; returns (includes, decls, body, direction count)."""
    reflection = json.loads(emit('--emit=reflection', *args))
    if target == 'unity':
        include = write(stem + '.hlsl', emit(*args))
        decls, body = unity_calls(reflection, prefix)
        includes = [include, include]  # twice: the include guard
    else:
        include = write(stem + '.ush', emit('--emit=function', *args))
        decls, body = unreal_calls(reflection, emit(*args), index, prefix)
        includes = [include, include]
    return includes, decls, body, len(reflection['builtins'])


counts = {}
composed_includes, composed_decls, composed_body = [], '', ''
for i, path in enumerate(examples):
    stem = os.path.relpath(path, examples_dir)[:-5].replace('/', '-')
    for level in ('-O0', '-O2'):
        includes, decls, body, n = files_for('%s%s' % (stem, level), [level, path], 0, '')
        log = validate(write('%s%s.harness.hlsl' % (stem, level), harness(includes, decls, body, n)))
        if log:
            failures += 1
            print('FAILED %s %s %s:\n%s' % (target, stem, level, log))
        else:
            counts[level] = counts.get(level, 0) + 1
            print('ok %s %s %s' % (target, stem, level))
        prefix = 'b%d%s_' % (i, level.replace('-', ''))
        includes, decls, body, n = files_for('composed-' + prefix, [level, '--prefix=' + prefix, path], len(composed_includes),
                                             prefix)
        composed_includes += includes
        composed_decls += decls
        composed_body += body

log = validate(write('composed.harness.hlsl', harness(composed_includes, composed_decls, composed_body, len(VARYINGS))))
if log:
    failures += 1
    print('FAILED %s: %d BRDFs in one shader:\n%s' % (target, len(composed_includes) // 2, log))
else:
    print('%s: %d BRDFs in one shader: accepted' % (target, len(composed_includes) // 2))
for level in ('-O0', '-O2'):
    print('%s %s: %d of %d examples accepted by glslang and spirv-val' % (target, level, counts.get(level, 0),
                                                                          len(examples)))
print('%d failures' % failures)
sys.exit(1 if failures else 0)
