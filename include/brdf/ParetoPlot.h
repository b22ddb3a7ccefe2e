// Run time against error: one series of points per BRDF (its variants),
// time on a log x axis, relative error on a log y axis; the points on each
// series' Pareto front are joined, the rest drawn as open circles.
#pragma once
#include "brdf/Expected.h"
#include <string>
#include <vector>

namespace brdf {

struct ParetoPoint {
  double seconds = 0; // per evaluation
  double error = 0;   // max relative error
  std::string label;  // the variant, written beside the point
};

struct ParetoSeries {
  std::string name;
  std::vector<ParetoPoint> points;
};

// SVG or PNG by the extension; errors below 1e-9 are drawn at 1e-9.
Status drawParetoPlot(const std::vector<ParetoSeries> &series, const std::string &title, const std::string &path);
// The plot as drawParetoPlot would write it to a file named `path` (.svg or
// .png), in memory: for a set of files written all or nothing.
Expected<std::string> paretoPlotBytes(const std::vector<ParetoSeries> &series, const std::string &title,
                                      const std::string &path);

} // namespace brdf
