#!/usr/bin/env python3
"""GPU-side cost without a GPU, and compile speed (docs/performance.md).

usage: bench/gpu-and-compile.py [--build DIR] [--quick]

1. SPIR-V instruction counts: each example's GLSL function (brdf-emit -O0
   and -O2 --emit=function, and -O2 --assume-hemisphere: 0 below either
   horizon, which lets the guards that negative cosines need go), and the
   hand-written GLSL in
   bench/baselines/glsl/ where there is one, inside the same minimal
   fragment shader, through glslangValidator -G and spirv-opt -O; the count
   is of the instructions inside functions after optimisation.
2. Compile time per example: the one-process form brdf-emit -O2
   --target=glsl, and the pipe brdf-opt -O2 | brdf-emit, against
   glslangValidator's time on the emitted shader.
3. Scaling: generated formulas of about 10^3 to 10^6 IR nodes (a chain of
   terms), in the one-process form, with the passes' share and the growth
   exponent between sizes.
Prints Markdown. --quick: one example and sizes up to 10^4 (the smoke test).
--spirv-only: part 1 alone.
"""
import argparse, glob, math, os, re, subprocess, sys, tempfile, time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..'))

def run(cmd, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, check=True, **kw)

COMPILE_REPEATS = 9

def best_time(cmd, repeats=3, stdin=None):
    best = math.inf
    for _ in range(repeats):
        t = time.perf_counter()
        subprocess.run(cmd, capture_output=True, check=True, input=stdin)
        best = min(best, time.perf_counter() - t)
    return best

def wrap(function_text, name, params):
    varyings = ''.join('layout(location = %d) in vec3 v%s;\n' % (i, p) for i, p in enumerate(params))
    args = ', '.join('normalize(v%s)' % p for p in params)
    return ('#version 450\n' + varyings + 'layout(location = 0) out vec4 color;\n' + function_text +
            '\nvoid main() { color = vec4(%s(%s), 1.0); }\n' % (name, args))

def spirv_count(shader, tmp):
    frag = os.path.join(tmp, 's.frag')
    open(frag, 'w').write(shader)
    spv, opt = os.path.join(tmp, 's.spv'), os.path.join(tmp, 'o.spv')
    run(['glslangValidator', '-G', '--auto-map-locations', '-S', 'frag', frag, '-o', spv])
    run(['spirv-opt', '-O', spv, '-o', opt])
    dis = run(['spirv-dis', '--raw-id', opt]).stdout.splitlines()
    inside, n = False, 0
    for line in dis:
        op = line.split('=')[-1].strip().split(' ')[0]
        if op == 'OpFunction':
            inside = True
        elif op == 'OpFunctionEnd':
            inside = False
        elif inside and op.startswith('Op') and op not in ('OpLabel',):
            n += 1
    return n

def signature(text):
    m = re.findall(r'vec3 (brdf_\w+)\(([^)]*)\)', text)[-1] # the BRDF is last, after its helpers
    return m[0], [a.split()[-1] for a in m[1].split(',') if a.strip()]

