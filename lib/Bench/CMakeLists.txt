# brdf-bench: variants as C++ headers, a generated timing harness, errors
# against the long double interpreter.
add_library(BRDFBench STATIC Benchmark.cpp)
target_link_libraries(BRDFBench PUBLIC BRDFDriver BRDFTargets BRDFCheck)
