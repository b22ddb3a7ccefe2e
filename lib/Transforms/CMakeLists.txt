add_library(BRDFTransforms STATIC
  CommonSubexpressionElimination.cpp
  ConstantFolding.cpp
  DeadCodeElimination.cpp
  PassManager.cpp
  PassRegistry.cpp)
target_link_libraries(BRDFTransforms PUBLIC BRDFIR BRDFEval)
