#!/usr/bin/env python3
"""Runs a command with RLIMIT_FSIZE set to BYTES and SIGXFSZ ignored, so a
write past the limit fails with EFBIG ("File too large") as a write to a
full disk fails with ENOSPC: a way to make a late write fail without root.

usage: with-file-size-limit.py BYTES COMMAND ARGS...
"""
import os, resource, signal, sys

limit = int(sys.argv[1])
resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # inherited across exec
os.execvp(sys.argv[2], sys.argv[2:])
