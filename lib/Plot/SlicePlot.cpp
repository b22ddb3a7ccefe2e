// The image slice (brdf/Plot.h): f_r over theta_h x theta_d at one phi_d,
// the view of a BRDF that measured data (MERL) are usually shown in, where
// a specular peak is a band at small theta_h, Fresnel a rise toward
// theta_d = 90 and retro-reflection the corner at large theta_d.
#include "brdf/Albedo.h"
#include "brdf/Plot.h"
#include "CairoSupport.h"
#include <algorithm>
#include <cstdint>
#include <cstdint>
#include <cmath>
#include <numbers>

namespace brdf {
using namespace plot;

namespace {
constexpr double kDegree = std::numbers::pi / 180;

// matplotlib's viridis at tenths, interpolated: perceptually uniform and
// readable in grey.
std::array<double, 3> viridis(double t) {
  static const double stops[11][3] = {
      {0.267, 0.005, 0.329}, {0.283, 0.141, 0.458}, {0.254, 0.265, 0.530}, {0.207, 0.372, 0.553},
      {0.164, 0.471, 0.558}, {0.128, 0.567, 0.551}, {0.135, 0.659, 0.518}, {0.267, 0.749, 0.441},
      {0.478, 0.821, 0.318}, {0.741, 0.873, 0.150}, {0.993, 0.906, 0.144}};
  t = std::clamp(t, 0.0, 1.0) * 10;
  unsigned k = std::min(9u, unsigned(t));
  double f = t - k;
  return {stops[k][0] + f * (stops[k + 1][0] - stops[k][0]), stops[k][1] + f * (stops[k + 1][1] - stops[k][1]),
          stops[k][2] + f * (stops[k + 1][2] - stops[k][2])};
}

// The colour scale: four decades, up to the 99th percentile of every
// panel's values rounded up to a power of ten. Not the largest value: the
// few cells at grazing theta_d where a microfacet BRDF's 1/(N.I N.O)
// grows without bound would darken all the rest; values above the scale
// take its top colour.
std::pair<double, double> logRange(const std::vector<SliceImage> &slices) {
  std::vector<double> values;
  for (const SliceImage &s : slices)
    for (double v : s.value)
      if (std::isfinite(v) && v > 0)
        values.push_back(v);
  if (values.empty())
    return {1e-4, 1};
  auto at = values.begin() + std::ptrdiff_t(0.99 * double(values.size() - 1));
  std::nth_element(values.begin(), at, values.end());
  double top = std::pow(10.0, std::ceil(std::log10(*at)));
  return {top * 1e-4, top};
}
} // namespace

std::pair<Vec3d, Vec3d> halfDifferenceDirections(double thetaH, double thetaD, double phiD) {
  double th = thetaH * kDegree, td = thetaD * kDegree, pd = phiD * kDegree;
  // D in H's frame, then H's frame turned by theta_h about the bitangent (y).
  Vec3d d{std::sin(td) * std::cos(pd), std::sin(td) * std::sin(pd), std::cos(td)};
  Vec3d h{std::sin(th), 0, std::cos(th)};
  Vec3d i{std::cos(th) * d[0] + std::sin(th) * d[2], d[1], -std::sin(th) * d[0] + std::cos(th) * d[2]};
  double ih = i[0] * h[0] + i[1] * h[1] + i[2] * h[2];
  Vec3d o{2 * ih * h[0] - i[0], 2 * ih * h[1] - i[1], 2 * ih * h[2] - i[2]};
  return {i, o};
}

std::vector<SliceImage> sampleSlices(const std::vector<PlotInput> &inputs, const PlotSettings &s) {
  std::vector<SliceImage> out;
  constexpr unsigned n = SliceImage::kCells;
  for (const PlotInput &in : inputs) {
    std::optional<Interpreter<double>> interp;
    if (in.function)
      interp.emplace(*in.function);
    SliceImage image{in.label, std::vector<double>(n * n, NAN)};
    for (unsigned row = 0; row < n; ++row)
      for (unsigned column = 0; column < n; ++column) {
        auto [wi, wo] = halfDifferenceDirections(column + 0.5, row + 0.5, s.phiDDegrees);
        // At or below the horizon (a cell centred on it, such as theta_h +
        // theta_d = 90 at phi_d = 0, computes a cosine of +-1e-17): undefined.
        if (wi[2] <= 1e-12 || wo[2] <= 1e-12)
          continue;
        if (in.measured) {
          Vec3d m = in.measured(wi, wo);
          image.value[row * n + column] = m[0] < 0 || m[1] < 0 || m[2] < 0 ? NAN : rec709Luminance(m);
          continue;
        }
        double v = rec709Luminance(interp->evaluate(wi, wo, in.params));
        image.value[row * n + column] = in.function->cosineIncluded ? v / wi[2] : v;
      }
    out.push_back(std::move(image));
  }
  return out;
}

std::string sliceCsv(const std::vector<SliceImage> &slices) {
  std::string out = "curve,theta_h,theta_d,value\n";
  char line[256];
  for (const SliceImage &s : slices)
    for (unsigned row = 0; row < SliceImage::kCells; ++row)
      for (unsigned column = 0; column < SliceImage::kCells; ++column) {
        std::snprintf(line, sizeof line, "%s,%.1f,%.1f,%.17g\n", s.label.c_str(), column + 0.5, row + 0.5,
                      s.at(column, row));
        out += line;
      }
  return out;
}

namespace {
// The drawing's frame: the title above, the axis labels below, the colour
// bar at the right.
constexpr double kTop = 64, kBelow = 50, kBar = 90, kGap = 60;
} // namespace

SlicePanel slicePanel(const PlotSettings &s, size_t count, size_t k) {
  double n = double(std::max<size_t>(count, 1));
  double side = std::min(double(s.height) - kBelow - kTop, (double(s.width) - kBar - kGap * n) / n);
  return {kGap + double(k) * (side + kGap), kTop, side};
}

std::optional<SliceCell> sliceCellAt(const PlotSettings &s, size_t count, double x, double y) {
  for (size_t k = 0; k < count; ++k) {
    SlicePanel p = slicePanel(s, count, k);
    double u = (x - p.left) / p.side, v = 1 - (y - p.top) / p.side; // theta_d = 0 at the bottom
    if (u >= 0 && u < 1 && v >= 0 && v < 1)
      return SliceCell{k, unsigned(u * SliceImage::kCells), unsigned(v * SliceImage::kCells)};
  }
  return std::nullopt;
}

Status drawSlices(const std::vector<SliceImage> &slices, const PlotSettings &s, const std::string &path) {
  auto [low, high] = logRange(slices);
  return drawToFile(path, s.width, s.height, [&](cairo_t *cr) {
    double W = s.width, bar = kBar;
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_source_rgb(cr, 0, 0, 0);
    // The title at 15 points, smaller where the plot is too narrow for it.
    std::string title = "f_r (luminance, log scale) over theta_h x theta_d, phi_d = " + number(s.phiDDegrees) + " deg";
    cairo_text_extents_t extents;
    cairo_set_font_size(cr, 15);
    cairo_text_extents(cr, title.c_str(), &extents);
    if (extents.width > W - 20)
      cairo_set_font_size(cr, 15 * (W - 20) / extents.width);
    text(cr, W / 2, 22, title, 0.5, 0.5);
    cairo_set_font_size(cr, 12);
    // Square panels side by side, as large as fit, then the colour bar.
    constexpr int n = int(SliceImage::kCells);
    double top = kTop, side = slicePanel(s, slices.size(), 0).side;
    for (size_t k = 0; k < slices.size(); ++k) {
      double left = slicePanel(s, slices.size(), k).left;
      // One pixel a cell, theta_d = 0 at the bottom, scaled up with no
      // smoothing: each cell is one flat square, with no seams.
      cairo_surface_t *cells = cairo_image_surface_create(CAIRO_FORMAT_RGB24, n, n);
      cairo_surface_flush(cells);
      unsigned char *data = cairo_image_surface_get_data(cells);
      int stride = cairo_image_surface_get_stride(cells);
      for (int row = 0; row < n; ++row)
        for (int column = 0; column < n; ++column) {
          double v = slices[k].at(unsigned(column), unsigned(row));
          std::array<double, 3> c = {0.6, 0.6, 0.6}; // undefined: at or below the horizon
          if (std::isfinite(v))
            c = viridis((std::log10(std::max(v, low)) - std::log10(low)) / (std::log10(high) - std::log10(low)));
          auto *pixel = reinterpret_cast<uint32_t *>(data + (n - 1 - row) * stride) + column;
          *pixel = uint32_t(std::lround(c[0] * 255)) << 16 | uint32_t(std::lround(c[1] * 255)) << 8 |
                   uint32_t(std::lround(c[2] * 255));
        }
      cairo_surface_mark_dirty(cells);
      cairo_save(cr);
      cairo_translate(cr, left, top);
      cairo_scale(cr, side / n, side / n);
      cairo_set_source_surface(cr, cells, 0, 0);
      cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
      cairo_rectangle(cr, 0, 0, n, n);
      cairo_fill(cr);
      cairo_restore(cr);
      cairo_surface_destroy(cells);
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_set_line_width(cr, 1);
      cairo_rectangle(cr, left, top, side, side);
      cairo_stroke(cr);
      for (int a = 0; a <= 90; a += 30) {
        text(cr, left + side * a / 90, top + side + 14, number(a), 0.5, 0.5);
        text(cr, left - 6, top + side - side * a / 90, number(a), 1, 0.5);
      }
      text(cr, left + side / 2, top + side + 32, "theta_h (degrees)", 0.5, 0.5);
      text(cr, left + side / 2, top - 12, slices[k].label, 0.5, 0);
      cairo_save(cr);
      cairo_translate(cr, left - 34, top + side / 2);
      cairo_rotate(cr, -std::numbers::pi / 2);
      text(cr, 0, 0, "theta_d (degrees)", 0.5, 0.5);
      cairo_restore(cr);
    }
    // The colour bar: a decade a tick.
    double bx = W - bar + 10, bw = 18;
    for (int y = 0; y < int(side); ++y) {
      std::array<double, 3> c = viridis(1 - y / side);
      cairo_set_source_rgb(cr, c[0], c[1], c[2]);
      cairo_rectangle(cr, bx, top + y, bw, 1.5);
      cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_rectangle(cr, bx, top, bw, side);
    cairo_stroke(cr);
    for (int decade = 0; decade <= 4; ++decade)
      text(cr, bx + bw + 5, top + side - side * decade / 4, number(low * std::pow(10.0, decade)), 0, 0.5);
  });
}

} // namespace brdf
