add_library(BRDFTransforms STATIC
  Approximation.cpp
  Derivative.cpp
  CommonSubexpressionElimination.cpp
  ConstantFolding.cpp
  DeadCodeElimination.cpp
  FactorCancellation.cpp
  FresnelInline.cpp
  Guard.cpp
  InstSimplify.cpp
  PassManager.cpp
  PowerReduction.cpp
  PreciseMath.cpp
  PruneInterface.cpp
  PassRegistry.cpp)
target_link_libraries(BRDFTransforms PUBLIC BRDFIR BRDFEval BRDFAnalysis)
