#!/bin/sh
# The suite again on a Release build (-O3 -DNDEBUG: what packagers and
# distributions build), in its own tree: the default build is
# RelWithDebInfo (-O2), and a value that moves between the two -- a float
# rounding the optimiser skips, an assert that guarded something -- is a
# defect this finds (docs/testing.md). Every entry runs again but those
# whose subject the compiler's flags do not reach, left out to keep CI
# within its time: the sanitizer and fuzzing entries and this one; the
# studio and the Python module (not built here: UI and bindings over the
# same library); the browser and Godot engine checks and the installed
# package (what they add over the golden files, the lit suites and the
# render tests that do run here is the browser's, the engine's and CMake's
# behaviour, not ours).
# usage: run-release-suite.sh SOURCE_DIR RELEASE_BUILD_DIR
set -eu
source="$1" build="$2"
launcher=""
command -v ccache >/dev/null 2>&1 && launcher="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
if [ ! -f "$build/build.ninja" ]; then
  CI=false cmake -S "$source" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
        -DBRDF_WITH_STUDIO=OFF -DBRDF_WITH_PYTHON=OFF $launcher \
        > "$build.configure.log" 2>&1 || { cat "$build.configure.log"; exit 1; }
fi
cmake --build "$build" -j2 > "$build.build.log" 2>&1 || { tail -50 "$build.build.log"; exit 1; }
ctest --test-dir "$build" -j2 --output-on-failure -E '^(asan-suite|tsan-api|release-suite|fuzz-short-run|package|cmake-doc-example|godot-engine)$|browser' \
  > "$build.ctest.log" 2>&1 || { grep -v '^ *[0-9]*/[0-9]* Test *#[0-9]*: .* Passed' "$build.ctest.log" | tail -150; exit 1; }
tail -3 "$build.ctest.log"
echo "release-suite: every test above passes in a Release build"
