import os, re, subprocess, sys
work = sys.argv[1]
names = ['fresnel', 'fresnel vec3', 'pow', 'pow_vec3', 'vertex', 'fragment', 'parameters', 'scene']
problems = 0
for name in names:
    src = os.path.join(work, name.replace(' ', '_') + '.brdf')
    # fresnel, and a pow with a non-whole exponent: both helpers are emitted
    open(src, 'w').write('@name "%s"\nparam c = 2.5 in [1, 10]\nparam kd: color = rgb(0.5, 0.4, 0.3)\n'
                         'fresnel(kd, N.I) * pow(N.H, c) + fresnel(0.04, N.O) * pow(N.I - 0.5, 2)\n' % name)
    def run(*args):
        return subprocess.run(['brdf-emit', *args, src], capture_output=True, text=True, check=True).stdout
    wgsl = run('--target=wgsl')
    fns = re.findall(r'^fn (\w+)', wgsl, re.M)
    if len(fns) != len(set(fns)):
        problems += 1
        print('%s: WGSL defines a function twice: %s' % (name, fns))
    for stage in ('frag', 'vert'):
        for target, flag in (('glsl', []), ('hlsl', ['--hlsl'])):
            out = os.path.join(work, '%s.%s.%s' % (name.replace(' ', '_'), stage, target))
            open(out, 'w').write(run('--target=' + target, '--stage=' + ('fragment' if stage == 'frag' else 'vertex')))
            v = subprocess.run(['brdf-validate-shader', *flag, stage, out], capture_output=True, text=True)
            if v.returncode != 0:
                problems += 1
                print('%s: %s %s rejected: %s' % (name, target, stage, v.stdout + v.stderr))
print('%d names, %d problems' % (len(names), problems))
