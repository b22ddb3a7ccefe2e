# Importance sampling derived from the formula: the lobe analysis and plan,
# and the reference sampler, which compiles the C++ target's own sampling
# routines (targets/CPP/CppSampling.inc).
add_library(BRDFSampling STATIC LobeAnalysis.cpp Sampler.cpp SamplingCheck.cpp Furnace.cpp EnergyCompensation.cpp)
target_include_directories(BRDFSampling PRIVATE ${PROJECT_SOURCE_DIR}/targets/CPP)
target_link_libraries(BRDFSampling PUBLIC BRDFEval BRDFIR PRIVATE BRDFTransforms ${BRDF_FMT} nlohmann_json::nlohmann_json)
