#!/bin/sh
# Prints the macro names the C++ target's generated header includes define,
# under g++ and clang++ (AVX-512 on, for the widest lane code), one a line:
# the list targets/CPP/CppReservedMacros.inc holds.
set -eu
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf '#include <cmath>\n#include <cstddef>\n#include <cstdint>\n#include <cstring>\n#include <limits>\n#include <type_traits>\n#include <utility>\n#include <xmmintrin.h>\n#include <emmintrin.h>\n#include <immintrin.h>\n' > "$tmp/m.cpp"
for cxx in g++ clang++; do
  command -v "$cxx" > /dev/null || continue
  for flags in "" "-mavx512f"; do
    # shellcheck disable=SC2086
    "$cxx" -std=c++20 $flags -dM -E "$tmp/m.cpp"
  done
done | awk '{print $2}' | sed 's/(.*//' | grep -v '^__' | grep -v '^_[A-Z]' | grep -E '^[A-Za-z_][A-Za-z0-9_]*$' |
  { cat; printf 'linux\nunix\ni386\n'; } | sort -u
