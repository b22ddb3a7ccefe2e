# What the tools share: loading an input, options, pipelines.
add_library(BRDFDriver STATIC
  CommandLine.cpp
  ModuleLoader.cpp
  Pipeline.cpp
  Specialization.cpp
  ToolSupport.cpp)
target_link_libraries(BRDFDriver PUBLIC BRDFFrontend BRDFTransforms BRDFEval BRDFSampling)
