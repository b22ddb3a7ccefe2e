cmake_minimum_required(VERSION 3.20)
project(brdfc VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

# Every tool lands in build/bin so tests, the README and the conformance
# floor find them in one place.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(FLEX REQUIRED)
find_package(BISON 3.6 REQUIRED)

include_directories(${CMAKE_SOURCE_DIR}/include)

add_subdirectory(lib)
add_subdirectory(targets)
add_subdirectory(lib/Scene) # after targets: it links them
add_subdirectory(lib/Render)
add_subdirectory(lib/Plot)
add_subdirectory(lib/Bench) # after targets and Plot: it links them
add_subdirectory(tools)

option(BRDF_BUILD_TESTS "Build the test suite" ON)
if(BRDF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
