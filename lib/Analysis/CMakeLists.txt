add_library(BRDFAnalysis STATIC FrameDependence.cpp MagnitudeBounds.cpp RangeAnalysis.cpp)
target_link_libraries(BRDFAnalysis PUBLIC BRDFIR)
