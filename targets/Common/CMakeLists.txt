# What the C-like targets share: the expression printer, reflection, and
# the vertex-to-fragment interface analysis.
find_package(nlohmann_json REQUIRED)
add_library(BRDFTargetCommon STATIC
  CLikeEmitter.cpp
  OperationTable.cpp
  ParameterLayout.cpp
  Reflection.cpp
  ShaderGlue.cpp
  ShaderInterface.cpp
  Target.cpp
  TargetSupport.cpp
  TypeNameFamily.cpp)
target_include_directories(BRDFTargetCommon PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(BRDFTargetCommon PUBLIC BRDFIR BRDFAnalysis BRDFEval nlohmann_json::nlohmann_json PRIVATE ${BRDF_FMT})
