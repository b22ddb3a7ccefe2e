#include "brdf/Plot.h"
#include "brdf/Albedo.h"
#include "brdf/Furnace.h"
#include <random>
#include "brdf/StressSet.h"
#include "CairoSupport.h"
#include "brdf/OutputFile.h"
#include <algorithm>
#include <cairo-svg.h>
#include <cairo.h>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace brdf {
using namespace plot;

namespace {
constexpr double kPi = std::numbers::pi;

// f_r, with the cosine divided out of an @cosine formula; a measured
// input's own value (negative, an invalid cell: not plotted).
double brdfValue(std::optional<Interpreter<double>> &interp, const PlotInput &in, const Vec3d &wi, const Vec3d &wo) {
  if (in.measured) {
    Vec3d m = in.measured(wi, wo);
    return m[0] < 0 || m[1] < 0 || m[2] < 0 ? NAN : rec709Luminance(m);
  }
  double v = rec709Luminance(interp->evaluate(wi, wo, in.params));
  return in.function->cosineIncluded ? (wi[2] > 0 ? v / wi[2] : 0) : v;
}
} // namespace

std::vector<PlotCurve> samplePlot(const std::vector<PlotInput> &inputs, const PlotSettings &s) {
  std::vector<PlotCurve> curves;
  if (s.kind == PlotKind::Furnace) {
    FurnaceOptions options;
    options.thetaDegrees.clear();
    for (int k = 0; k <= 89; k += 1)
      options.thetaDegrees.push_back(k);
    options.gridSide = std::max(2u, s.samples);
    for (const PlotInput &in : inputs)
      for (PlotCurve &c : furnaceCurves(runFurnace(*in.function, in.params, options))) {
        c.label = in.label + ", " + c.label;
        curves.push_back(std::move(c));
      }
    return curves;
  }
  if (s.kind == PlotKind::Sampling) {
    for (const PlotInput &in : inputs) {
      SamplingPlan plan = planSampling(*in.function);
      Sampler sampler(*in.function, plan);
      const double t = s.thetaOutgoingDegrees * kPi / 180;
      const Vec3d wo{std::sin(t), 0, std::cos(t)};
      std::vector<MixtureComponent> mixture = sampler.mixture(wo, in.params);
      // 1-degree bins; N = samples^2 * 50 directions (--samples 64: 204 800).
      const size_t n = size_t(std::max(2u, s.samples)) * s.samples * 50;
      std::vector<double> counts(90, 0);
      std::mt19937_64 rng(5);
      for (size_t k = 0; k < n; ++k) {
        Vec3d wi = sampler.sampleDirection(mixture, unitUniform(rng), unitUniform(rng), wo);
        if (wi[2] > 0 && sampler.pdf(mixture, wi, wo) > 0)
          counts[std::min(89, int(std::acos(std::min(1.0, wi[2])) * 180 / kPi))] += 1;
      }
      PlotCurve drawn, density;
      drawn.label = in.label + ": directions drawn";
      density.label = in.label + ": pdf";
      const double width = kPi / 180;
      for (int b = 0; b < 90; ++b) {
        drawn.x.push_back(b + 0.5);
        drawn.y.push_back(counts[b] / (double(n) * width));
        // The marginal density in theta: the integral of pdf sin(theta) over
        // phi, averaged over the bin (4 x 360 points).
        double sum = 0;
        for (int q = 0; q < 4; ++q) {
          double theta = (b + (q + 0.5) / 4) * width, st = std::sin(theta), ct = std::cos(theta);
          for (int k = 0; k < 360; ++k) {
            double phi = (k + 0.5) * 2 * kPi / 360;
            sum += sampler.pdf(mixture, {st * std::cos(phi), st * std::sin(phi), ct}, wo) * st * (2 * kPi / 360);
          }
        }
        density.x.push_back(b + 0.5);
        density.y.push_back(sum / 4);
      }
      curves.push_back(std::move(drawn));
      curves.push_back(std::move(density));
    }
    return curves;
  }
  for (const PlotInput &in : inputs) {
    std::optional<Interpreter<double>> interp;
    if (in.function)
      interp.emplace(*in.function);
    PlotCurve c;
    c.label = in.label;
    if (s.kind == PlotKind::Polar) {
      Vec3d wi = directionAt(s.thetaIncidentDegrees, 180); // light from the left
      for (int k = -89; k <= 89; ++k) {
        Vec3d wo = directionAt(std::fabs(k), k < 0 ? 180 : 0);
        c.x.push_back(k);
        c.y.push_back(brdfValue(interp, in, wi, wo));
      }
    } else if (s.kind == PlotKind::ThetaH) {
      for (int k = 0; k <= 89; ++k) {
        // theta_d = 0: I = O = H exactly.
        auto [wi, wo] = s.thetaDDegrees == 0 ? std::pair{directionAt(k, 0), directionAt(k, 0)}
                                             : halfDifferenceDirections(k, s.thetaDDegrees, s.phiDDegrees);
        c.x.push_back(k);
        c.y.push_back(wi[2] > 1e-12 && wo[2] > 1e-12 ? brdfValue(interp, in, wi, wo) : NAN);
      }
    } else {
      // The directional albedo of brdf-check (brdf/Albedo.h), in luminance.
      for (int k = 0; k <= 89; ++k) {
        AlbedoEstimate est = directionalAlbedo(*in.function, *interp, in.params, k, std::max(2u, s.samples));
        c.x.push_back(k);
        c.y.push_back(est.defined() ? est.luminance : NAN);
      }
    }
    curves.push_back(std::move(c));
  }
  return curves;
}

