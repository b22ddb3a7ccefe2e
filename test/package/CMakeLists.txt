# A project that uses an installed brdfc, as docs/cmake.md shows: two BRDFs
# compiled at build time to C++ headers and GLSL shaders, a program that
# evaluates the headers (against libbrdfc's interpreter) and checks the
# shaders with glslang.
cmake_minimum_required(VERSION 3.20)
project(brdfc-consumer CXX)
set(CMAKE_CXX_STANDARD 20)

find_package(brdfc CONFIG REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

add_executable(consumer main.cpp lambert.cpp glossy.cpp)
brdf_add_shaders(consumer SOURCES lambert.brdf glossy.brdf TARGETS cpp glsl OPT -O2)
target_link_libraries(consumer PRIVATE brdfc::brdfc)

# The program gets the list of generated shaders and where the sources are.
list(FILTER consumer_BRDF_SHADERS INCLUDE REGEX "\\.(frag|vert)$")
list(JOIN consumer_BRDF_SHADERS "\",\n  \"" shader_list)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/paths.h CONTENT [[
#pragma once
inline const char *kGlslangValidator = "@GLSLANG_VALIDATOR@";
inline const char *kSourceDir = "@CMAKE_CURRENT_SOURCE_DIR@";
inline const char *kShaders[] = {
  "@shader_list@"};
]] @ONLY)
target_include_directories(consumer PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
