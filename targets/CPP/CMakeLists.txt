# The vector runtime that every generated header carries is kept as real
# C++ (CppBatchRuntime.inc, CppBatchIncludes.inc), so the math accuracy test
# compiles the same text; here it becomes string constants.
set(CPP_RUNTIME_TEXT ${CMAKE_CURRENT_BINARY_DIR}/CppBatchRuntimeText.h)
foreach(part CppBatchIncludes CppBatchRuntime)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${part}.inc)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/${part}.inc text_${part})
endforeach()
file(WRITE ${CPP_RUNTIME_TEXT}.in
  "// Generated from CppBatchIncludes.inc and CppBatchRuntime.inc by CMake.\n#pragma once\nnamespace brdf {\n"
  "inline constexpr const char *kCppBatchIncludes = R\"BRDFRUNTIME(@text_CppBatchIncludes@)BRDFRUNTIME\";\n"
  "inline constexpr const char *kCppBatchRuntime = R\"BRDFRUNTIME(@text_CppBatchRuntime@)BRDFRUNTIME\";\n}\n")
configure_file(${CPP_RUNTIME_TEXT}.in ${CPP_RUNTIME_TEXT} @ONLY)

add_library(BRDFTargetCPP STATIC CppTarget.cpp CppBatchEmission.cpp)
target_include_directories(BRDFTargetCPP PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(BRDFTargetCPP PUBLIC BRDFTargetCommon)
