# brdf-check's measurements: the stress set, fp16 evaluation, and the report.
add_library(BRDFCheck STATIC StressSet.cpp ReducedPrecision.cpp GpuPrecision.cpp NumericCheck.cpp Albedo.cpp CheckReportFormat.cpp
  DirectionList.cpp CheckCommandLine.cpp)
target_link_libraries(BRDFCheck PUBLIC BRDFEval BRDFIR PRIVATE BRDFDriver ${BRDF_FMT} nlohmann_json::nlohmann_json)