std::string plotCsv(const std::vector<PlotCurve> &curves) {
  std::string out = "curve,x,y\n";
  char line[256];
  for (const PlotCurve &c : curves)
    for (size_t i = 0; i < c.x.size(); ++i) {
      std::snprintf(line, sizeof line, "%s,%.17g,%.17g\n", c.label.c_str(), c.x[i], c.y[i]);
      out += line;
    }
  return out;
}

namespace {
// Each curve in its colour, through `place(x, y) -> (px, py)`, skipping
// non-finite values.
template <class Place> void strokeCurves(cairo_t *cr, const std::vector<PlotCurve> &curves, Place place) {
  for (size_t i = 0; i < curves.size(); ++i) {
    const double *col = kColors[i % 6];
    cairo_set_source_rgb(cr, col[0], col[1], col[2]);
    cairo_set_line_width(cr, 2);
    bool started = false;
    for (size_t k = 0; k < curves[i].x.size(); ++k) {
      if (!std::isfinite(curves[i].y[k]))
        continue;
      auto [px, py] = place(curves[i].x[k], curves[i].y[k]);
      started ? cairo_line_to(cr, px, py) : cairo_move_to(cr, px, py);
      started = true;
    }
    cairo_stroke(cr);
  }
}

void draw(cairo_t *cr, const std::vector<PlotCurve> &curves, const PlotSettings &s) {
  double W = s.width, H = s.height;
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 13);
  double ymax = 0;
  for (const PlotCurve &c : curves)
    for (double y : c.y)
      if (std::isfinite(y))
        ymax = std::max(ymax, y);
  if (ymax <= 0)
    ymax = 1;
  bool logScale = s.kind == PlotKind::ThetaH;
  ymax = logScale ? std::pow(10.0, std::ceil(std::log10(ymax))) : niceCeiling(ymax);
  double ymin = logScale ? ymax * 1e-4 : 0;
  std::string title = !s.title.empty()            ? s.title
                      : s.kind == PlotKind::Polar   ? "BRDF in the plane of incidence, theta_i = " +
                                                        number(s.thetaIncidentDegrees) + " deg"
                      : s.kind == PlotKind::ThetaH ? "BRDF against theta_h (theta_d = " + number(s.thetaDDegrees) + " deg)"
                      : s.kind == PlotKind::Sampling
                          ? "Directions the sampler draws against its pdf, theta_o = " + number(s.thetaOutgoingDegrees) +
                                " deg"
                      : s.kind == PlotKind::Furnace
                          ? "White furnace: E(theta_o) per parameter set, with the BRDF's sampler"
                          : "Directional albedo (luminance) against theta_o";
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 15);
  text(cr, W / 2, 24, title, 0.5, 0.5);
  cairo_set_font_size(cr, 12);
  double left = 80, right = W - 30, top = 50, bottom = H - 60;
  if (s.kind == PlotKind::Polar) {
    // A half disc: theta_o from -90 (left) to 90 (right), radius = f_r.
    double cx = W / 2, cy = bottom, R = std::min((right - left) / 2, bottom - top);
    cairo_set_line_width(cr, 0.8);
    for (int ring = 1; ring <= 4; ++ring) {
      cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
      cairo_arc(cr, cx, cy, R * ring / 4, kPi, 2 * kPi);
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
      text(cr, cx + R * ring / 4, cy + 14, number(ymax * ring / 4), 0.5, 0.5);
    }
    for (int a = -90; a <= 90; a += 30) {
      double t = a * kPi / 180;
      cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
      cairo_move_to(cr, cx, cy);
      cairo_line_to(cr, cx + R * std::sin(t), cy - R * std::cos(t));
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
      text(cr, cx + (R + 14) * std::sin(t), cy - (R + 14) * std::cos(t), number(a) + "\u00b0", 0.5, 0.5);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, cx, H - 20, "f_r (luminance) against theta_o; the light comes from the left", 0.5, 0.5);
    strokeCurves(cr, curves, [&](double angle, double v) {
      double r = R * std::min(v, ymax) / ymax, t = angle * kPi / 180;
      return std::pair{cx + r * std::sin(t), cy - r * std::cos(t)};
    });
  } else {
    auto sx = [&](double x) { return left + (right - left) * x / 90; };
    auto sy = [&](double y) {
      double t = logScale ? (std::log10(std::max(y, ymin)) - std::log10(ymin)) / (std::log10(ymax) - std::log10(ymin))
                          : y / ymax;
      return bottom - (bottom - top) * t;
    };
    cairo_set_line_width(cr, 0.8);
    for (int a = 0; a <= 90; a += 15) {
      cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
      cairo_move_to(cr, sx(a), top);
      cairo_line_to(cr, sx(a), bottom);
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
      text(cr, sx(a), bottom + 16, number(a), 0.5, 0.5);
    }
    for (int k = 0; k <= 4; ++k) {
      double y = logScale ? ymin * std::pow(10.0, k) : ymax * k / 4;
      cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
      cairo_move_to(cr, left, sy(y));
      cairo_line_to(cr, right, sy(y));
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
      text(cr, left - 8, sy(y), number(y), 1, 0.5);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_rectangle(cr, left, top, right - left, bottom - top);
    cairo_stroke(cr);
    text(cr, (left + right) / 2, H - 20,
         s.kind == PlotKind::ThetaH     ? "theta_h (degrees)"
         : s.kind == PlotKind::Sampling ? "theta_i (degrees)"
                                        : "theta_o (degrees)",
         0.5, 0.5);
    cairo_save(cr);
    cairo_translate(cr, 16, (top + bottom) / 2);
    cairo_rotate(cr, -kPi / 2);
    text(cr, 0, 0,
         s.kind == PlotKind::ThetaH     ? "f_r (luminance, log scale)"
         : s.kind == PlotKind::Sampling ? "density in theta_i (per radian)"
                                        : "albedo",
         0.5, 0.5);
    cairo_restore(cr);
    strokeCurves(cr, curves, [&](double x, double v) { return std::pair{sx(x), std::clamp(sy(v), top, bottom)}; });
  }
  // The legend, top right.
  double lx = right - 210, ly = top + 6;
  cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
  cairo_rectangle(cr, lx, ly, 200, 20.0 * double(curves.size()) + 8);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  cairo_set_line_width(cr, 0.8);
  cairo_stroke(cr);
  for (size_t i = 0; i < curves.size(); ++i) {
    const double *col = kColors[i % 6];
    double y = ly + 14 + 20.0 * double(i);
    cairo_set_source_rgb(cr, col[0], col[1], col[2]);
    cairo_set_line_width(cr, 2.5);
    cairo_move_to(cr, lx + 8, y);
    cairo_line_to(cr, lx + 32, y);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, lx + 40, y, curves[i].label, 0, 0.4);
  }
}

