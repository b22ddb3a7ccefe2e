// brdf-render: a lit mesh under a point light, shaded by a BRDF, to a PNG,
// on OpenGL (the generated GLSL, run as brdf-emit writes it) or on the CPU
// (the interpreter). The seed paper's Figure 2. See docs/tools/brdf-render.md.
#include "brdf/MeasuredData.h"
#include "brdf/ModuleLoader.h"
#include "brdf/RenderCommandLine.h"
#include "brdf/NumberFormat.h"
#include "brdf/ToolSupport.h"
#include <iostream>

using namespace brdf;

static const char *kUsage =
    "usage: brdf-render [--backend=gl|cpu] [--mesh=sphere|torus|PATH.obj] [--size=W[xH]] [--light=x,y,z]\n"
    "                   [--light-intensity=I] [--camera=x,y,z] [--param NAME=VALUE]... [--exposure=E]\n"
    "                   [--gamma=G|srgb] [--rotation=w,x,y,z] [--background=black|grey|r,g,b]\n"
    "                   [-O...] INPUT -o OUT.png\n"
    "       brdf-render --measured TABLE.binary [the same view options] -o OUT.png\n"
    "\n"
    "The pipeline is -O2 unless -O or -passes says otherwise (as brdf-studio's). A pixel\n"
    "that comes out NaN or infinite is written black, with a warning that gives the\n"
    "first one's position and directions.\n"
    "\n"
    "Renders a unit sphere (or an OBJ mesh) at the origin, seen from the camera, lit by a\n"
    "point light, with the BRDF of INPUT (.brdf or .bir), to an 8-bit PNG.\n"
    "\n"
    "options:\n"
    "  --backend=gl|cpu      gl (default): OSMesa OpenGL 3.3 core and the generated GLSL;\n"
    "                        cpu: a rasteriser shading with the interpreter\n"
    "  --mesh=sphere|torus|PATH  the built-in UV sphere (default), torus, or an OBJ file\n"
    "  --size=W[xH]          image size in pixels (default 256)\n"
    "  --light=x,y,z         world-space point light (default 2.5,3,4)\n"
    "  --light-intensity=I   its intensity (default pi for f_r, 1 for an @cosine file)\n"
    "  --camera=x,y,z        the eye, looking at the origin (default 0,0,3.2)\n"
    "  --param NAME=VALUE    set a parameter (a colour: NAME=r,g,b); repeatable\n"
    "  --exposure=E          multiply the radiance before encoding (default 1)\n"
    "  --gamma=G|srgb        encode with 1/G or the sRGB curve (default srgb)\n"
    "  --rotation=w,x,y,z    turn the mesh about the origin by a unit quaternion (default\n"
    "                        1,0,0,0); brdf-studio's arcball, as a number\n"
    "  --background=B        black (default), grey (linear 0.18, brdf-studio's), or a linear\n"
    "                        r,g,b where no triangle covers a pixel (PNG only)\n"
    "  --measured FILE       shade with a MERL table (.binary; docs/fitting.md) instead of\n"
    "                        a formula: nearest cell, invalid cells black; CPU backend\n"
    "  -o OUT.png|OUT.pfm    the image (required): 8-bit sRGB PNG, or linear float PFM;\n"
    "                        written only when the run succeeds\n";

// A NaN or infinite pixel is never written silently: how many, the first
// one, and the directions the CPU backend shades it with (a pixel it does
// not cover has none).
static void reportNonFinitePixels(const Function &f, const Mesh &mesh, RenderSettings settings,
                                  const LinearImage &image) {
  NonFinitePixels bad = findNonFinitePixels(image);
  if (bad.count == 0)
    return;
  std::optional<std::pair<Vec3d, Vec3d>> directions;
  settings.probePixel = {bad.x, bad.y};
  settings.probe = [&](const Vec3d &wi, const Vec3d &wo) { directions = {wi, wo}; };
  settings.progress = nullptr;
  LinearImage ignored;
  (void)renderWithCpu(f, mesh, settings, ignored);
  std::string where = "(" + std::to_string(bad.x) + ", " + std::to_string(bad.y) + ")";
  if (directions) {
    auto text = [](const Vec3d &v) {
      return formatShortest(v[0]) + " " + formatShortest(v[1]) + " " + formatShortest(v[2]);
    };
    where += ", at I = " + text(directions->first) + ", O = " + text(directions->second) +
             " in the local frame (brdf-eval reads these six numbers)";
  }
  std::cerr << "brdf-render: warning: " << bad.count << (bad.count == 1 ? " pixel is" : " pixels are")
            << " NaN or infinite, written as black; the first is " << where
            << "; brdf-check finds where the formula is undefined, and -O2's guards remove it\n";
}

