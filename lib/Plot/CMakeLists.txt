# BRDF plots, drawn with cairo (SVG and PNG from the same drawing code;
# found in cmake/OptionalComponents.cmake).
add_library(BRDFPlot STATIC Plot.cpp ParetoPlot.cpp SlicePlot.cpp LobePlot.cpp)
target_link_libraries(BRDFPlot PUBLIC BRDFCheck BRDFDriver BRDFEval BRDFSupport PkgConfig::CAIRO)
