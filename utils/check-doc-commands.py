#!/usr/bin/env python3
"""Runs every shell example of a Markdown document and compares its output
with the listing the document shows, so docs cannot drift from the tools.

In a fenced code block, a line starting with '$ ' is a command; the lines
after it, up to the next command or the end of the block, are its expected
output (standard output and standard error together, as a terminal shows
them). A line '...' in the expected output stands for any number of lines.
Commands run in order, in one working directory, as a user would type them.

usage: check-doc-commands.py [--cwd DIR] [--copy] DOC.md
  --cwd DIR   where the commands run (default: the document's folder)
  --copy      run in a temporary copy of DIR (for documents whose commands
              write files)
The tools must be on PATH. Exit status 1 when any output differs.
"""
import argparse, os, re, shutil, subprocess, sys, tempfile


def parse(markdown):
    """Like examples(), but output belongs only to a command in the same block."""
    result, fence, current = [], None, None
    for number, line in enumerate(markdown.splitlines(), 1):
        if fence is None:
            m = re.match(r'^(```+)', line)
            if m:
                fence, current = m.group(1), None
            continue
        if line.startswith(fence):
            fence, current = None, None
            continue
        if line.startswith('$ '):
            current = [number, line[2:], []]
            result.append(current)
        elif current is not None:
            current[2].append(line)
    return result


def matches(expected, actual):
    """Whether `actual` lines fit `expected`, where '...' is any run of lines."""
    if not expected:
        return not actual
    if expected[0] == '...':
        return any(matches(expected[1:], actual[k:]) for k in range(len(actual) + 1))
    return bool(actual) and expected[0].rstrip() == actual[0].rstrip() and matches(expected[1:], actual[1:])


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument('--cwd')
    parser.add_argument('--copy', action='store_true')
    parser.add_argument('doc')
    args = parser.parse_args()
    doc = os.path.abspath(args.doc)
    cwd = os.path.abspath(args.cwd or os.path.dirname(doc))
    if args.copy:
        temporary = tempfile.mkdtemp(prefix='doc-commands-')
        shutil.copytree(cwd, temporary, dirs_exist_ok=True)
        cwd = temporary
    commands = parse(open(doc, encoding='utf-8').read())
    failed = 0
    for number, command, expected in commands:
        p = subprocess.run(['bash', '-c', command], cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           text=True, errors='replace')
        actual = p.stdout.splitlines()
        if not matches(expected, actual):
            failed += 1
            print('%s:%d: DIFFERS: $ %s' % (os.path.basename(doc), number, command))
            print('  the document shows:')
            print(''.join('    | %s\n' % l for l in expected), end='')
            print('  the tool printed (exit %d):' % p.returncode)
            print(''.join('    | %s\n' % l for l in actual), end='')
        else:
            print('%s:%d: ok: $ %s' % (os.path.basename(doc), number, command))
    print('%d commands, %d differ' % (len(commands), failed))
    sys.exit(1 if failed else 0)


if __name__ == '__main__':
    main()
