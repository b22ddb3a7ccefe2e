#!/usr/bin/env python3
"""The module's entry points under hostile and careless use (issue #34's
"Python-level randomised test"): random arguments of every type (None,
numbers, NaN and infinities, NUL, huge and non-UTF-8 strings, bytes, lists,
dicts, objects) into each entry point; each call returns its documented
type or raises brdfc.Error, or TypeError for an argument of the wrong type
-- never another exception, never a crash. After any error the same
Compiler and Module give the same results as before; 8 threads sharing one
Compiler give the single-threaded results. Seeded: BRDF_PY_FUZZ_SEED and
BRDF_PY_FUZZ_ROUNDS repeat or extend a run."""
import math, os, random, sys, threading, unittest

import brdfc

SEED = int(os.environ.get('BRDF_PY_FUZZ_SEED', '2026'))
ROUNDS = int(os.environ.get('BRDF_PY_FUZZ_ROUNDS', '3000'))

SOURCE = '''@name "hostile"
param kd: color = rgb(0.5, 0.4, 0.3)
param ks = 0.3 in [0, 1]
param n = 20 in [1, 500]
kd / pi + ks * max(0, N.H)^n
'''
WI = [(0.3, 0.2, math.sqrt(1 - 0.13))]
WO = [(-0.4, 0.1, math.sqrt(1 - 0.17))]


class Thing:
    def __str__(self):
        raise ValueError('a __str__ that raises')


def hostile_values(rng):
    """One random value of a random type."""
    choices = [
        None, 0, -1, 2**70, 0.5, math.nan, math.inf, -math.inf, True, '', 'glsl', 'cpp', 'O2', '-O2', '-O9',
        'constfold,cse', 'constfold,nonsense', 'fragment', 'vertex', 'shader', 'function', 'reflection',
        'es300', 'uniforms', 'buffer', 'gl_', '__', '../../etc/x', 'a\0b', '\udcff', 'é' * 50, 'x' * 100000,
        b'glsl', bytearray(b'\0'), [], [0, 0, 1], [(0, 0, 1)], [(0, 0, 1), (1, 0, 0)], [(math.nan, 0, 1)],
        [(0, 0)], [[0, 0, 1, 2]], [None], {}, {'ks': 0}, {'ks': 2}, {'ks': math.nan}, {'ks': 'x'},
        {'kd': (1, 2)}, {'kd': [0.1, 0.2, 0.3]}, {'kd': None}, {1: 2}, {'nope': 1}, {'ks': Thing()},
        Thing(), object(), 1j, range(3), SOURCE, 'x = \n', 'param k = 0.5 in [-1/0, 1/0]\nk\n', '\0' * 10,
        ['error'], ['no-shadow-builtin'], ['bogus'], [None], 'error',
    ]
    return rng.choice(choices)


ALLOWED = (brdfc.Error, TypeError)


EXAMPLE = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'examples', 'ggx.brdf')

# Per entry point, what a user would pass at each position: a call takes
# one of these or a hostile value at each, so calls get past their first
# argument's check and reach the later ones.
PLAUSIBLE = {
    'compile': [[SOURCE], ['hostile.brdf', 'x'], [[], ['error'], ['no-shadow-builtin']]],
    'compile_file': [[EXAMPLE], [[], ['error']]],
    'optimize': [['-O0', '-O2', '-O3', 'constfold,cse'], [{}, {'ks': 0}, {'kd': (0.1, 0.2, 0.3)}],
                 [False, True], [True, False], [False, True]],
    'emit': [['glsl', 'hlsl', 'cpp', 'wgsl', 'brdf-explorer'], ['shader', 'function', 'reflection'],
             ['fragment', 'vertex'], ['', 'es300'], ['', 'my_'], ['uniforms', 'buffer']],
    'emit_all': [['glsl', 'hlsl', 'cpp', 'wgsl'], ['', 'es300']],
    'reflect': [['glsl', 'hlsl', 'cpp'], ['', 'my_'], ['uniforms', 'buffer']],
    'evaluate': [[WI, WI * 2], [WO, WO * 2], [{}, {'ks': 0.5}, {'kd': [1, 0, 0]}], [False, True]],
}


def entry_points(compiler, module):
    """name -> (callable, fewest and most positional arguments after the module, result type)"""
    return {
        'compile': (lambda *a: compiler.compile(*a), 1, 3, brdfc.Module),
        'compile_file': (lambda *a: compiler.compile_file(*a), 1, 2, brdfc.Module),
        'optimize': (lambda *a: compiler.optimize(module, *a), 0, 5, type(None)),
        'emit': (lambda *a: compiler.emit(module, *a), 0, 6, str),
        'emit_all': (lambda *a: compiler.emit_all(module, *a), 0, 2, dict),
        'reflect': (lambda *a: compiler.reflect(module, *a), 0, 3, brdfc.Reflection),
        'evaluate': (lambda *a: compiler.evaluate(module, *a), 2, 4, list),
    }