def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--build', default=os.path.join(ROOT, 'build'))
    ap.add_argument('--quick', action='store_true')
    ap.add_argument('--spirv-only', action='store_true')
    args = ap.parse_args()
    bin_ = os.path.join(os.path.abspath(args.build), 'bin')
    opt, emit = os.path.join(bin_, 'brdf-opt'), os.path.join(bin_, 'brdf-emit')
    files = sorted(glob.glob(os.path.join(ROOT, 'examples', '**', '*.brdf'), recursive=True))
    if args.quick:
        files = [os.path.join(ROOT, 'examples', 'ggx.brdf')]
    tmp = tempfile.mkdtemp(prefix='brdf-gpu-')
    print('## SPIR-V instructions (glslangValidator -G, spirv-opt -O)\n')
    print('| example | generated -O0 | generated -O2 | -O2 --assume-hemisphere | hand-written |')
    print('|---|---:|---:|---:|---:|')
    for f in files:
        counts = []
        for options in (['-O0'], ['-O2'], ['-O2', '--assume-hemisphere']):
            text = run([emit, *options, '--emit=function', f]).stdout
            name, params = signature(text)
            counts.append(spirv_count(wrap(text, name, params), tmp))
        stem = os.path.splitext(os.path.basename(f))[0]
        hand = os.path.join(ROOT, 'bench', 'baselines', 'glsl', stem + '.glsl')
        if os.path.exists(hand):
            text = open(hand).read()
            name, params = signature(text.replace('brdf_baseline', 'brdf_baseline'))
            counts.append(spirv_count(wrap(text, name, params), tmp))
        else:
            counts.append('-')
        print('| `%s` | %s | %s | %s | %s |' % (os.path.relpath(f, ROOT), *counts))
    if args.spirv_only:
        return 0
    print('\n## Compile time per example (best of %d)\n' % COMPILE_REPEATS)
    print('| example | brdf-emit -O2 (one process) | brdf-opt -O2 \\| brdf-emit | glslangValidator on the output | one process / glslang |')
    print('|---|---:|---:|---:|---:|')
    frag = os.path.join(tmp, 'x.frag')
    worst = 0
    for f in files:
        one = best_time([emit, '-O2', '--target=glsl', f, '-o', frag], COMPILE_REPEATS)
        pipe = best_time(['sh', '-c', '"$0" -O2 "$2" | "$1" -o "$3" -', opt, emit, f, frag], COMPILE_REPEATS)
        theirs = best_time(['glslangValidator', '-S', 'frag', frag], COMPILE_REPEATS)
        worst = max(worst, one / theirs)
        print('| `%s` | %.2f ms | %.2f ms | %.1f ms | %.1f%% |' % (os.path.relpath(f, ROOT), one * 1e3, pipe * 1e3,
                                                                theirs * 1e3, 100 * one / theirs))
    print('\nWorst ratio, one process against glslang: %.1f%%' % (100 * worst))
    print('\n## Scaling with formula size\n')
    print('One process, `brdf-emit -O2 --target=glsl`; the growth exponent is '
          'log(time ratio) / log(node ratio) against the previous row.\n')
    print('| IR nodes (-O0) | brdf-emit -O2 (one process) | of which passes | glslangValidator | exponent (ours) |')
    print('|---:|---:|---:|---:|---:|')
    previous = None
    # 700 000 source terms lower to about 9.6 * 10^5 IR nodes, under the
    # frontend's limit of 10^6 (docs/reliability.md).
    for n in ([1000, 10000] if args.quick else [1000, 10000, 100000, 700000]):
        lines = ['param k = 0.5 in [0, 1]', 't0 = N.I']
        for i in range(1, n // 8):
            lines.append('t%d = t%d * 0.999 + sqrt(abs(N.H * k + %g)) * O.H' % (i, i - 1, i * 1e-4))
        lines.append('t%d' % (n // 8 - 1))
        src = os.path.join(tmp, 'big.brdf')
        open(src, 'w').write('\n'.join(lines) + '\n')
        nodes = sum(1 for l in run([opt, '-O0', src]).stdout.splitlines() if l.startswith('  %'))
        big = os.path.join(tmp, 'big.frag')
        repeats = 3  # best of 3 at every size: the first run after a pause pays for huge-page compaction
        t_ours = best_time([emit, '-O2', '--target=glsl', src, '-o', big], repeats)
        passes = run([opt, '-O2', '--time-passes', src, '-o', os.devnull]).stderr
        t_passes = float(re.search(r'time-passes: total ([0-9.]+) ms', passes).group(1)) / 1e3
        t_glslang = best_time(['glslangValidator', '-S', 'frag', big], 1) if n <= 100000 else None
        exponent = '-' if previous is None else '%.2f' % (math.log(t_ours / previous[1]) / math.log(nodes / previous[0]))
        previous = (nodes, t_ours)
        print('| %d | %.0f ms | %.0f ms | %s | %s |' % (nodes, t_ours * 1e3, t_passes * 1e3,
                                                   '-' if t_glslang is None else '%.0f ms' % (t_glslang * 1e3), exponent))

if __name__ == '__main__':
    sys.exit(main())
