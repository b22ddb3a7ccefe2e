#!/usr/bin/env python3
"""The brdfc Python module against the tools: every example compiles, every
target's output equals brdf-emit's, and evaluation equals brdf-eval's.

Run by ctest with PYTHONPATH holding the module and BRDF_TOOLS the tools'
folder; by hand: PYTHONPATH=build/python BRDF_TOOLS=build/bin python3 test/python/test_brdfc.py
"""
import glob
import math
import os
import subprocess
import unittest

import brdfc

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TOOLS = os.environ.get('BRDF_TOOLS', os.path.join(SOURCE, 'build', 'bin'))
EXAMPLES = sorted(glob.glob(os.path.join(SOURCE, 'examples', '**', '*.brdf'), recursive=True))


def unit(x, y, z):
    n = math.sqrt(x * x + y * y + z * z)
    return (x / n, y / n, z / n)


# Normal, oblique, near-grazing and below-horizon pairs in the local frame.
WI = [unit(0, 0, 1), unit(0.3, 0.2, 0.9), unit(-0.5, 0.1, 0.3), unit(0.99, 0, 0.01), unit(0.2, -0.7, 0.4), unit(0, 0, -1)]
WO = [unit(0, 0, 1), unit(-0.4, 0.1, 0.8), unit(0.6, 0.6, 0.2), unit(-0.99, 0, 0.01), unit(0.1, 0.1, 0.99), unit(0, 0.6, 0.8)]


def run_tool(name, *args, stdin=None):
    return subprocess.run([os.path.join(TOOLS, name), *args], input=stdin, stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, text=True)


def tool(name, *args, stdin=None):
    run = run_tool(name, *args, stdin=stdin)
    if run.returncode != 0:
        raise AssertionError(f'{name} {" ".join(args)}: {run.stderr}')
    return run.stdout


def same_numbers(rows):
    # repr() compares NaN equal to NaN, and every other double exactly.
    return [tuple(repr(v) for v in row) for row in rows]


