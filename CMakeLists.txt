cmake_minimum_required(VERSION 3.20)
project(brdfc VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)
# A switch over an enum that names its cases and has no `default:` is
# checked by the compiler: a new opcode (Opcodes.def), builtin or kind it
# forgets is a build error, with both compilers (docs/design.md).
add_compile_options(-Werror=switch)
# Every library is also linked into the shared libbrdfc and the Python
# module, so all code is position-independent.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# AddressSanitizer + UndefinedBehaviorSanitizer over everything
# (docs/reliability.md). UBSan's vptr check needs the type information of
# every polymorphic class it meets, and the system's glslang is built
# without RTTI: it stays off unless BRDF_SANITIZE_VPTR says otherwise.
option(BRDF_SANITIZE "Build with ASan and UBSan" OFF)
option(BRDF_SANITIZE_VPTR "Keep UBSan's vptr check (needs a glslang built with RTTI)" OFF)
# ThreadSanitizer, for the API's 8-thread test (ctest's tsan-api entry
# builds such a tree); it cannot be combined with ASan.
option(BRDF_SANITIZE_THREAD "Build with ThreadSanitizer" OFF)
if(BRDF_SANITIZE AND BRDF_SANITIZE_THREAD)
  message(FATAL_ERROR "BRDF_SANITIZE (ASan) and BRDF_SANITIZE_THREAD cannot be combined")
endif()
if(BRDF_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
# libFuzzer harnesses in test/fuzz (clang only); implies coverage
# instrumentation of every library.
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(BRDF_VERIFY_EACH_DEFAULT ON)
else()
  set(BRDF_VERIFY_EACH_DEFAULT OFF)
endif()
option(BRDF_VERIFY_EACH "Run the IR verifier after every pass in every tool (docs/design.md)" ${BRDF_VERIFY_EACH_DEFAULT})
if(BRDF_VERIFY_EACH)
  add_compile_definitions(BRDF_VERIFY_EACH)
endif()
option(BRDF_BUILD_FUZZERS "Build the libFuzzer harnesses (clang)" OFF)
if(BRDF_SANITIZE)
  set(BRDF_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  if(NOT BRDF_SANITIZE_VPTR)
    list(APPEND BRDF_SANITIZER_FLAGS -fno-sanitize=vptr)
  endif()
  add_compile_options(${BRDF_SANITIZER_FLAGS})
  add_link_options(${BRDF_SANITIZER_FLAGS})
endif()
if(BRDF_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "BRDF_BUILD_FUZZERS needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Every tool lands in build/bin so tests, the README and the conformance
# floor find them in one place.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

include(GNUInstallDirs)
find_package(FLEX REQUIRED)
find_package(BISON 3.6 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED) # {fmt}: emitted text and tool output (docs/dependencies.md)
# Header-only, so nothing of the compiler needs libfmt.so at run time and
# the compiler tools can link statically (below).
set(BRDF_FMT fmt::fmt-header-only)

# The compiler tools (brdf-opt, brdf-emit, brdf-eval, brdf-check,
# brdf-import) start in half the time as static executables: the dynamic
# loader's relocations were most of a small compile (docs/performance.md).
# Sanitizer and fuzzer builds need the shared runtime, so they stay dynamic.
option(BRDF_STATIC_TOOLS "Link the compiler tools statically" ON)
if(BRDF_STATIC_TOOLS AND (BRDF_SANITIZE OR BRDF_SANITIZE_THREAD OR BRDF_BUILD_FUZZERS))
  message(STATUS "brdfc: compiler tools link dynamically (sanitizers need the shared runtime)")
  set(BRDF_STATIC_TOOLS OFF)
elseif(BRDF_STATIC_TOOLS)
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_LINK_OPTIONS -static)
  check_cxx_source_compiles("#include <string>\nint main(int c, char **) { return int(std::string(c, 'x').size()); }"
                            BRDF_CAN_LINK_STATIC)
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
  if(BRDF_CAN_LINK_STATIC)
    message(STATUS "brdfc: compiler tools link statically: yes")
  else()
    message(STATUS "brdfc: compiler tools link dynamically (no static libc/libstdc++: install libc6-dev, libstdc++-12-dev)")
    set(BRDF_STATIC_TOOLS OFF)
  endif()
endif()

include_directories(${PROJECT_SOURCE_DIR}/include)

# Optional components: each is built when what it needs is found, and
# skipped with a one-line notice otherwise (never silently).
option(BRDF_WITH_RENDER "build brdf-render (OSMesa, tinyobjloader)" ON)
option(BRDF_WITH_PLOT "build brdf-plot and brdf-bench (cairo)" ON)
option(BRDF_WITH_PYTHON "build the brdfc Python module (pybind11)" ON)
option(BRDF_WITH_STUDIO "build brdf-studio (Qt 6 Widgets, OpenGL)" ON)
option(BRDF_WITH_FIT "build brdf-fit (Ceres Solver)" ON)
include(cmake/OptionalComponents.cmake)

add_subdirectory(lib)
add_subdirectory(targets)
add_subdirectory(lib/API) # after targets: the facade links them
add_subdirectory(lib/Scene) # after targets: it links them
if(BRDF_HAVE_RENDER)
  add_subdirectory(lib/Render)
endif()
if(BRDF_HAVE_PLOT)
  add_subdirectory(lib/Plot)
  add_subdirectory(lib/Bench) # after targets and Plot: it links them
endif()
if(BRDF_HAVE_RENDER)
  add_subdirectory(lib/Studio) # the studio's logic, no Qt: unit-tested everywhere
endif()
add_subdirectory(tools)
if(BRDF_HAVE_PYTHON)
  add_subdirectory(python)
endif()

include(cmake/Install.cmake)

if(BRDF_BUILD_FUZZERS)
  add_subdirectory(test/fuzz)
endif()

option(BRDF_BUILD_TESTS "Build the test suite" ON)
if(BRDF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
