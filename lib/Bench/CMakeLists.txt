# brdf-bench: variants as C++ headers, a generated timing harness, errors
# against the long double interpreter.
add_library(BRDFBench STATIC Benchmark.cpp BenchReport.cpp IssueBound.cpp)
target_link_libraries(BRDFBench PUBLIC BRDFDriver BRDFTargets BRDFCheck PRIVATE ${BRDF_FMT} nlohmann_json::nlohmann_json)