static int toolMain(int argc, char **argv) {
  std::vector<OptionSpec> specs = pipelineOptionSpecs();
  for (const OptionSpec &spec : renderOptionSpecs())
    specs.push_back(spec);
  for (const char *name : {"-o", "--backend", "--mesh", "--measured"})
    specs.push_back({name, true});
  specs.push_back({"--param", true, true});
  int status;
  auto cl = parseToolCommandLine("brdf-render", argc, argv, specs, std::string(kUsage) + pipelineOptionHelp(), status);
  if (!cl)
    return status;
  auto measured = cl->value("--measured");
  std::string input, error;
  if (measured && !cl->positional().empty())
    error = "--measured renders a table instead of a formula: give one or the other";
  else if (measured && cl->value("--backend").value_or("cpu") != "cpu")
    error = "--measured renders on the CPU backend (--backend=cpu)";
  else if (!measured)
    error = singleInput(*cl, input).error();
  auto output = cl->value("-o");
  if (error.empty() && !output)
    error = "give the image's file with -o OUT.png";
  RenderSettings settings;
  Mesh mesh;
  if (error.empty())
    error = renderSettingsFromCommandLine(*cl, settings).error();
  if (error.empty())
    error = meshNamed(cl->value("--mesh").value_or("sphere"), mesh).error();
  if (!error.empty())
    return fail("brdf-render", error);

  bool pfm = output->size() > 4 && output->substr(output->size() - 4) == ".pfm";
  auto write = [&](const LinearImage &image) {
    return (pfm ? writePfm(*output, image, settings)
                : writePng(*output, image.width, image.height, toneMap(image, settings)));
  };
  if (measured) {
    Expected<MerlTable> table = MerlTable::read(*measured);
    if (!table)
      return fail("brdf-render", table.error());
    if (settings.lightIntensity < 0)
      settings.lightIntensity = 3.14159265f;
    LinearImage image;
    auto shade = [&](const Vec3d &wi, const Vec3d &wo) { return table->shade(wi, wo); };
    error = renderShadedWithCpu(shade, false, mesh, settings, image).error();
    if (error.empty())
      error = write(image).error();
    return error.empty() ? 0 : fail("brdf-render", error);
  }

  LoadedModule m = loadModule(input, std::cerr);
  if (!m.function)
    return 1;
  if (error = runPipelineFromCommandLine(*cl, *m.function, 2).error(); error.empty()) {
    settings.params = defaultParamValues(*m.function); // after --bind, which removes some
    error = applyParamOverrides(*m.function, cl->values("--param"), settings.params).error();
  }
  if (!error.empty())
    return fail("brdf-render", error);
  if (settings.lightIntensity < 0)
    settings.lightIntensity = m.function->cosineIncluded ? 1.0f : 3.14159265f;
  std::string backend = cl->value("--backend").value_or("gl");
  LinearImage image;
  if (backend == "gl")
    error = renderWithGl(*m.function, mesh, settings, image).error();
  else if (backend == "cpu") {
    if (settings.width * settings.height > 512 * 512)
      settings.progress = [](double done) { progressBar("brdf-render")(done, "shaded"); };
    error = renderWithCpu(*m.function, mesh, settings, image).error();
  } else
    error = "unknown backend '" + backend + "'; use gl or cpu";
  if (error.empty())
    reportNonFinitePixels(*m.function, mesh, settings, image);
  if (error.empty())
    error = write(image).error();
  return error.empty() ? 0 : fail("brdf-render", error);
}

int main(int argc, char **argv) { return runTool("brdf-render", argc, argv, toolMain); }