def arguments(rng, name, count):
    return [rng.choice(PLAUSIBLE[name][i]) if rng.random() < 0.7 else hostile_values(rng) for i in range(count)]


def baseline(compiler):
    m = compiler.compile(SOURCE, 'hostile.brdf')
    before = (m.ir, compiler.emit(m), compiler.evaluate(m, WI, WO))
    compiler.optimize(m)
    return before + (m.ir, compiler.emit(m, 'hlsl'), compiler.emit(m, 'cpp', 'function'),
                     compiler.evaluate(m, WI, WO))


class Hostile(unittest.TestCase):
    def test_random_arguments(self):
        rng = random.Random(SEED)
        compiler = brdfc.Compiler()
        reference = baseline(compiler)
        module = compiler.compile(SOURCE, 'hostile.brdf')
        calls = {}
        for round_ in range(ROUNDS):
            points = entry_points(compiler, module)
            name = rng.choice(sorted(points))
            call, least, most, result_type = points[name]
            args = arguments(rng, name, rng.randint(least, most))
            try:
                result = call(*args)
            except ALLOWED as e:
                calls[name, 'raised'] = calls.get((name, 'raised'), 0) + 1
                if isinstance(e, brdfc.Error):
                    self.assertIsInstance(str(e), str)
                    self.assertIsInstance(e.diagnostics, list)
            except Exception as e:  # anything else is a defect: say which call
                self.fail('%s%r raised %s: %s (seed %d, round %d)' % (name, tuple(args), type(e).__name__, e,
                                                                    SEED, round_))
            else:
                calls[name, 'returned'] = calls.get((name, 'returned'), 0) + 1
                self.assertIsInstance(result, result_type, '%s%r' % (name, tuple(args)))
                if name == 'emit_all':
                    for file_name in result:
                        self.assertNotIn('/', file_name)
                        self.assertNotIn('\0', file_name)
            if round_ % 500 == 499:  # reuse after errors: the same results as before any
                self.assertEqual(baseline(compiler), reference)
                module = compiler.compile(SOURCE, 'hostile.brdf')  # optimize() may have bound it
        self.assertEqual(baseline(compiler), reference)
        print('python hostile: %d calls, seed %d: %s' % (ROUNDS, SEED, ', '.join(
            '%s %s %d' % (n, k, c) for (n, k), c in sorted(calls.items()))), file=sys.stderr)
        for name in entry_points(compiler, module):  # every entry point both ways: the test sees both
            self.assertIn((name, 'raised'), calls, name)
            self.assertIn((name, 'returned'), calls, name)

    def test_nul_and_huge_inputs(self):
        compiler = brdfc.Compiler()
        for bad in ('hostile.brdf\0.png', '/dev/zero', '/nonexistent/x.brdf', '', '.'):
            with self.assertRaises(brdfc.Error):
                compiler.compile_file(bad)
        with self.assertRaises(brdfc.Error):  # past the 64 MiB source limit (docs/reliability.md)
            compiler.compile('x' * (64 * 1024 * 1024 + 1))
        with self.assertRaises(brdfc.Error):
            compiler.compile('k\0\n')
        m = compiler.compile(SOURCE)
        with self.assertRaises(brdfc.Error):
            compiler.optimize(m, '-O2', {'ks': math.nan})
        with self.assertRaises(TypeError):
            compiler.optimize(m, '-O2', {'ks': 'half'})
        with self.assertRaises(brdfc.Error):
            compiler.evaluate(m, WI, WO, {'n': math.inf})
        with self.assertRaises(brdfc.Error):  # as many wi as wo
            compiler.evaluate(m, WI * 2, WO)

    def test_eight_threads_share_one_compiler(self):
        compiler = brdfc.Compiler()
        reference = baseline(compiler)
        results, errors = [], []

        def work(seed):
            rng = random.Random(seed)
            try:
                for _ in range(20):
                    if rng.random() < 0.5:  # an error on the way changes nothing
                        try:
                            compiler.compile(hostile_values(rng) if rng.random() < 0.5 else 'x = \n')
                        except ALLOWED:
                            pass
                    results.append(baseline(compiler))
            except Exception as e:  # reported below, in the main thread
                errors.append('%s: %s' % (type(e).__name__, e))

        threads = [threading.Thread(target=work, args=(SEED + t,)) for t in range(8)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        self.assertEqual(errors, [])
        self.assertEqual(len(results), 160)
        for r in results:
            self.assertEqual(r, reference)


if __name__ == '__main__':
    unittest.main()
