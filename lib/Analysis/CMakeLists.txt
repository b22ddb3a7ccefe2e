add_library(BRDFAnalysis STATIC MagnitudeBounds.cpp RangeAnalysis.cpp)
target_link_libraries(BRDFAnalysis PUBLIC BRDFIR)
