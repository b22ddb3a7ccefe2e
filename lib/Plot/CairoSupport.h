// Drawing helpers the plots share (cairo): the palette, aligned text,
// axis numbers.
#pragma once
#include "brdf/Expected.h"
#include <cairo.h>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

namespace brdf::plot {
inline const double kColors[][3] = {{0.0, 0.35, 0.7}, {0.85, 0.33, 0.1}, {0.1, 0.6, 0.2}, {0.55, 0.2, 0.65},
                             {0.8, 0.6, 0.0}, {0.3, 0.3, 0.3}};

inline void text(cairo_t *cr, double x, double y, const std::string &s, double alignX, double alignY) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - e.width * alignX - e.x_bearing, y + e.height * alignY);
  cairo_show_text(cr, s.c_str());
  cairo_new_path(cr); // or the next arc starts with a line from here
}

// The smallest 1, 1.25, 1.5, 2, 2.5, 3, 4 or 5 times a power of ten at or above v: axis
// ends that read well.
inline double niceCeiling(double v) {
  double p = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 10.0})
    if (m * p >= v * (1 - 1e-12))
      return m * p;
  return 10 * p;
}

inline std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Paints an SVG or a PNG (by the extension) and writes it atomically.
Status drawToFile(const std::string &path, unsigned width, unsigned height,
                       const std::function<void(cairo_t *)> &paint);
// The same file's bytes, in memory (for outputs written all or nothing).
Expected<std::string> drawToBytes(const std::string &path, unsigned width, unsigned height,
                                  const std::function<void(cairo_t *)> &paint);

} // namespace brdf::plot
