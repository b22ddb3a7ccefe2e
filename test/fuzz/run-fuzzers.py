#!/usr/bin/env python3
"""Builds the fuzz harnesses in their own clang tree (ASan + UBSan +
libFuzzer), replays every regression input, fuzzes each harness for a
slice of time from seeds (the examples, the tests' inputs and generated
valid programs), and compares the -O2 IR of the clang-built brdf-opt with
the g++-built one's (the IR must not depend on the compiler that built
brdfc). Prints one line per harness: executions, coverage, crashes.

usage: run-fuzzers.py SOURCE_DIR FUZZ_BUILD_DIR MAIN_BIN_DIR SECONDS_EACH
(BRDF_FUZZ_WORK keeps the corpora in a folder; BRDF_FUZZ_HARNESSES runs only
some of frontend, ir, scene, import, obj and binding; BRDF_FUZZ_SANITIZERS=undefined configures a
new tree with UBSan alone, for throughput, instead of ASan + UBSan.)
"""
import glob, os, re, shutil, subprocess, sys, tempfile

source, build, main_bin, seconds = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
here = os.path.join(source, 'test', 'fuzz')
failures = []

def run(cmd, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, errors='replace', **kw)

env = dict(os.environ)
env['ASAN_OPTIONS'] = 'detect_leaks=1:abort_on_error=1'
env['UBSAN_OPTIONS'] = 'print_stacktrace=1:halt_on_error=1'
env['LSAN_OPTIONS'] = 'suppressions=' + os.path.join(here, 'lsan.supp')

# 1. The clang tree: configured once, rebuilt incrementally.
if not os.path.exists(os.path.join(build, 'build.ninja')):
    launcher = ['-DCMAKE_CXX_COMPILER_LAUNCHER=ccache', '-DCMAKE_C_COMPILER_LAUNCHER=ccache'] if shutil.which('ccache') else []
    if os.environ.get('BRDF_FUZZ_SANITIZERS', 'address') == 'undefined':
        # UBSan alone, for throughput (docs/reliability.md compares the
        # rates). UBSan's runtime also carries the coverage callbacks that
        # the tools (brdf-opt) need to link without ASan's.
        ubsan = '-fsanitize=undefined -fno-sanitize=vptr -fno-sanitize-recover=undefined'
        sanitizers = ['-DBRDF_SANITIZE=OFF', '-DCMAKE_C_FLAGS=' + ubsan, '-DCMAKE_CXX_FLAGS=' + ubsan,
                      '-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=undefined',
                      '-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=undefined']
    else:
        sanitizers = ['-DBRDF_SANITIZE=ON']
    p = run(['cmake', '-S', source, '-B', build, '-G', 'Ninja', '-DCMAKE_BUILD_TYPE=RelWithDebInfo',
             '-DCMAKE_C_COMPILER=clang', '-DCMAKE_CXX_COMPILER=clang++',
             '-DBRDF_BUILD_FUZZERS=ON', '-DBRDF_BUILD_TESTS=OFF'] + sanitizers + launcher)
    if p.returncode:
        sys.exit('FAIL configure\n' + p.stdout[-3000:] + p.stderr[-3000:])
all_harnesses = ('frontend', 'ir', 'scene', 'import', 'obj', 'binding')
chosen = os.environ.get('BRDF_FUZZ_HARNESSES', ','.join(all_harnesses)).split(',')
p = run(['cmake', '--build', build, '-j2', '--target', 'brdf-opt'] + ['fuzz-' + h for h in all_harnesses if h in chosen])
if p.returncode:
    sys.exit('FAIL build\n' + p.stdout[-5000:])
bin_dir = os.path.join(build, 'bin')

# 2. Seeds.
# BRDF_FUZZ_WORK keeps the corpora between runs (they grow), else a
# temporary folder.
kept_work = os.environ.get('BRDF_FUZZ_WORK')
work = kept_work or tempfile.mkdtemp(prefix='brdf-fuzz-')
os.makedirs(work, exist_ok=True)
def seed_dir(name, files):
    d = os.path.join(work, name)
    os.makedirs(d, exist_ok=True)
    for i, f in enumerate(files):
        shutil.copy(f, os.path.join(d, '%04d-%s' % (i, os.path.basename(f))))
    return d

brdf_sources = sorted(glob.glob(os.path.join(source, 'examples', '**', '*.brdf'), recursive=True) +
                      glob.glob(os.path.join(source, 'test', '**', '*.brdf'), recursive=True))
generated = os.path.join(work, 'generated')
shutil.rmtree(generated, ignore_errors=True)
run([sys.executable, os.path.join(here, 'generate-programs.py'), '2026', '200', generated])
brdf_sources += sorted(glob.glob(os.path.join(generated, '*.brdf')))
bir_sources = sorted(glob.glob(os.path.join(source, 'test', '**', '*.bir'), recursive=True))
printed = os.path.join(work, 'printed')
os.makedirs(printed, exist_ok=True)
for i, f in enumerate(brdf_sources[:120]):
    for level in ('0', '2'):
        out = os.path.join(printed, '%04d-O%s.bir' % (i, level))
        run([os.path.join(bin_dir, 'brdf-opt'), '-O' + level, f, '-o', out], env=env)
