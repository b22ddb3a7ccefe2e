# Every test runs under ctest: the lit suites (one ctest entry per
# component folder) and the Catch2 unit tests (one entry per test case).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_package(Catch2 REQUIRED)
find_package(Threads REQUIRED) # glslang 12's CMake config needs it first
find_package(glslang REQUIRED)
include(Catch)

# FileCheck, not and lit: on the path, or from any installed LLVM (Debian
# puts them under /usr/lib/llvm-N); the newest is tried first.
file(GLOB LLVM_INSTALLS LIST_DIRECTORIES true /usr/lib/llvm-*)
list(SORT LLVM_INSTALLS COMPARE NATURAL ORDER DESCENDING)
set(LLVM_HINTS)
foreach(llvm ${LLVM_INSTALLS})
  list(APPEND LLVM_HINTS ${llvm}/bin ${llvm}/build/utils/lit)
endforeach()
find_program(FILECHECK_EXECUTABLE FileCheck HINTS ${LLVM_HINTS})
find_program(LIT_EXECUTABLE NAMES lit.py lit llvm-lit HINTS ${LLVM_HINTS})
if(NOT FILECHECK_EXECUTABLE OR NOT LIT_EXECUTABLE)
  message(FATAL_ERROR "FileCheck or lit not found: install llvm-14-tools (or set FILECHECK_EXECUTABLE and LIT_EXECUTABLE)")
endif()
get_filename_component(LLVM_TOOLS_DIR ${FILECHECK_EXECUTABLE} DIRECTORY)
set(LIT ${LIT_EXECUTABLE})

# The lit site configuration: where the tools are and which optional
# components were built (REQUIRES: render, plot, python, fit in a test).
set(LIT_FEATURES)
foreach(component RENDER PLOT PYTHON STUDIO FIT)
  if(BRDF_HAVE_${component})
    string(TOLOWER ${component} feature)
    list(APPEND LIT_FEATURES ${feature})
  endif()
endforeach()
if(BRDF_STATIC_TOOLS)
  list(APPEND LIT_FEATURES static-tools)
endif()
# A virtual X server for the tests that open a window (REQUIRES: xvfb).
find_program(XVFB_RUN_EXECUTABLE xvfb-run)
if(XVFB_RUN_EXECUTABLE)
  list(APPEND LIT_FEATURES xvfb)
else()
  message(NOTICE "brdfc: tests that open a window are skipped (xvfb-run not found: xvfb xauth)")
endif()
configure_file(lit.site.cfg.py.in ${CMAKE_CURRENT_BINARY_DIR}/lit.site.cfg.py @ONLY)

