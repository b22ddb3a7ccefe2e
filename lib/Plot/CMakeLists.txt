# BRDF plots, drawn with cairo (SVG and PNG from the same drawing code).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(BRDFPlot STATIC Plot.cpp ParetoPlot.cpp)
target_link_libraries(BRDFPlot PUBLIC BRDFCheck BRDFEval BRDFSupport PkgConfig::CAIRO)