bir_sources += sorted(glob.glob(os.path.join(printed, '*.bir')))
scene_sources = sorted(glob.glob(os.path.join(here, 'seeds', 'scene', '*.json')))
# BRDF Explorer files: the importer's tests' inputs, and every example as
# the brdf-explorer target writes it.
explorer_sources = [f for f in glob.glob(os.path.join(source, 'test', '**', '*.brdf'), recursive=True)
                    if '::begin shader' in open(f, errors='replace').read()]
exported = os.path.join(work, 'exported')
os.makedirs(exported, exist_ok=True)
examples = sorted(glob.glob(os.path.join(source, 'examples', '**', '*.brdf'), recursive=True))
for i, f in enumerate(examples):
    out = os.path.join(exported, '%04d.explorer.brdf' % i)
    if run([os.path.join(main_bin, 'brdf-emit'), '--target=brdf-explorer', f, '-o', out]).returncode == 0:
        explorer_sources.append(out)
# Bindings: per example (the harness's first byte picks it, in this sorted
# order), every parameter bound to its default, as --bind lines and as a
# preset; and the hand-written seeds.
binding_sources = sorted(glob.glob(os.path.join(here, 'seeds', 'binding', '*')))
bindings = os.path.join(work, 'bindings')
os.makedirs(bindings, exist_ok=True)
for i, f in enumerate(examples[:256]):
    params = re.findall(r'^param\s+(\w+)(?:\s*:\s*\w+)?\s*=\s*([^\s#]+(?:\([^)]*\))?)', open(f).read(), re.M)
    lines = ['%s=%s' % (n, v.replace('rgb(', '').replace(')', '').replace(' ', '')) for n, v in params]
    for kind, text in (('bind', '\n'.join(lines)), ('preset', '{"bind": {%s}}' % ', '.join(
            '"%s": %s' % (n, '[%s]' % v[4:-1] if v.startswith('rgb(') else v) for n, v in params))):
        with open(os.path.join(bindings, '%04d-%s' % (i, kind)), 'wb') as out:
            out.write(bytes([i]) + text.encode())
        binding_sources.append(os.path.join(bindings, '%04d-%s' % (i, kind)))
obj_sources = sorted(glob.glob(os.path.join(here, 'seeds', 'obj', '*.obj')))
seeds = {'frontend': brdf_sources, 'ir': bir_sources, 'scene': scene_sources, 'import': explorer_sources,
         'obj': obj_sources, 'binding': binding_sources}
dicts = {h: h + '.dict' for h in all_harnesses}
dicts['frontend'] = 'brdf.dict'
dicts['ir'] = 'bir.dict'

# 3. Regressions first, then a slice of fuzzing each (BRDF_FUZZ_HARNESSES
# picks some: "frontend,ir").
for harness in [h for h in all_harnesses if h in chosen]:
    exe = os.path.join(bin_dir, 'fuzz-' + harness)
    if not os.path.exists(exe):
        print('%s: not built (docs/reliability.md: fuzz-obj and fuzz-binding need OSMesa); skipped' % harness)
        continue
    regressions = sorted(glob.glob(os.path.join(here, 'regressions', harness, '*')))
    if regressions:
        p = run([exe] + regressions, env=env, timeout=600)
        if p.returncode:
            failures.append('%s: a regression input fails again\n%s' % (harness, p.stderr[-3000:]))
    corpus = seed_dir(harness, seeds[harness])
    artifacts = os.path.join(work, harness + '-artifacts') + '/'
    os.makedirs(artifacts, exist_ok=True)
    before = set(os.listdir(artifacts)) # a kept corpus keeps the artifacts of earlier runs too
    p = run([exe, corpus, '-max_total_time=%d' % seconds, '-timeout=20', '-rss_limit_mb=2560',
             '-dict=' + os.path.join(here, dicts[harness]), '-artifact_prefix=' + artifacts, '-print_final_stats=1'],
            env=env, timeout=seconds + 600)
    runs = re.findall(r'stat::number_of_executed_units:\s*(\d+)', p.stderr)
    cov = re.findall(r'cov: (\d+) ft: (\d+)', p.stderr)
    print('%s: %s executions, cov %s ft %s, %d seeds, exit %d' % (
        harness, runs[-1] if runs else '?', cov[-1][0] if cov else '?', cov[-1][1] if cov else '?',
        len(seeds[harness]), p.returncode))
    found = sorted(set(os.listdir(artifacts)) - before)
    if p.returncode == 72 and not found: # libFuzzer's -interrupted_exitcode: stopped by SIGINT, found nothing
        print('%s: interrupted (SIGINT) after those executions; no new artifact' % harness)
    elif p.returncode:
        failures.append('%s: the fuzzer stopped (%s)\n%s' % (harness, ' '.join(found) or 'no new artifact',
                                                            p.stderr[-4000:]))

# 4. The IR does not depend on the compiler that built brdfc.
for f in examples:
    for flags in (['-O2'], ['-O3', '--max-rel-error=1e-3'], ['-O2', '--precision=fp16']):
        a = run([os.path.join(main_bin, 'brdf-opt')] + flags + [f])
        b = run([os.path.join(bin_dir, 'brdf-opt')] + flags + [f], env=env)
        if a.returncode or b.returncode or a.stdout != b.stdout:
            failures.append('g++ and clang++ builds differ: brdf-opt %s %s' % (' '.join(flags), f))
print('%d examples compared between the g++ and clang++ builds' % len(examples))

if not kept_work:
    shutil.rmtree(work, ignore_errors=True)
for f in failures:
    print('FAIL', f)
print('fuzzing: %d failed' % len(failures))
sys.exit(1 if failures else 0)
