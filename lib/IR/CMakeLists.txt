add_library(BRDFIR STATIC
  Expansions.cpp
  ExpressionPrinter.cpp
  Function.cpp
  IRBuilder.cpp
  IRParser.cpp
  IRPrinter.cpp
  IRVerifier.cpp
  Rewriter.cpp
  ValueCloner.cpp
  Opcode.cpp)
target_link_libraries(BRDFIR PUBLIC BRDFSupport)
