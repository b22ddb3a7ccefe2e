#!/bin/sh
# ThreadSanitizer over the public API: builds the API tests in their own
# tree with -fsanitize=thread (g++, the optional components off) and runs
# the two 8-thread tests, which compile, optimise, emit and evaluate the
# whole example corpus concurrently. Any data race fails the test.
# usage: run-tsan.sh SOURCE_DIR TSAN_BUILD_DIR
set -eu
source="$1" build="$2"
launcher=""
command -v ccache >/dev/null 2>&1 && launcher="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$source" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBRDF_SANITIZE_THREAD=ON \
        -DBRDF_WITH_RENDER=OFF -DBRDF_WITH_PLOT=OFF -DBRDF_WITH_PYTHON=OFF -DBRDF_WITH_STUDIO=OFF $launcher \
        > "$build.configure.log" 2>&1 || { cat "$build.configure.log"; exit 1; }
fi
cmake --build "$build" -j2 --target brdfc-api-tests > "$build.build.log" 2>&1 || { tail -50 "$build.build.log"; exit 1; }
# halt_on_error: the first race fails the run; second_deadlock_stack for readable reports.
TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1" "$build/bin/brdfc-api-tests" "8 threads*"
echo "tsan-api: no data race in the 8-thread tests"
