#!/usr/bin/env python3
"""Compiles eval_batch and eval_batch_soa of generated C++ headers as a
user does (-std=c++20 -O3 -march=native, no -ffast-math) with g++ and
clang++, into one object per compiler that holds nothing else (the two
compilers run at once), and lists the libm functions each object calls
(objdump -dr: the relocations of its call instructions, attributed to the
wrapper function they sit in). Prints, per header and compiler,
"no libm call: HEADER COMPILER" or "LIBM CALL: HEADER COMPILER NAMES".

usage: check-batch-object-code.py WORKDIR HEADER...
"""
import os, re, subprocess, sys

LIBM = {'sin', 'cos', 'tan', 'asin', 'acos', 'atan', 'atan2', 'sinh', 'cosh', 'tanh', 'exp', 'exp2', 'expm1',
        'log', 'log2', 'log10', 'log1p', 'pow', 'sqrt', 'cbrt', 'hypot', 'floor', 'ceil', 'round', 'trunc',
        'fmod', 'fabs', 'fmin', 'fmax', 'sincos', 'rint', 'nearbyint', 'ldexp', 'frexp', 'modf'}
COMPILERS = ('g++', 'clang++')


def libm_name(symbol):
    """The libm function a called symbol is (sinf, __powf_finite, ...), or None."""
    base = re.sub(r'^__|_finite$', '', symbol)
    if base not in LIBM:
        base = re.sub(r'[fl]$', '', base)
    return base if base in LIBM else None


workdir, headers = sys.argv[1], sys.argv[2:]
namespaces = []
source = os.path.join(workdir, 'batch-object-code.cpp')
with open(source, 'w') as out:
    for header in headers:
        ns = re.search(r'^namespace brdf::([A-Za-z_][A-Za-z0-9_]*) \{$', open(header).read(), re.M).group(1)
        namespaces.append(ns)
        out.write('#include "%s"\n' % os.path.abspath(header))
    for i, ns in enumerate(namespaces):
        out.write('void batch_%d(std::size_t n, const float *wi, const float *wo, const brdf::%s::Params &p, '
                  'float *rgb) {\n  brdf::%s::eval_batch(n, wi, wo, p, rgb);\n}\n' % (i, ns, ns))
        out.write('void batch_soa_%d(std::size_t n, const float *const wi[3], const float *const wo[3], '
                  'const brdf::%s::Params &p, float *const rgb[3]) {\n  brdf::%s::eval_batch_soa(n, wi, wo, p, rgb);\n}\n'
                  % (i, ns, ns))
jobs = {}
for compiler in COMPILERS:
    obj = os.path.join(workdir, 'batch-object-code.%s.o' % compiler)
    jobs[compiler] = (obj, subprocess.Popen([compiler, '-std=c++20', '-O3', '-march=native', '-Wall', '-Wextra',
                                             '-Werror', '-c', source, '-o', obj]))
for compiler in COMPILERS:
    obj, job = jobs[compiler]
    if job.wait() != 0:
        sys.exit('%s failed on %s' % (compiler, source))
    listing = subprocess.run(['objdump', '-dr', obj], check=True, capture_output=True, text=True).stdout
    called = {}  # header index -> libm names; -1: outside every wrapper (a helper left out of line)
    owner = -1
    for line in listing.splitlines():
        m = re.match(r'^[0-9a-f]+ <(.*)>:$', line)
        if m:
            w = re.search(r'batch(?:_soa)?_(\d+)', m.group(1))
            owner = int(w.group(1)) if w else -1
            continue
        m = re.search(r'R_X86_64_(?:PLT32|PC32)\s+([A-Za-z_][A-Za-z0-9_]*)', line)
        if m and libm_name(m.group(1)):
            called.setdefault(owner, set()).add(m.group(1))
    for i, header in enumerate(headers):
        names = called.get(i, set()) | called.get(-1, set())
        label = os.path.basename(header) + ' ' + compiler
        print(('LIBM CALL: %s %s' % (label, ' '.join(sorted(names)))) if names else 'no libm call: ' + label)