cairo_status_t appendBytes(void *closure, const unsigned char *data, unsigned int length) {
  static_cast<std::string *>(closure)->append(reinterpret_cast<const char *>(data), length);
  return CAIRO_STATUS_SUCCESS;
}
} // namespace

Status plot::drawToFile(const std::string &path, unsigned width, unsigned height,
                        const std::function<void(cairo_t *)> &paint) {
  Expected<std::string> bytes = drawToBytes(path, width, height, paint);
  if (!bytes)
    return forward(bytes);
  return writeFileAtomically(path, *bytes);
}

Expected<std::string> plot::drawToBytes(const std::string &path, unsigned width, unsigned height,
                                        const std::function<void(cairo_t *)> &paint) {
  bool svg = path.size() >= 4 && path.substr(path.size() - 4) == ".svg";
  bool png = path.size() >= 4 && path.substr(path.size() - 4) == ".png";
  if (!svg && !png)
    return failure("the plot's file must end in .svg or .png");
  std::string bytes;
  cairo_surface_t *surface = svg ? cairo_svg_surface_create_for_stream(appendBytes, &bytes, width, height)
                                 : cairo_image_surface_create(CAIRO_FORMAT_ARGB32, int(width), int(height));
  cairo_t *cr = cairo_create(surface);
  paint(cr);
  cairo_destroy(cr);
  if (png)
    cairo_surface_write_to_png_stream(surface, appendBytes, &bytes);
  cairo_surface_finish(surface);
  cairo_status_t status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS)
    return failure(std::string("cairo: ") + cairo_status_to_string(status));
  return bytes;
}

Status drawPlot(const std::vector<PlotCurve> &curves, const PlotSettings &s, const std::string &path) {
  return drawToFile(path, s.width, s.height, [&](cairo_t *cr) { draw(cr, curves, s); });
}

