foreach(tool brdf-opt brdf-emit brdf-eval)
  add_executable(${tool} ${tool}/${tool}.cpp)
  target_link_libraries(${tool} PRIVATE BRDFDriver BRDFTargets BRDFImport) # BRDF Explorer files too
endforeach()
target_link_libraries(brdf-emit PRIVATE BRDFScene)
target_link_libraries(brdf-eval PRIVATE BRDFCheck BRDFSampling) # directionAt, for --angles; the sampler
add_executable(brdf-import brdf-import/brdf-import.cpp)
target_link_libraries(brdf-import PRIVATE BRDFImport)
set(BRDF_TOOLS brdf-opt brdf-emit brdf-eval brdf-check brdf-import)

if(BRDF_HAVE_RENDER)
  add_executable(brdf-render brdf-render/brdf-render.cpp)
  target_link_libraries(brdf-render PRIVATE BRDFDriver BRDFRender BRDFMeasured)
  list(APPEND BRDF_TOOLS brdf-render)
endif()

if(BRDF_HAVE_PLOT)
  add_executable(brdf-plot brdf-plot/brdf-plot.cpp)
  target_link_libraries(brdf-plot PRIVATE BRDFDriver BRDFPlot BRDFMeasured)
  add_executable(brdf-bench brdf-bench/brdf-bench.cpp)
  target_link_libraries(brdf-bench PRIVATE BRDFBench BRDFPlot nlohmann_json::nlohmann_json)
  list(APPEND BRDF_TOOLS brdf-plot brdf-bench)
endif()

if(BRDF_HAVE_FIT)
  add_executable(brdf-fit brdf-fit/brdf-fit.cpp)
  target_link_libraries(brdf-fit PRIVATE BRDFFit BRDFImport ${BRDF_FMT} nlohmann_json::nlohmann_json)
  if(TARGET BRDFFitReport)
    target_link_libraries(brdf-fit PRIVATE BRDFFitReport)
    target_compile_definitions(brdf-fit PRIVATE BRDF_HAVE_FIT_REPORT)
  endif()
  list(APPEND BRDF_TOOLS brdf-fit)
endif()

if(BRDF_HAVE_STUDIO)
  add_subdirectory(brdf-studio)
  list(APPEND BRDF_TOOLS brdf-studio)
endif()

add_executable(brdf-check brdf-check/brdf-check.cpp)
target_link_libraries(brdf-check PRIVATE BRDFDriver BRDFCheck nlohmann_json::nlohmann_json)

# The compiler's own tools, static where the platform allows (top-level
# CMakeLists.txt); the ones that load OpenGL, cairo or Qt stay dynamic.
if(BRDF_STATIC_TOOLS)
  foreach(tool brdf-opt brdf-emit brdf-eval brdf-check brdf-import)
    target_link_options(${tool} PRIVATE -static)
  endforeach()
endif()

set(BRDF_TOOLS ${BRDF_TOOLS} PARENT_SCOPE)
