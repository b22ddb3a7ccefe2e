# BRDF Explorer import: its .brdf files' GLSL through glslang's C++ API
# (its AST), translated into the language and compiled by the frontend.
# The tools link it; libbrdfc does not, so it needs no glslang.
find_package(Threads REQUIRED) # glslang 12's CMake config needs it first
find_package(glslang REQUIRED)
add_library(BRDFImport STATIC BrdfExplorerImport.cpp GlslTranslator.cpp)
target_link_libraries(BRDFImport PUBLIC BRDFDriver PRIVATE glslang::glslang glslang::glslang-default-resource-limits)
