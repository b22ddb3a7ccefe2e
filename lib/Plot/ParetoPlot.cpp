#include "brdf/OutputFile.h"
#include "brdf/ParetoPlot.h"
#include "CairoSupport.h"
#include <algorithm>

namespace brdf {
using namespace plot;

namespace {
constexpr double kErrorFloor = 1e-9;

// Indices of the points no other point beats on both time and error.
std::vector<size_t> paretoFront(const std::vector<ParetoPoint> &points) {
  std::vector<size_t> order(points.size());
  for (size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return points[a].seconds < points[b].seconds; });
  std::vector<size_t> front;
  double best = INFINITY;
  for (size_t i : order)
    if (std::max(points[i].error, kErrorFloor) < best) {
      best = std::max(points[i].error, kErrorFloor);
      front.push_back(i);
    }
  return front;
}
} // namespace

Expected<std::string> paretoPlotBytes(const std::vector<ParetoSeries> &series, const std::string &title,
                                      const std::string &path) {
  const unsigned W = 900, H = 620;
  double tmin = INFINITY, tmax = 0, emin = INFINITY, emax = 0;
  for (const ParetoSeries &s : series)
    for (const ParetoPoint &p : s.points) {
      tmin = std::min(tmin, p.seconds);
      tmax = std::max(tmax, p.seconds);
      emin = std::min(emin, std::max(p.error, kErrorFloor));
      emax = std::max(emax, std::max(p.error, kErrorFloor));
    }
  if (!(tmax > 0))
    return failure("nothing to plot");
  double x0 = std::floor(std::log10(tmin * 1e9)), x1 = std::ceil(std::log10(tmax * 1e9));
  double y0 = std::floor(std::log10(emin)), y1 = std::ceil(std::log10(emax));
  if (x1 <= x0)
    x1 = x0 + 1;
  if (y1 <= y0)
    y1 = y0 + 1;
  return drawToBytes(path, W, H, [&](cairo_t *cr) {
    double left = 80, right = W - 200, top = 50, bottom = H - 60;
    auto sx = [&](double seconds) { return left + (right - left) * (std::log10(seconds * 1e9) - x0) / (x1 - x0); };
    auto sy = [&](double error) {
      return bottom - (bottom - top) * (std::log10(std::max(error, kErrorFloor)) - y0) / (y1 - y0);
    };
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_font_size(cr, 15);
    text(cr, (left + right) / 2, 24, title, 0.5, 0.5);
    cairo_set_font_size(cr, 11);
    cairo_set_line_width(cr, 0.8);
    for (double e = x0; e <= x1; ++e) {
      cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
      cairo_move_to(cr, sx(std::pow(10, e) * 1e-9), top);
      cairo_line_to(cr, sx(std::pow(10, e) * 1e-9), bottom);
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
      text(cr, sx(std::pow(10, e) * 1e-9), bottom + 16, number(std::pow(10, e)) + " ns", 0.5, 0.5);
    }
    for (double e = y0; e <= y1; ++e) {
      cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
      cairo_move_to(cr, left, sy(std::pow(10, e)));
      cairo_line_to(cr, right, sy(std::pow(10, e)));
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
      text(cr, left - 8, sy(std::pow(10, e)), "1e" + number(e), 1, 0.5);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, (left + right) / 2, H - 20, "time per evaluation (log)", 0.5, 0.5);
    cairo_save(cr);
    cairo_translate(cr, 22, (top + bottom) / 2);
    cairo_rotate(cr, -M_PI / 2);
    text(cr, 0, 0, "max relative error (log)", 0.5, 0.5);
    cairo_restore(cr);
    for (size_t i = 0; i < series.size(); ++i) {
      const double *c = kColors[i % 6];
      const ParetoSeries &s = series[i];
      std::vector<size_t> front = paretoFront(s.points);
      cairo_set_source_rgb(cr, c[0], c[1], c[2]);
      cairo_set_line_width(cr, 1.8);
      for (size_t k = 0; k < front.size(); ++k) {
        const ParetoPoint &p = s.points[front[k]];
        k ? cairo_line_to(cr, sx(p.seconds), sy(p.error)) : cairo_move_to(cr, sx(p.seconds), sy(p.error));
      }
      cairo_stroke(cr);
      for (size_t k = 0; k < s.points.size(); ++k) {
        const ParetoPoint &p = s.points[k];
        bool onFront = std::find(front.begin(), front.end(), k) != front.end();
        cairo_arc(cr, sx(p.seconds), sy(p.error), 3.5, 0, 2 * M_PI);
        onFront ? cairo_fill(cr) : cairo_stroke(cr);
        cairo_set_font_size(cr, 9);
        text(cr, sx(p.seconds) + 5, sy(p.error) - 6, p.label, 0, 0.5);
      }
      cairo_set_font_size(cr, 12);
      cairo_rectangle(cr, right + 20, top + 20 * double(i), 12, 12);
      cairo_fill(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      text(cr, right + 38, top + 20 * double(i) + 6, s.name, 0, 0.5);
    }
  });
}

Status drawParetoPlot(const std::vector<ParetoSeries> &series, const std::string &title, const std::string &path) {
  Expected<std::string> bytes = paretoPlotBytes(series, title, path);
  if (!bytes)
    return forward(bytes);
  return writeFileAtomically(path, *bytes);
}

} // namespace brdf
