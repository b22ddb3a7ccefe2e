#!/usr/bin/env python3
"""Keeps a page's examples true: extracts its fenced code blocks, or runs a
command and compares its standard output with one of the page's blocks.

  doc-example.py extract PAGE LANG INDEX OUT   write block INDEX of LANG to OUT
  doc-example.py run PAGE LANG INDEX CMD...    run CMD, compare stdout with that block
  doc-example.py python PAGE INDEX             run python block INDEX, compare with text block INDEX
  doc-example.py same PAGE LANG INDEX FILE     the block must be FILE's contents
"""
import difflib
import re
import subprocess
import sys


def blocks(page, lang):
    text = open(page, encoding='utf-8').read()
    return [m.group(1) for m in re.finditer(r'^```' + re.escape(lang) + r'\n(.*?)^```$', text, re.S | re.M)]


def block(page, lang, index):
    found = blocks(page, lang)
    if index >= len(found):
        sys.exit(f'doc-example: {page} has {len(found)} ```{lang} blocks, not {index + 1}')
    return found[index]


def main(argv):
    if len(argv) == 3 and argv[0] == 'python':
        program = block(argv[1], 'python', int(argv[2]))
        return compare(argv[1], 'text', int(argv[2]), [sys.executable, '-c', program])
    if len(argv) < 5 or argv[0] not in ('extract', 'run', 'same'):
        sys.exit(__doc__)
    mode, page, lang, index = argv[0], argv[1], argv[2], int(argv[3])
    if mode == 'extract':
        with open(argv[4], 'w', encoding='utf-8') as out:
            out.write(block(page, lang, index))
        return 0
    if mode == 'same':
        text = open(argv[4], encoding='utf-8').read()
        if block(page, lang, index) != text:
            sys.stdout.writelines(difflib.unified_diff(block(page, lang, index).splitlines(True),
                                                       text.splitlines(True), page, argv[4]))
            return 1
        return 0
    return compare(page, lang, index, argv[4:])


def compare(page, lang, index, command):
    expected = block(page, lang, index)
    run = subprocess.run(command, stdout=subprocess.PIPE, text=True)
    if run.returncode != 0:
        print(f'doc-example: {" ".join(command)} exited {run.returncode}', file=sys.stderr)
        return 1
    if run.stdout != expected:
        sys.stdout.writelines(difflib.unified_diff(expected.splitlines(True), run.stdout.splitlines(True),
                                                   f'{page} (```{lang} block {index})', 'actual output'))
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