Status plotToFile(const std::vector<PlotInput> &inputs, const PlotSettings &s, const std::string &path,
                  const std::string &dataPath) {
  // Sampled first, data written, then drawn: what failed is said, and no
  // file is left half written (writeFileAtomically).
  auto finish = [&](const std::string &csv, auto draw) -> Status {
    if (!dataPath.empty())
      if (Status written = writeFileAtomically(dataPath, csv); !written)
        return written;
    return draw();
  };
  for (const PlotInput &in : inputs)
    if (in.measured && s.kind != PlotKind::Polar && s.kind != PlotKind::ThetaH && s.kind != PlotKind::Slice)
      return failure("a measured table plots as polar, theta-h or slice, not as this kind");
  switch (s.kind) {
  case PlotKind::Slice: {
    std::vector<SliceImage> slices = sampleSlices(inputs, s);
    return finish(sliceCsv(slices), [&] { return drawSlices(slices, s, path); });
  }
  case PlotKind::Lobe3D: {
    std::vector<LobeSurface> lobes = sampleLobes(inputs, s);
    return finish(lobeCsv(lobes), [&] { return drawLobes(lobes, s, path); });
  }
  case PlotKind::Polar:
  case PlotKind::ThetaH:
  case PlotKind::Albedo:
  case PlotKind::Furnace:
  case PlotKind::Sampling:
    break;
  }
  std::vector<PlotCurve> curves = samplePlot(inputs, s);
  return finish(plotCsv(curves), [&] { return drawPlot(curves, s, path); });
}

Status plotSettingsFromCommandLine(const CommandLine &cl, PlotSettings &settings) {
  std::string kind = cl.value("--kind").value_or("polar");
  if (kind == "theta-h")
    settings.kind = PlotKind::ThetaH;
  else if (kind == "albedo")
    settings.kind = PlotKind::Albedo;
  else if (kind == "slice")
    settings.kind = PlotKind::Slice;
  else if (kind == "lobe3d")
    settings.kind = PlotKind::Lobe3D;
  else if (kind == "furnace")
    settings.kind = PlotKind::Furnace;
  else if (kind == "sampling")
    settings.kind = PlotKind::Sampling;
  else if (kind != "polar")
    return failure("unknown --kind '" + kind + "'; use polar, theta-h, albedo, furnace, sampling, slice or lobe3d");
  if (auto t = cl.value("--view")) {
    size_t comma = t->find(',');
    double &azimuth = settings.viewAzimuthDegrees, &elevation = settings.viewElevationDegrees;
    if (comma == std::string::npos || !parseNumber(t->substr(0, comma), azimuth) ||
        !parseNumber(t->substr(comma + 1), elevation) || std::fabs(azimuth) > 360 || elevation < -90 || elevation > 90)
      return failure("--view is AZIMUTH,ELEVATION in degrees (such as -60,25): azimuth -360 to 360, elevation -90 to 90");
  }
  if (auto t = cl.value("--phi-d"); t && !(parseNumber(*t, settings.phiDDegrees) && settings.phiDDegrees >= 0 &&
                                           settings.phiDDegrees <= 360))
    return failure("--phi-d is an angle in degrees, 0 to 360");
  if (auto t = cl.value("--theta-d");
      t && !(parseNumber(*t, settings.thetaDDegrees) && settings.thetaDDegrees >= 0 && settings.thetaDDegrees < 90))
    return failure("--theta-d is an angle in degrees, 0 to 89.99");
  double &theta = settings.thetaIncidentDegrees;
  if (auto t = cl.value("--theta-i"); t && !(parseNumber(*t, theta) && theta >= 0 && theta < 90))
    return failure("--theta-i is an angle in degrees, 0 to 89.99");
  double &thetaO = settings.thetaOutgoingDegrees;
  if (auto t = cl.value("--theta-o"); t && !(parseNumber(*t, thetaO) && thetaO >= 0 && thetaO < 90))
    return failure("--theta-o is an angle in degrees, 0 to 89.99");
  if (auto t = cl.value("--samples")) {
    double n;
    if (!parseNumber(*t, n) || n < 2 || n > 4096 || n != std::floor(n))
      return failure("--samples is a whole number from 2 to 4096");
    settings.samples = unsigned(n);
  }
  if (auto t = cl.value("--size")) {
    size_t x = t->find('x');
    double w, h;
    if (x == std::string::npos || !parseNumber(t->substr(0, x), w) || !parseNumber(t->substr(x + 1), h) || w < 200 ||
        h < 150 || w > 8192 || h > 8192)
      return failure("--size is WxH, from 200x150 to 8192x8192");
    settings.width = unsigned(w);
    settings.height = unsigned(h);
  }
  return {};
}

} // namespace brdf
