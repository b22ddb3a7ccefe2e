#include "brdf/FitReport.h"
#include "brdf/OutputFile.h"
#include "brdf/Pipeline.h"
#include "brdf/Plot.h"
#include "brdf/Render.h"
#include "brdf/RenderCommandLine.h"
#include <fmt/format.h>
#include <filesystem>

namespace brdf {

namespace {
constexpr double kSliceThetaD[] = {1, 30, 60};
}

Status writeFitReport(const std::string &dir, const Function &model, const FitResult &fit, const MerlTable &table,
                      const std::string &tableName) {
  std::error_code made;
  std::filesystem::create_directories(dir, made);
  if (made)
    return failure(dir + ": cannot make the report's directory: " + made.message());
  auto measured = [&table](const Vec3d &wi, const Vec3d &wo) { return table.lookup(wi, wo); };

  // theta_h slices, measured and fitted, at each theta_d (phi_d = 90).
  PlotSettings settings;
  settings.kind = PlotKind::ThetaH;
  settings.title = "Measured (" + tableName + ") and fitted, against theta_h; phi_d = 90 deg";
  std::vector<PlotCurve> curves;
  for (double thetaD : kSliceThetaD) {
    settings.thetaDDegrees = thetaD;
    std::vector<PlotInput> inputs = {{nullptr, {}, "measured", measured}, {&model, fit.values, "fit", {}}};
    for (PlotCurve &c : samplePlot(inputs, settings)) {
      c.label += fmt::format(", theta_d = {:g}", thetaD);
      curves.push_back(std::move(c));
    }
  }
  if (Status drawn = drawPlot(curves, settings, dir + "/slices.png"); !drawn)
    return drawn;

  // The two spheres, on the CPU backend with brdf-render's defaults.
  Mesh sphere;
  if (Status made = meshNamed("sphere", sphere); !made)
    return made;
  RenderSettings view;
  view.lightIntensity = 3.14159265f;
  view.params = fit.values;
  LinearImage fitted, reference;
  if (Status rendered = renderWithCpu(model, sphere, view, fitted); !rendered)
    return rendered;
  auto shade = [&](const Vec3d &wi, const Vec3d &wo) { return table.shade(wi, wo); };
  if (Status rendered = renderShadedWithCpu(shade, false, sphere, view, reference); !rendered)
    return rendered;
  if (Status written = writePng(dir + "/fit.png", fitted.width, fitted.height, toneMap(fitted, view)); !written)
    return written;
  if (Status written = writePng(dir + "/measured.png", reference.width, reference.height, toneMap(reference, view));
      !written)
    return written;

  std::string values;
  for (unsigned index : fit.fitted) {
    const Vec3d &v = fit.values[index];
    values += "| `" + model.params[index].name + "` | " +
              (model.params[index].kind == ParamKind::Color ? fmt::format("{:.6g}, {:.6g}, {:.6g}", v[0], v[1], v[2])
                                                            : fmt::format("{:.6g}", v[0])) +
              " |\n";
  }
  std::string page = fmt::format(
      "# {} fitted to {}\n\n"
      "{} samples; residual RMS per channel {:.4g} {:.4g} {:.4g} (relative {:.4g} {:.4g} {:.4g}); "
      "best of {} starts ({}).\n\n| parameter | value |\n|---|---|\n{}\n"
      "| measured | fit |\n|---|---|\n| ![measured](measured.png) | ![fit](fit.png) |\n\n"
      "![theta_h slices](slices.png)\n",
      model.name, tableName, fit.samples, fit.rms[0], fit.rms[1], fit.rms[2], fit.relativeRms[0],
      fit.relativeRms[1], fit.relativeRms[2], fit.starts.size(), fit.starts[fit.best].termination, values);
  return writeFileAtomically(dir + "/report.md", page);
}

} // namespace brdf