class Examples(unittest.TestCase):
    compiler = brdfc.Compiler()

    def test_corpus_is_there(self):
        self.assertGreaterEqual(len(EXAMPLES), 15)

    def test_every_target_matches_brdf_emit(self):
        for path in EXAMPLES:
            for level in ('-O2',):  # -O0's IR is compared through evaluation below
                module = self.compiler.compile_file(path)
                self.compiler.optimize(module, level)
                for target in self.compiler.targets():
                    with self.subTest(path=path, level=level, target=target):
                        for emit in ('shader', 'function', 'reflection'):
                            run = run_tool('brdf-emit', level, f'--target={target}', f'--emit={emit}', path)
                            if run.returncode == 0:
                                self.assertEqual(self.compiler.emit(module, target, emit=emit), run.stdout)
                                continue
                            # What the tool refuses, the module refuses with the same message.
                            with self.assertRaises(brdfc.Error) as caught:
                                self.compiler.emit(module, target, emit=emit)
                            self.assertTrue(run.stderr.endswith('brdf-emit: ' + str(caught.exception)), run.stderr)
                        files = self.compiler.emit_all(module, target)
                        self.assertTrue(files)
                        if target in ('glsl', 'hlsl'):
                            vertex = tool('brdf-emit', level, f'--target={target}', '--stage=vertex', path)
                            self.assertIn(vertex, files.values())

    def test_evaluation_matches_brdf_eval(self):
        lines = ''.join(' '.join(repr(c) for c in wi + wo) + '\n' for wi, wo in zip(WI, WO))
        for path in EXAMPLES:
            for level in ('-O0', '-O2'):
                with self.subTest(path=path, level=level):
                    module = self.compiler.compile_file(path)
                    self.compiler.optimize(module, level)
                    got = self.compiler.evaluate(module, WI, WO)
                    expected = [tuple(float(v) for v in line.split())
                                for line in tool('brdf-eval', level, path, stdin=lines).splitlines()]
                    # brdf-eval prints 17 significant digits: the same doubles.
                    self.assertEqual(same_numbers(got), same_numbers(expected))

    def test_sampling_matches_brdf_eval(self):
        wo = [(0.5, 0.0, 0.8660254037844386), (0.0, 0.6, 0.8), (0.0, 0.0, 1.0)]
        u = [(0.97, 0.3), (0.2, 0.75), (0.5, 0.5)]
        for path in EXAMPLES:
            with self.subTest(path=path):
                module = self.compiler.compile_file(path)
                drawn = self.compiler.sample(module, u, wo)
                for (u1, u2), o, (wi, density, value) in zip(u, wo, drawn):
                    line = tool('brdf-eval', f'--sample={u1!r},{u2!r}', path, stdin=' '.join(map(repr, o)) + '\n')
                    expected = tuple(float(v) for v in line.split())
                    self.assertEqual(same_numbers([wi + (density,) + value]), same_numbers([expected]))
                    if density > 0:
                        self.assertEqual(self.compiler.pdf(module, [wi], [o], normalize=True), [density])

    def test_gradient_matches_brdf_eval(self):
        lines = ''.join(' '.join(repr(c) for c in wi + wo) + '\n' for wi, wo in zip(WI, WO))
        for path in EXAMPLES:
            with self.subTest(path=path):
                module = self.compiler.compile_file(path)
                values, partials = self.compiler.gradient(module, WI, WO)
                out = tool('brdf-eval', '--gradient', path, stdin=lines).splitlines()
                names = out[0].split()[4:]
                self.assertEqual(names, list(partials[0].keys()) if partials else names)
                for line, value, d in zip(out[1:], values, partials):
                    numbers = [float(v) for v in line.split()]
                    got = list(value) + [x for name in names for x in d[name]]
                    self.assertEqual(same_numbers([tuple(got)]), same_numbers([tuple(numbers)]))
        module = self.compiler.compile_file(os.path.join(SOURCE, 'examples', 'ggx.brdf'))
        _, partials = self.compiler.gradient(module, [(0.0, 0.0, 1.0)], [(0.0, 0.0, 1.0)], wrt=['alpha'])
        self.assertEqual(list(partials[0]), ['alpha'])
        with self.assertRaisesRegex(brdfc.Error, "did you mean 'alpha'"):
            self.compiler.gradient(module, [(0.0, 0.0, 1.0)], [(0.0, 0.0, 1.0)], wrt=['alpah'])

    def test_sampling_errors(self):
        module = self.compiler.compile_file(os.path.join(SOURCE, 'examples', 'ggx.brdf'))
        with self.assertRaisesRegex(brdfc.Error, r'u\[0\] = \(1\.5, 0\.5\) is not in \[0, 1\)\^2'):
            self.compiler.sample(module, [(1.5, 0.5)], [(0.0, 0.0, 1.0)])
        with self.assertRaisesRegex(brdfc.Error, 'one \\(u1, u2\\) pair per outgoing direction'):
            self.compiler.sample(module, [(0.5, 0.5)], [(0.0, 0.0, 1.0), (0.0, 0.0, 1.0)])
        self.assertEqual(self.compiler.sampling_strategy(module), 'cosine+ggx')

    def test_parameters_by_name(self):
        module = self.compiler.compile_file(os.path.join(SOURCE, 'examples', 'phong.brdf'))
        got = self.compiler.evaluate(module, WI[:2], WO[:2], params={'ks': 0.125, 'kd': (1, 0.5, 0.25)})
        lines = ''.join(' '.join(repr(c) for c in wi + wo) + '\n' for wi, wo in zip(WI[:2], WO[:2]))
        out = tool('brdf-eval', '--param', 'ks=0.125', '--param', 'kd=1,0.5,0.25',
                   os.path.join(SOURCE, 'examples', 'phong.brdf'), stdin=lines)
        self.assertEqual(same_numbers(got), same_numbers(tuple(float(v) for v in line.split()) for line in out.splitlines()))


