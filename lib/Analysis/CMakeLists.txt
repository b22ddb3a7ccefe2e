add_library(BRDFAnalysis STATIC MagnitudeBounds.cpp)
target_link_libraries(BRDFAnalysis PUBLIC BRDFIR)
