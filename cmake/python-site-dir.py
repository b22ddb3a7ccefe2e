#!/usr/bin/env python3
"""Prints where under PREFIX the brdfc Python module goes, for the
interpreter that runs this script: the first site directory it searches
(sys.path, then the user site) that lies under PREFIX/lib*, so that
`import brdfc` works with no PYTHONPATH; otherwise the interpreter's own
platlib scheme for that prefix (lib/python3.X/site-packages). Relative to
PREFIX. Used by cmake/Install.cmake at configure time (to say where) and at
install time (with the prefix `cmake --install --prefix` gives).

usage: python-site-dir.py PREFIX
"""
import os
import site
import sys
import sysconfig

prefix = os.path.realpath(sys.argv[1])
candidates = [p for p in sys.path if p.endswith(('site-packages', 'dist-packages'))]
try:
    candidates.append(site.getusersitepackages())
except AttributeError:  # a virtual environment's site module may lack it
    pass
for path in candidates:
    relative = os.path.relpath(os.path.realpath(path), prefix)
    if relative.startswith('lib') and not relative.startswith('..'):
        print(relative)
        break
else:
    platlib = sysconfig.get_path('platlib', 'posix_prefix', vars={'base': prefix, 'platbase': prefix})
    print(os.path.relpath(platlib, prefix))
