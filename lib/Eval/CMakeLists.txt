add_library(BRDFEval STATIC Interpreter.cpp)
target_link_libraries(BRDFEval PUBLIC BRDFIR)
