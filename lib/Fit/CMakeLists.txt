# Measured reflectance (MERL tables, CSV samples), which the renderer and
# the plots read too; and the fit, where Ceres Solver is found.
add_library(BRDFMeasured STATIC MeasuredData.cpp)
target_link_libraries(BRDFMeasured PUBLIC BRDFEval BRDFIR)
if(BRDF_HAVE_FIT)
  add_library(BRDFFit STATIC Fit.cpp CompiledModel.cpp)
  target_link_libraries(BRDFFit PUBLIC BRDFMeasured BRDFDriver PRIVATE BRDFTargets BRDFTransforms Ceres::ceres
                        ${BRDF_FMT} ${CMAKE_DL_LIBS})
endif()
# brdf-fit --report: plots and spheres, where the plot and render parts are built.
if(BRDF_HAVE_FIT AND BRDF_HAVE_PLOT AND BRDF_HAVE_RENDER)
  add_library(BRDFFitReport STATIC FitReport.cpp)
  target_link_libraries(BRDFFitReport PUBLIC BRDFFit PRIVATE BRDFPlot BRDFRender ${BRDF_FMT})
endif()