class Api(unittest.TestCase):
    compiler = brdfc.Compiler()

    def test_errors_carry_diagnostics(self):
        with self.assertRaises(brdfc.Error) as caught:
            self.compiler.compile('x = 1\nd = flor(2.5)\nd\n', 'typo.brdf')
        e = caught.exception
        self.assertEqual(len(e.diagnostics), 1)
        d = e.diagnostics[0]
        self.assertEqual((d.severity, d.file, d.line, d.column, d.end_column), ('error', 'typo.brdf', 2, 5, 9))
        self.assertEqual(d.message, "unknown function 'flor'")
        self.assertEqual([n.message for n in d.notes], ["did you mean 'floor'?"])
        self.assertEqual(str(e), "typo.brdf:2:5: error: unknown function 'flor'\nd = flor(2.5)\n    ^~~~\n    floor\n"
                                 "typo.brdf:2:5: note: did you mean 'floor'?\n1 error generated.\n")

    def test_error_text_is_the_tools(self):
        bad = os.path.join(SOURCE, 'test', 'bad', 'assign-pi.brdf')
        with self.assertRaises(brdfc.Error) as caught:
            self.compiler.compile_file(bad)
        run = subprocess.run([os.path.join(TOOLS, 'brdf-opt'), bad], stderr=subprocess.PIPE, text=True)
        self.assertEqual(run.returncode, 1)
        self.assertEqual(str(caught.exception), run.stderr)

    def test_wrong_target_pass_and_binding_raise(self):
        module = self.compiler.compile_file(os.path.join(SOURCE, 'examples', 'phong.brdf'))
        with self.assertRaisesRegex(brdfc.Error, "unknown target 'metal'"):
            self.compiler.emit(module, 'metal')
        with self.assertRaisesRegex(brdfc.Error, 'nosuchpass'):
            self.compiler.optimize(module, 'cse,nosuchpass')
        with self.assertRaisesRegex(brdfc.Error, 'did you mean'):
            self.compiler.optimize(module, '-O2', bind={'kss': 0})

    def test_reflection_and_binding(self):
        module = self.compiler.compile_file(os.path.join(SOURCE, 'examples', 'phong.brdf'))
        r = self.compiler.reflect(module, 'glsl')
        self.assertEqual(r.name, 'Phong')
        self.assertEqual([p.name for p in r.parameters], ['kd', 'ks', 'shininess'])
        self.assertEqual(r.parameters[0].type, 'color')
        self.assertEqual(r.parameters[0].default, (0.5, 0.4, 0.3))
        self.assertEqual(r.parameters[1].range, (0.0, 1.0))
        self.assertEqual(r.builtins, ['I', 'O', 'N'])  # the function's direction arguments
        self.compiler.optimize(module, '-O2', bind={'ks': 0})
        self.assertEqual([p.name for p in self.compiler.reflect(module).parameters], ['kd'])

    def test_reflection_for_a_material_ui(self):
        # The JSON's doc, widget, scale and offsets, as attributes.
        module = self.compiler.compile(
            'param on: bool = true  # lit\nparam a = 0.5 in [0, 1]\nparam kd: color = 0.5\n'
            'param n = 10 in [1, 1000]\n(on * a * kd) * max(0, dot(N, H))^n\n', 'ui.brdf')
        r = self.compiler.reflect(module, 'hlsl')
        self.assertEqual([p.doc for p in r.parameters], ['lit', '', '', ''])
        self.assertEqual([p.widget for p in r.parameters], ['checkbox', 'slider', 'color', 'slider'])
        self.assertEqual([p.scale for p in r.parameters], [None, 'linear', None, 'log'])
        self.assertEqual([p.offset for p in r.parameters], [0, 4, 16, 28])  # HLSL packing
        self.assertEqual((r.buffer.name, r.buffer.layout, r.buffer.binding, r.buffer.size),
                         ('BrdfParameters', 'hlsl-cbuffer', 'b0', 32))
        ubo = self.compiler.reflect(module, 'glsl', params='ubo')
        self.assertEqual([p.offset for p in ubo.parameters], [0, 4, 16, 28])
        self.assertEqual((ubo.buffer.layout, ubo.buffer.binding, ubo.buffer.size), ('std140', None, 32))
        self.assertIn('layout(std140) uniform BrdfParameters', self.compiler.emit(module, 'glsl', params='ubo'))
        plain = self.compiler.reflect(module, 'glsl')
        self.assertIsNone(plain.buffer)
        self.assertEqual([p.offset for p in plain.parameters], [None] * 4)
        with self.assertRaisesRegex(brdfc.Error, 'uniforms, struct or ubo'):
            self.compiler.reflect(module, 'glsl', params='block')



