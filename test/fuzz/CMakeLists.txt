# The libFuzzer harnesses (docs/reliability.md), built in a clang tree
# configured with -DBRDF_BUILD_FUZZERS=ON -DBRDF_SANITIZE=ON; ctest's
# fuzz-short-run entry makes that tree and runs each harness for a slice.
find_package(Threads REQUIRED)
find_package(glslang REQUIRED)
find_package(nlohmann_json REQUIRED)
find_library(SPIRV_TOOLS_LIBRARY SPIRV-Tools REQUIRED)
add_library(BRDFFuzzOracles STATIC FuzzOracles.cpp ../support/ShaderValidation.cpp)
target_include_directories(BRDFFuzzOracles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_link_libraries(BRDFFuzzOracles PUBLIC BRDFDriver BRDFTargets glslang::glslang
                      glslang::glslang-default-resource-limits glslang::SPIRV glslang::HLSL ${SPIRV_TOOLS_LIBRARY}
                      Threads::Threads)
# fuzz-obj and fuzz-binding need the renderer's and the studio's libraries
# (OSMesa found); without them they are left out with a message.
set(harnesses Frontend IR Scene Import)
if(TARGET BRDFRenderCore AND TARGET BRDFStudio)
  list(APPEND harnesses Obj Binding)
else()
  message(STATUS "brdfc: fuzz-obj and fuzz-binding skipped (they need the render library: OSMesa)")
endif()
foreach(harness ${harnesses})
  string(TOLOWER ${harness} lower)
  add_executable(fuzz-${lower} Fuzz${harness}.cpp)
  target_link_libraries(fuzz-${lower} PRIVATE BRDFFuzzOracles BRDFScene BRDFImport nlohmann_json::nlohmann_json)
  target_link_options(fuzz-${lower} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz-${lower} PRIVATE BRDF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
if(TARGET fuzz-obj)
  target_link_libraries(fuzz-obj PRIVATE BRDFRenderCore)
  target_link_libraries(fuzz-binding PRIVATE BRDFStudio)
endif()