# glslang through its C++ API, for every test that validates a shader.
add_library(BRDFTestSupport STATIC support/ShaderValidation.cpp)
target_include_directories(BRDFTestSupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
find_library(SPIRV_TOOLS_LIBRARY SPIRV-Tools REQUIRED)
target_link_libraries(BRDFTestSupport PUBLIC glslang::glslang glslang::glslang-default-resource-limits
                      glslang::SPIRV glslang::HLSL ${SPIRV_TOOLS_LIBRARY} Threads::Threads BRDFIR)

# A command-line face of the same validator, for lit tests and pipes.
add_executable(brdf-validate-shader support/brdf-validate-shader.cpp)
target_link_libraries(brdf-validate-shader PRIVATE BRDFTestSupport)

file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
if(NOT TARGET BRDFBench) # brdf-bench's library is built with the plot part
  list(REMOVE_ITEM UNIT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/unit/IssueBoundTests.cpp)
endif()
add_executable(brdf-unit-tests ${UNIT_SOURCES})
target_include_directories(brdf-unit-tests PRIVATE ${PROJECT_SOURCE_DIR}/lib/Frontend ${PROJECT_BINARY_DIR}/lib/Frontend
                           ${PROJECT_SOURCE_DIR}/targets/Common)
target_link_libraries(brdf-unit-tests PRIVATE BRDFDriver BRDFTargets BRDFCheck BRDFScene BRDFMeasured BRDFTestSupport Catch2::Catch2)
if(TARGET BRDFBench)
  target_link_libraries(brdf-unit-tests PRIVATE BRDFBench)
endif()
target_compile_definitions(brdf-unit-tests PRIVATE
  BRDF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BRDF_BINARY_DIR="${PROJECT_BINARY_DIR}")
catch_discover_tests(brdf-unit-tests TEST_PREFIX "unit: ")

foreach(suite Frontend IR Transforms Eval Sampling Derivative Fit Targets Scene Check Import tools bad examples docs)
  add_test(NAME lit-${suite}
    COMMAND ${Python3_EXECUTABLE} ${LIT} -sv --param build_dir=${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_SOURCE_DIR}/${suite})
endforeach()

# The C++ target's agreement test: every example's header, generated at
# build time at -O0, -O2 and "-O3 --max-rel-error=1e-3" (level 3 here: the
# approx pass's polynomials), compiled warning-free (-Werror) into one binary.
file(GLOB_RECURSE CPP_AGREEMENT_EXAMPLES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.brdf)
list(APPEND CPP_AGREEMENT_EXAMPLES ${CMAKE_CURRENT_SOURCE_DIR}/Targets/GLSL/Inputs/every-operation.brdf)
set(CPP_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/cpp-generated)
file(MAKE_DIRECTORY ${CPP_GENERATED})
set(CPP_AGREEMENT_WRAPPERS)
foreach(example ${CPP_AGREEMENT_EXAMPLES})
  file(RELATIVE_PATH relative ${PROJECT_SOURCE_DIR} ${example})
  string(REGEX REPLACE "[/.]" "_" stem ${relative})
  foreach(level 0 2 3)
    set(extra)
    if(level EQUAL 3)
      set(extra --max-rel-error=1e-3)
    endif()
    set(header ${CPP_GENERATED}/${stem}.O${level}.h)
    set(wrapper ${CPP_GENERATED}/${stem}.O${level}.cpp)
    add_custom_command(OUTPUT ${header} ${wrapper}
      COMMAND brdf-emit --target=cpp -O${level} ${extra} ${example} -o ${header}
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/support/cpp-agreement-wrapper.py
              ${header} ${example} ${level} ${wrapper}
      DEPENDS brdf-emit ${example} ${CMAKE_CURRENT_SOURCE_DIR}/support/cpp-agreement-wrapper.py
      COMMENT "Generating the C++ header of ${relative} at -O${level}")
    list(APPEND CPP_AGREEMENT_WRAPPERS ${wrapper})
  endforeach()
endforeach()
set_source_files_properties(${CPP_AGREEMENT_WRAPPERS} PROPERTIES COMPILE_OPTIONS "-Werror")
add_executable(brdf-cpp-agreement-tests cpp/CppAgreementTests.cpp unit/main.cpp ${CPP_AGREEMENT_WRAPPERS})
target_include_directories(brdf-cpp-agreement-tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(brdf-cpp-agreement-tests PRIVATE brdfc_runtime) # <brdfc/runtime/cpp.h>
target_link_libraries(brdf-cpp-agreement-tests PRIVATE BRDFFrontend BRDFTransforms BRDFEval BRDFCheck BRDFSampling Catch2::Catch2)
catch_discover_tests(brdf-cpp-agreement-tests TEST_PREFIX "cpp: ")

if(BRDF_HAVE_RENDER)
  # The renderer's agreement and golden-image tests (OSMesa, no GPU needed),
  # --params=ubo's buffer filled from the reflection's offsets, and the
  # Unity and Unreal HLSL's values on Mesa through spirv-cross.
  add_executable(brdf-render-tests render/RenderTests.cpp render/UniformBlockTests.cpp render/EngineValueTests.cpp
                 unit/main.cpp)
  target_link_libraries(brdf-render-tests PRIVATE BRDFRender BRDFFrontend BRDFTransforms BRDFCheck BRDFTestSupport ${BRDF_FMT}
                        Catch2::Catch2)
  target_compile_definitions(brdf-render-tests PRIVATE BRDF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_source_files_properties(render/RenderTests.cpp PROPERTIES COMPILE_OPTIONS "-Wno-missing-field-initializers;-Wno-sign-compare;-Wno-unused-function")
  catch_discover_tests(brdf-render-tests TEST_PREFIX "render: ")
endif()
add_subdirectory(api)
add_subdirectory(web) # the three.js target and the web viewer in headless Chromium
if(BRDF_HAVE_RENDER)
  add_subdirectory(studio) # brdf-studio: its logic always, its window where Qt is
endif()

# The Python module against the tools, and docs/python.md's example.
if(BRDF_HAVE_PYTHON)
  add_test(NAME python-module COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_brdfc.py)
  # Random hostile arguments into every entry point, reuse after errors,
  # 8 threads (docs/reliability.md).
  add_test(NAME python-hostile COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_hostile.py)
  add_test(NAME python-doc-example
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/support/doc-example.py python
            ${PROJECT_SOURCE_DIR}/docs/python.md 0)
  set_tests_properties(python-module python-hostile python-doc-example PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;BRDF_TOOLS=${PROJECT_BINARY_DIR}/bin"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()

# The installed package: cmake --install into a temporary prefix, then the
# consumer project of test/package with Ninja and Make (docs/cmake.md shows
# its CMakeLists.txt, which must be the one tested).
add_test(NAME package
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/package/package-test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/package-work ${Python3_EXECUTABLE})
add_test(NAME cmake-doc-example
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/support/doc-example.py same
          ${PROJECT_SOURCE_DIR}/docs/cmake.md cmake 0 ${CMAKE_CURRENT_SOURCE_DIR}/package/CMakeLists.txt)

# ThreadSanitizer over the public API (docs/reliability.md): the API tests
# built in their own -fsanitize=thread tree (build/tsan-tree, about 85
# files), then the two 8-thread tests. On by default in CI (CI=true), where
# it adds a few minutes; -DBRDF_TSAN_IN_CTEST=ON adds it anywhere.
if(DEFINED ENV{CI} AND NOT "$ENV{CI}" STREQUAL "false")
  set(BRDF_TSAN_DEFAULT ON)
else()
  set(BRDF_TSAN_DEFAULT OFF)
endif()
option(BRDF_TSAN_IN_CTEST "add the tsan-api test (a ThreadSanitizer build of the API tests) to ctest" ${BRDF_TSAN_DEFAULT})
if(BRDF_TSAN_IN_CTEST AND NOT BRDF_SANITIZE AND NOT BRDF_SANITIZE_THREAD)
  add_test(NAME tsan-api COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/api/run-tsan.sh ${PROJECT_SOURCE_DIR}
                                    ${PROJECT_BINARY_DIR}/tsan-tree)
  set_tests_properties(tsan-api PROPERTIES TIMEOUT 2400 RESOURCE_LOCK sanitizer-tree)
else()
  message(STATUS "brdfc: tsan-api not in ctest (CI=true or -DBRDF_TSAN_IN_CTEST=ON adds it)")
endif()

# ASan + UBSan over the core of the suite (docs/reliability.md): the tools
# and the unit and API tests in their own tree (build/asan-tree), then the
# unit tests, the API tests and the core lit suites against it. On in CI
# like tsan-api, and never at the same time as it (each builds with -j2).
option(BRDF_ASAN_IN_CTEST "add the asan-suite test (an ASan + UBSan build of the tools and tests) to ctest"
       ${BRDF_TSAN_DEFAULT})
if(BRDF_ASAN_IN_CTEST AND NOT BRDF_SANITIZE AND NOT BRDF_SANITIZE_THREAD)
  add_test(NAME asan-suite COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run-asan-suite.sh ${PROJECT_SOURCE_DIR}
                                      ${PROJECT_BINARY_DIR}/asan-tree ${LIT_EXECUTABLE})
  set_tests_properties(asan-suite PROPERTIES TIMEOUT 3000 RESOURCE_LOCK sanitizer-tree)
else()
  message(STATUS "brdfc: asan-suite not in ctest (CI=true or -DBRDF_ASAN_IN_CTEST=ON adds it)")
endif()

# The whole suite on a Release build (-O3 -DNDEBUG) as well as this one
# (docs/testing.md): its own tree, build/release-tree. On in CI like the
# sanitizer suites, and never at the same time as them (each builds with -j2).
option(BRDF_RELEASE_SUITE_IN_CTEST "add the release-suite test (the suite on a Release build) to ctest"
       ${BRDF_TSAN_DEFAULT})
if(BRDF_RELEASE_SUITE_IN_CTEST AND NOT CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT BRDF_SANITIZE
   AND NOT BRDF_SANITIZE_THREAD)
  add_test(NAME release-suite COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run-release-suite.sh ${PROJECT_SOURCE_DIR}
                                         ${PROJECT_BINARY_DIR}/release-tree)
  set_tests_properties(release-suite PROPERTIES TIMEOUT 3000 RESOURCE_LOCK sanitizer-tree)
else()
  message(STATUS "brdfc: release-suite not in ctest (CI=true or -DBRDF_RELEASE_SUITE_IN_CTEST=ON adds it)")
endif()

# The fuzz harnesses (test/fuzz, docs/reliability.md): their own clang tree
# with ASan + UBSan + libFuzzer, the regression inputs, a short slice of
# fuzzing per harness, and the g++ / clang++ comparison of the -O2 IR. Not
# yet part of the default suite: it builds a second, sanitised tree (about
# ten minutes on two cores) and has not been timed in CI.
option(BRDF_FUZZ_IN_CTEST "add the fuzz-short-run test (a sanitised clang build and short fuzzing) to ctest" OFF)
find_program(CLANGXX_FOR_FUZZING clang++)
set(BRDF_FUZZ_SECONDS 45 CACHE STRING "seconds of fuzzing per harness in ctest's fuzz-short-run")
if(BRDF_FUZZ_IN_CTEST AND CLANGXX_FOR_FUZZING AND NOT BRDF_BUILD_FUZZERS)
  add_test(NAME fuzz-short-run
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run-fuzzers.py ${PROJECT_SOURCE_DIR}
            ${PROJECT_BINARY_DIR}/fuzz-tree ${PROJECT_BINARY_DIR}/bin ${BRDF_FUZZ_SECONDS})
  set_tests_properties(fuzz-short-run PROPERTIES TIMEOUT 2400 RUN_SERIAL TRUE)
elseif(NOT BRDF_FUZZ_IN_CTEST)
  message(STATUS "brdfc: fuzz-short-run not in ctest (-DBRDF_FUZZ_IN_CTEST=ON adds it)")
endif()

# The WGSL target in a real WebGPU implementation, Chromium's, headless
# (web/test/wgsl-*.mjs, docs/targets/wgsl.md): every example's module at
# -O0 and -O2 compiles with no message and its pipeline builds; the sphere
# it renders matches brdf-render (PSNR >= 35 dB); the parameter buffer
# filled from the reflection's offsets reads right. Each skips (77) with
# its reason where node, Chromium or web/node_modules is missing.
find_program(NODE_EXECUTABLE node)
set(WGSL_BROWSER_CHECKS "compile\;wgsl-check.mjs --compile")
if(BRDF_HAVE_RENDER) # brdf-render draws the reference images
  list(APPEND WGSL_BROWSER_CHECKS "render\;wgsl-check.mjs --render" "uniforms\;wgsl-uniforms.mjs")
endif()
foreach(check ${WGSL_BROWSER_CHECKS})
  list(GET check 0 name)
  list(GET check 1 script)
  separate_arguments(script UNIX_COMMAND "${script}")
  if(NODE_EXECUTABLE)
    add_test(NAME wgsl-browser-${name}
      COMMAND ${NODE_EXECUTABLE} ${PROJECT_SOURCE_DIR}/web/test/${script} --build ${PROJECT_BINARY_DIR})
  else()
    add_test(NAME wgsl-browser-${name} COMMAND sh -c "echo 'SKIP: node is not installed (apt-get install nodejs)'; exit 77")
  endif()
  set_tests_properties(wgsl-browser-${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 RESOURCE_LOCK chromium)
endforeach()
# The Godot target in the real engine (test/godot, docs/targets/godot.md):
# Godot 3 (godot3, under xvfb-run) compiles every example's shader at -O0
# and -O2, and a few BRDFs that are not examples, with no SHADER ERROR,
# and renders each as brdf-render does (PSNR >= 35 dB). Skipped (77) with
# its reason where godot3 or xvfb-run is missing.
if(BRDF_HAVE_RENDER)
  add_test(NAME godot-engine
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/godot/godot-check.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(godot-engine PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
else()
  message(STATUS "brdfc: godot-engine not in ctest (it compares with brdf-render, which is not built)")
endif()
# The C++ target's own vector math against long double libm, in ulps: a
# strided subset of all floats and a grid of pairs here, at the lane width
# of the default flags (SSE on x86-64), of -march=native and of the
# portable scalar path. The exhaustive run (--stride 1) is a tool run by
# hand; docs/targets/cpp.md holds its result.
foreach(variant default native scalar)
  add_executable(brdf-cpp-math-accuracy-${variant} cpp/CppMathAccuracy.cpp)
  target_include_directories(brdf-cpp-math-accuracy-${variant} PRIVATE ${CMAKE_SOURCE_DIR}/targets/CPP)
  target_compile_options(brdf-cpp-math-accuracy-${variant} PRIVATE -Werror)
  add_test(NAME cpp-math-accuracy-${variant} COMMAND brdf-cpp-math-accuracy-${variant} --stride 262147 --grid 160 --bound 0.5001)
endforeach()
target_compile_options(brdf-cpp-math-accuracy-native PRIVATE -march=native)
# --only, which splits the exhaustive run across processes (docs/targets/cpp.md).
add_test(NAME cpp-math-accuracy-only COMMAND brdf-cpp-math-accuracy-native --stride 4294967295 --grid 8 --bound 1.0
                                             --only atan,pow)
set_tests_properties(cpp-math-accuracy-only PROPERTIES PASS_REGULAR_EXPRESSION "atan .*\npow " FAIL_REGULAR_EXPRESSION "exp|atan2|FAIL")
target_compile_definitions(brdf-cpp-math-accuracy-scalar PRIVATE BRDF_SCALAR_BATCH)
