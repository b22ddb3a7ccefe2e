// The 3D lobe (brdf/Plot.h): for one incident direction, the BRDF times
// the incident cosine as a radial surface over the outgoing hemisphere,
// BRDF Explorer's 3D plot. Drawn by cairo with the painter's algorithm:
// the grid's quads far to near, each shaded by its facing and coloured by
// its radius.
#include "brdf/Plot.h"
#include "brdf/Albedo.h"
#include "brdf/StressSet.h"
#include "CairoSupport.h"
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace brdf {
using namespace plot;

namespace {
constexpr double kDegree = std::numbers::pi / 180;

double dot(const Vec3d &a, const Vec3d &b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3d cross(const Vec3d &a, const Vec3d &b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3d scaled(const Vec3d &v, double s) { return {v[0] * s, v[1] * s, v[2] * s}; }

Vec3d outgoing(unsigned t, unsigned p) {
  return directionAt(2.0 * t, 360.0 * p / LobeSurface::kPhi);
}

// The camera: orthographic, from (azimuth, elevation), z up.
struct View {
  Vec3d eye, right, up;
  View(double azimuth, double elevation) {
    double a = azimuth * kDegree, e = elevation * kDegree;
    eye = {std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)};
    right = {-std::sin(a), std::cos(a), 0};
    up = cross(eye, right);
  }
};
} // namespace

std::vector<LobeSurface> sampleLobes(const std::vector<PlotInput> &inputs, const PlotSettings &s) {
  std::vector<LobeSurface> out;
  Vec3d wi = directionAt(s.thetaIncidentDegrees, 180);
  for (const PlotInput &in : inputs) {
    Interpreter<double> interp(*in.function);
    LobeSurface lobe{in.label, wi, {}};
    lobe.radius.reserve((LobeSurface::kTheta + 1) * LobeSurface::kPhi);
    for (unsigned t = 0; t <= LobeSurface::kTheta; ++t)
      for (unsigned p = 0; p < LobeSurface::kPhi; ++p) {
        double v = rec709Luminance(interp.evaluate(wi, outgoing(t, p), in.params));
        double r = in.function->cosineIncluded ? v : v * wi[2];
        lobe.radius.push_back(std::isfinite(r) ? std::max(r, 0.0) : 0.0); // a NaN or negative value: no surface
      }
    out.push_back(std::move(lobe));
  }
  return out;
}

std::string lobeCsv(const std::vector<LobeSurface> &lobes) {
  std::string out = "curve,theta_o,phi_o,radius\n";
  char line[256];
  for (const LobeSurface &l : lobes)
    for (unsigned t = 0; t <= LobeSurface::kTheta; ++t)
      for (unsigned p = 0; p < LobeSurface::kPhi; ++p) {
        std::snprintf(line, sizeof line, "%s,%g,%g,%.17g\n", l.label.c_str(), 2.0 * t, 360.0 * p / LobeSurface::kPhi,
                      l.at(t, p));
        out += line;
      }
  return out;
}

Status drawLobes(const std::vector<LobeSurface> &lobes, const PlotSettings &s, const std::string &path) {
  View view(s.viewAzimuthDegrees, s.viewElevationDegrees);
  return drawToFile(path, s.width, s.height, [&](cairo_t *cr) {
    double W = s.width, H = s.height, top = 56, bottom = H - 30, gap = 20;
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_source_rgb(cr, 0, 0, 0);
    std::string title = "f_r cos theta_i over the outgoing hemisphere, theta_i = " + number(s.thetaIncidentDegrees) +
                        " deg";
    cairo_text_extents_t extents;
    cairo_set_font_size(cr, 15);
    cairo_text_extents(cr, title.c_str(), &extents);
    if (extents.width > W - 20)
      cairo_set_font_size(cr, 15 * (W - 20) / extents.width);
    text(cr, W / 2, 22, title, 0.5, 0.5);
    cairo_set_font_size(cr, 12);
    double count = double(lobes.size()), side = std::min(bottom - top, (W - gap * (count + 1)) / count);
    for (size_t k = 0; k < lobes.size(); ++k) {
      const LobeSurface &lobe = lobes[k];
      // The scale: the largest radius above the horizon row. At theta_o =
      // 90 an unguarded Ward or microfacet formula grows without bound
      // (1/cos theta_o), which would shrink the lobe to a point; where the
      // horizon row is larger, the surface stops at 88 degrees, and the
      // panel says so.
      auto horizon = lobe.radius.begin() + std::ptrdiff_t(LobeSurface::kTheta * LobeSurface::kPhi);
      double largest = *std::max_element(lobe.radius.begin(), horizon);
      if (!(largest > 0))
        largest = 1;
      bool clipped = *std::max_element(horizon, lobe.radius.end()) > largest;
      auto radius = [&](unsigned t, unsigned p) { return std::min(lobe.at(t, p % LobeSurface::kPhi), largest); };
      // The panel: the lobe's largest radius fills 42% of it, the origin
      // a little below the centre.
      double cx = gap + k * (side + gap) + side / 2, cy = top + side * 0.62, scale = 0.42 * side / largest;
      auto project = [&](const Vec3d &p) {
        return std::pair{cx + scale * dot(p, view.right), cy - scale * dot(p, view.up)};
      };
      cairo_set_source_rgb(cr, 0, 0, 0);
      text(cr, cx, top - 12, lobe.label, 0.5, 0);
      // The tangent plane's disc at the largest radius, and its rim.
      cairo_set_line_width(cr, 1);
      for (int step = 0; step <= 72; ++step) {
        double a = step * 5 * kDegree;
        auto [x, y] = project({largest * std::cos(a), largest * std::sin(a), 0});
        step ? cairo_line_to(cr, x, y) : cairo_move_to(cr, x, y);
      }
      cairo_set_source_rgb(cr, 0.93, 0.93, 0.93);
      cairo_fill_preserve(cr);
      cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
      cairo_stroke(cr);
      // The quads, far to near.
      struct Quad {
        double depth;
        std::array<Vec3d, 4> corners;
        double radius;
      };
      std::vector<Quad> quads;
      auto point = [&](unsigned t, unsigned p) { return scaled(outgoing(t, p % LobeSurface::kPhi), radius(t, p)); };
      for (unsigned t = 0; t + (clipped ? 1 : 0) < LobeSurface::kTheta; ++t)
        for (unsigned p = 0; p < LobeSurface::kPhi; ++p) {
          Quad q{0, {point(t, p), point(t, p + 1), point(t + 1, p + 1), point(t + 1, p)}, 0};
          for (const Vec3d &c : q.corners)
            q.depth += dot(c, view.eye) / 4;
          q.radius = (radius(t, p) + radius(t, p + 1) + radius(t + 1, p) + radius(t + 1, p + 1)) / 4;
          quads.push_back(q);
        }
      std::sort(quads.begin(), quads.end(), [](const Quad &a, const Quad &b) { return a.depth < b.depth; });
      for (const Quad &q : quads) {
        Vec3d a{q.corners[2][0] - q.corners[0][0], q.corners[2][1] - q.corners[0][1], q.corners[2][2] - q.corners[0][2]};
        Vec3d b{q.corners[3][0] - q.corners[1][0], q.corners[3][1] - q.corners[1][1], q.corners[3][2] - q.corners[1][2]};
        Vec3d n = cross(a, b);
        double length = std::sqrt(dot(n, n));
        double facing = length > 0 ? std::fabs(dot(n, view.eye)) / length : 1;
        double t = std::clamp(q.radius / largest, 0.0, 1.0), shade = 0.45 + 0.55 * facing;
        // From a light blue at the origin to a deep orange at the peak.
        std::array<double, 3> c = {0.55 + 0.4 * t, 0.7 - 0.25 * t, 0.95 - 0.75 * t};
        for (int corner = 0; corner < 4; ++corner) {
          auto [x, y] = project(q.corners[size_t(corner)]);
          corner ? cairo_line_to(cr, x, y) : cairo_move_to(cr, x, y);
        }
        cairo_close_path(cr);
        cairo_set_source_rgb(cr, c[0] * shade, c[1] * shade, c[2] * shade);
        cairo_fill_preserve(cr);
        cairo_set_source_rgba(cr, 0, 0, 0, 0.12);
        cairo_set_line_width(cr, 0.5);
        cairo_stroke(cr);
      }
      // N and the incident direction, from the origin.
      auto arrow = [&](const Vec3d &d, const char *name, double r, double g, double b) {
        auto [x0, y0] = project({0, 0, 0});
        auto [x1, y1] = project(scaled(d, 1.15 * largest));
        cairo_set_source_rgb(cr, r, g, b);
        cairo_set_line_width(cr, 2);
        cairo_move_to(cr, x0, y0);
        cairo_line_to(cr, x1, y1);
        cairo_stroke(cr);
        cairo_arc(cr, x1, y1, 3, 0, 2 * std::numbers::pi);
        cairo_fill(cr);
        text(cr, x1 + 6, y1 - 4, name, 0, 0.5);
      };
      arrow({0, 0, 1}, "N", 0.35, 0.35, 0.35);
      arrow(lobe.incident, "I", 0.85, 0.1, 0.1);
      cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
      text(cr, cx, top + side - 18, "largest radius " + number(largest), 0.5, 0);
      if (clipped)
        text(cr, cx, top + side - 2, "(more at the horizon: drawn to 88 deg)", 0.5, 0);
    }
  });
}

} // namespace brdf
