#!/bin/sh
# AddressSanitizer + UndefinedBehaviorSanitizer over the core of the suite:
# builds the tools and the unit and API tests in their own tree with
# -DBRDF_SANITIZE=ON (g++; render, plot, Python and the studio off, to
# bound the time), then runs the unit tests, the API tests and the lit
# suites of the frontend, the IR, the passes, the targets, the tools, the
# hostile inputs and the scenes against that tree. Any sanitizer report
# fails the run (halt_on_error; LeakSanitizer on). Left out: the three C++
# target tests whose time is the host compiler building generated headers
# (compile-headers, batch-object-code, batch-lanes, about 2 minutes): the
# sanitizer instruments the tools, not g++, and the same headers come from
# the sanitized brdf-emit in the C++ golden and example tests that do run.
# usage: run-asan-suite.sh SOURCE_DIR ASAN_BUILD_DIR LIT
set -eu
source="$1" build="$2" lit="$3"
launcher=""
command -v ccache >/dev/null 2>&1 && launcher="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$source" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBRDF_SANITIZE=ON \
        -DBRDF_WITH_RENDER=OFF -DBRDF_WITH_PLOT=OFF -DBRDF_WITH_PYTHON=OFF -DBRDF_WITH_STUDIO=OFF $launcher \
        > "$build.configure.log" 2>&1 || { cat "$build.configure.log"; exit 1; }
fi
cmake --build "$build" -j2 --target brdf-unit-tests brdfc-api-tests brdf-opt brdf-emit brdf-eval brdf-check \
      brdf-import brdf-validate-shader > "$build.build.log" 2>&1 || { tail -50 "$build.build.log"; exit 1; }
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$source/test/fuzz/lsan.supp"
# The sampler's corpus-wide chi-square test ([slow], 50 s unsanitised)
# runs in the main tree only; its code runs here through the other
# sampling tests, which call the same check.
"$build/bin/brdf-unit-tests" "~[slow]"
"$build/bin/brdfc-api-tests"
cd "$source"
python3 "$lit" -q --param build_dir="$build" \
  --filter-out 'Targets/CPP/(compile-headers|batch-object-code|batch-lanes)\.test' \
  test/Frontend test/IR test/Transforms test/Targets test/tools test/bad test/Scene test/Import test/Eval test/Check
echo "asan-suite: no sanitizer report in the unit tests, the API tests and the lit suites"
