# The C++ runtime -- the support code every generated header needs: the
# includes and lane selection (CppBatchIncludes.inc), the scalar functions
# (CppPrelude.inc), the vector runtime (CppBatchRuntime.inc) and the
# sampling routines (CppSampling.inc, which lib/Sampling compiles too) -- is kept
# as real C++, so the math accuracy test compiles the same text. Here it
# becomes the string constants a generated header copies in (the default:
# a self-contained header) and the installed header <brdfc/runtime/cpp.h>
# (namespace brdf::runtime) that a --runtime=include header includes.
set(CPP_RUNTIME_PARTS CppBatchIncludes CppPrelude CppBatchRuntime CppSampling)
set(CPP_RUNTIME_TEXT ${CMAKE_CURRENT_BINARY_DIR}/CppBatchRuntimeText.h)
set(all_parts "")
foreach(part ${CPP_RUNTIME_PARTS})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${part}.inc)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/${part}.inc text_${part})
  string(APPEND all_parts "${text_${part}}")
endforeach()
# A generated header checks that the runtime it includes is the one it was
# generated for: the first 32 bits of the runtime text's SHA-1.
string(SHA1 runtime_hash "${all_parts}")
string(SUBSTRING ${runtime_hash} 0 8 CPP_RUNTIME_VERSION)
set(CPP_RUNTIME_VERSION "0x${CPP_RUNTIME_VERSION}u")
file(WRITE ${CPP_RUNTIME_TEXT}.in
  "// Generated from targets/CPP/*.inc by CMake.\n#pragma once\nnamespace brdf {\n"
  "inline constexpr const char *kCppRuntimeVersion = \"@CPP_RUNTIME_VERSION@\";\n"
  "inline constexpr const char *kCppBatchIncludes = R\"BRDFRUNTIME(@text_CppBatchIncludes@)BRDFRUNTIME\";\n"
  "inline constexpr const char *kCppPrelude = R\"BRDFRUNTIME(@text_CppPrelude@)BRDFRUNTIME\";\n"
  "inline constexpr const char *kCppBatchRuntime = R\"BRDFRUNTIME(@text_CppBatchRuntime@)BRDFRUNTIME\";\n"
  "inline constexpr const char *kCppSampling = R\"BRDFRUNTIME(@text_CppSampling@)BRDFRUNTIME\";\n}\n")
configure_file(${CPP_RUNTIME_TEXT}.in ${CPP_RUNTIME_TEXT} @ONLY)
set(BRDF_CPP_RUNTIME_HEADER ${PROJECT_BINARY_DIR}/include/brdfc/runtime/cpp.h)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/cpp.h.in
  "// brdfc's C++ runtime: what every header of brdf-emit --target=cpp uses\n"
  "// (docs/targets/cpp.md), in one place, so a program that includes many\n"
  "// BRDFs compiles it once. Generated from targets/CPP/*.inc; version\n"
  "// @CPP_RUNTIME_VERSION@ (a header generated for another version says so).\n"
  "#ifndef BRDFC_CPP_RUNTIME_VERSION\n#define BRDFC_CPP_RUNTIME_VERSION @CPP_RUNTIME_VERSION@\n"
  "#include <cmath>\n#include <cstddef>\n#include <cstdint>\n#include <cstring>\n#include <limits>\n"
  "@text_CppBatchIncludes@\nnamespace brdf::runtime {\n\n@text_CppPrelude@\n@text_CppBatchRuntime@\n@text_CppSampling@\n"
  "} // namespace brdf::runtime\n#endif\n")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/cpp.h.in ${BRDF_CPP_RUNTIME_HEADER} @ONLY)

add_library(BRDFTargetCPP STATIC CppTarget.cpp CppBatchEmission.cpp)
target_include_directories(BRDFTargetCPP PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(BRDFTargetCPP PUBLIC BRDFTargetCommon PRIVATE BRDFSampling ${BRDF_FMT})
