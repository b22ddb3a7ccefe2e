# Every test runs under ctest: the lit suites (one ctest entry per
# component folder) and the Catch2 unit tests (one entry per test case).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_package(Catch2 REQUIRED)
find_package(Threads REQUIRED) # glslang 12's CMake config needs it first
find_package(glslang REQUIRED)
include(Catch)

set(LLVM_TOOLS_DIR /usr/lib/llvm-14/bin CACHE PATH "where FileCheck, not and count live")
set(LIT ${LLVM_TOOLS_DIR}/../build/utils/lit/lit.py)
if(NOT EXISTS ${LIT})
  message(FATAL_ERROR "lit not found at ${LIT}: install llvm-14-tools")
endif()

# glslang through its C++ API, for every test that validates a shader.
add_library(BRDFTestSupport STATIC support/ShaderValidation.cpp)
target_include_directories(BRDFTestSupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(BRDFTestSupport PUBLIC glslang::glslang glslang::glslang-default-resource-limits
                      glslang::SPIRV Threads::Threads BRDFIR)

# A command-line face of the same validator, for lit tests and pipes.
add_executable(brdf-validate-shader support/brdf-validate-shader.cpp)
target_link_libraries(brdf-validate-shader PRIVATE BRDFTestSupport)

file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(brdf-unit-tests ${UNIT_SOURCES})
target_include_directories(brdf-unit-tests PRIVATE ${CMAKE_SOURCE_DIR}/lib/Frontend ${CMAKE_BINARY_DIR}/lib/Frontend
                           ${CMAKE_SOURCE_DIR}/targets/Common)
target_link_libraries(brdf-unit-tests PRIVATE BRDFDriver BRDFTargets BRDFTestSupport Catch2::Catch2)
target_compile_definitions(brdf-unit-tests PRIVATE
  BRDF_SOURCE_DIR="${CMAKE_SOURCE_DIR}" BRDF_BINARY_DIR="${CMAKE_BINARY_DIR}")
catch_discover_tests(brdf-unit-tests TEST_PREFIX "unit: ")

foreach(suite Frontend IR Transforms Eval Targets tools bad examples)
  add_test(NAME lit-${suite}
    COMMAND ${Python3_EXECUTABLE} ${LIT} -sv --param build_dir=${CMAKE_BINARY_DIR}
            --param llvm_tools_dir=${LLVM_TOOLS_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/${suite})
endforeach()