class ChecksAsTheTools(unittest.TestCase):
    """The module checks what the tools check, with messages in its own
    terms (language.md v1.2, issue #31 item 9), and takes the -W options."""
    compiler = brdfc.Compiler()

    def test_directions_must_be_unit_vectors(self):
        module = self.compiler.compile('param ks = 0.5\nks * max(0, dot(N, H))^10\n')
        for wi in [(0.0, 0.0, 2.0), (0.0, 0.0, 0.0), (0.3, 0.3, 0.3)]:
            with self.subTest(wi=wi):
                with self.assertRaisesRegex(brdfc.Error, r'wi\[0\] = .* is not a unit vector .*normalize'):
                    self.compiler.evaluate(module, [wi], [WO[0]])
        scaled = self.compiler.evaluate(module, [(0.0, 0.0, 2.0)], [WO[1]], normalize=True)
        self.assertEqual(scaled, self.compiler.evaluate(module, [(0.0, 0.0, 1.0)], [WO[1]]))
        with self.assertRaisesRegex(brdfc.Error, 'no direction to normalise'):
            self.compiler.evaluate(module, [(0.0, 0.0, 0.0)], [WO[1]], normalize=True)

    def test_parameter_errors_do_not_name_command_line_options(self):
        module = self.compiler.compile('param ks = 0.5\nks\n')
        with self.assertRaises(brdfc.Error) as caught:
            self.compiler.evaluate(module, WI[:1], WO[:1], params={'kss': 1})
        self.assertIn("unknown parameter 'kss' (did you mean 'ks'?)", str(caught.exception))
        self.assertNotIn('--param', str(caught.exception))

    def test_a_bad_emit_option_is_a_brdfc_error(self):
        module = self.compiler.compile('1\n')
        with self.assertRaisesRegex(brdfc.Error, "emit"):
            self.compiler.emit(module, 'glsl', emit='shaders')

    def test_a_path_with_nul_is_an_error(self):
        with self.assertRaisesRegex(brdfc.Error, 'NUL'):
            self.compiler.compile_file(os.path.join(SOURCE, 'examples', 'ggx.brdf') + '\0.png')

    def test_precise_math_is_an_option_of_optimize(self):
        source = 'param x = 0.3\nacos(x) + sin(x)\n'
        exact, precise = self.compiler.compile(source), self.compiler.compile(source)
        self.compiler.optimize(exact, '-O2')
        self.compiler.optimize(precise, '-O2', precise_math=True)
        self.assertIn('acos', exact.ir)
        self.assertNotIn('acos', precise.ir)
        a = self.compiler.evaluate(exact, WI[:1], WO[:1])[0][0]
        b = self.compiler.evaluate(precise, WI[:1], WO[:1])[0][0]
        self.assertLess(abs(a - b), 5e-8)

    def test_warnings_have_names_and_options(self):
        source = 'param n = 2\nks * N.H^n\n'
        module = self.compiler.compile(source)
        self.assertEqual(sorted(d.warning for d in module.warnings), ['implicit-parameter', 'shadow-builtin'])
        quiet = self.compiler.compile(source, warnings=['no-shadow-builtin'])
        self.assertEqual([d.warning for d in quiet.warnings], ['implicit-parameter'])
        with self.assertRaises(brdfc.Error) as caught:
            self.compiler.compile(source, warnings=['error=implicit-parameter'])
        self.assertIn('[-Werror,-Wimplicit-parameter]', str(caught.exception))
        with self.assertRaisesRegex(brdfc.Error, "unknown warning option '-Wno-shadow'"):
            self.compiler.compile(source, warnings=['no-shadow'])

if __name__ == '__main__':
    unittest.main(verbosity=1)
