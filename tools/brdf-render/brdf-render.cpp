// brdf-render: a lit mesh under a point light, shaded by a BRDF, to a PNG,
// on OpenGL (the generated GLSL, run as brdf-emit writes it) or on the CPU
// (the interpreter). The seed paper's Figure 2. See docs/tools/brdf-render.md.
#include "brdf/ModuleLoader.h"
#include "brdf/Render.h"
#include "brdf/ToolSupport.h"
#include <charconv>
#include <iostream>

using namespace brdf;

static const char *kUsage =
    "usage: brdf-render [--backend=gl|cpu] [--mesh=sphere|torus|PATH.obj] [--size=W[xH]] [--light=x,y,z]\n"
    "                   [--light-intensity=I] [--camera=x,y,z] [--param NAME=VALUE]... [--exposure=E]\n"
    "                   [--gamma=G|srgb] [--rotation=w,x,y,z] [--background=black|grey|r,g,b]\n"
    "                   [-O...] INPUT -o OUT.png\n"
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
    "  -o OUT.png|OUT.pfm    the image (required): 8-bit sRGB PNG, or linear float PFM;\n"
    "                        written only when the run succeeds\n";

static bool parseFloats(const std::string &text, std::vector<float> &out) {
  out.clear();
  size_t start = 0;
  while (start <= text.size()) {
    size_t comma = text.find(',', start);
    std::string piece = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    float v;
    auto r = std::from_chars(piece.data(), piece.data() + piece.size(), v);
    if (r.ec != std::errc() || r.ptr != piece.data() + piece.size())
      return false;
    out.push_back(v);
    if (comma == std::string::npos)
      break;
    start = comma + 1;
  }
  return true;
}

static int toolMain(int argc, char **argv) {
  std::vector<OptionSpec> specs = pipelineOptionSpecs();
  for (const char *name : {"-o", "--backend", "--mesh", "--size", "--light", "--light-intensity", "--camera",
                           "--exposure", "--gamma", "--rotation", "--background"})
    specs.push_back({name, true});
  specs.push_back({"--param", true, true});
  addInfoOptionSpecs(specs);
  CommandLine cl(specs);
  if (std::string error = cl.parse(argc, argv); !error.empty())
    return fail("brdf-render", error);
  if (handleInfoOptions(cl, "brdf-render", std::string(kUsage) + pipelineOptionHelp()))
    return 0;
  if (cl.positional().size() != 1)
    return fail("brdf-render", cl.positional().empty() ? "no input file (see --help)" : "more than one input file");
  auto output = cl.value("-o");
  if (!output)
    return fail("brdf-render", "give the image's file with -o OUT.png");

  RenderSettings settings;
  std::vector<float> v;
  if (auto size = cl.value("--size")) {
    size_t x = size->find('x');
    if (!parseFloats(x == std::string::npos ? *size : size->substr(0, x), v) || v.size() != 1 || v[0] < 1 ||
        v[0] > 8192)
      return fail("brdf-render", "--size is W or WxH, each 1 to 8192");
    settings.width = settings.height = unsigned(v[0]);
    if (x != std::string::npos) {
      if (!parseFloats(size->substr(x + 1), v) || v.size() != 1 || v[0] < 1 || v[0] > 8192)
        return fail("brdf-render", "--size is W or WxH, each 1 to 8192");
      settings.height = unsigned(v[0]);
    }
  }
  for (auto [name, target] : {std::pair{"--light", &settings.light}, std::pair{"--camera", &settings.camera}})
    if (auto text = cl.value(name)) {
      if (!parseFloats(*text, v) || v.size() != 3)
        return fail("brdf-render", std::string(name) + " takes x,y,z");
      *target = {v[0], v[1], v[2]};
    }
  for (auto [name, target] : {std::pair{"--light-intensity", &settings.lightIntensity},
                              std::pair{"--exposure", &settings.exposure}})
    if (auto text = cl.value(name)) {
      if (!parseFloats(*text, v) || v.size() != 1)
        return fail("brdf-render", std::string(name) + " takes a number");
      *target = v[0];
    }
  if (auto gamma = cl.value("--gamma")) {
    if (*gamma == "srgb")
      settings.gamma = 0;
    else if (!parseFloats(*gamma, v) || v.size() != 1 || !(v[0] > 0))
      return fail("brdf-render", "--gamma takes a positive number or srgb");
    else
      settings.gamma = v[0];
  }
  if (auto text = cl.value("--rotation")) {
    if (!parseFloats(*text, v) || v.size() != 4 || !(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3] > 0))
      return fail("brdf-render", "--rotation takes a quaternion w,x,y,z, not all zero");
    settings.rotation = {v[0], v[1], v[2], v[3]};
  }
  if (auto text = cl.value("--background")) {
    if (*text == "black")
      settings.background = {0, 0, 0};
    else if (*text == "grey" || *text == "gray")
      settings.background.fill(kNeutralGreyBackground);
    else if (!parseFloats(*text, v) || v.size() != 3)
      return fail("brdf-render", "--background takes black, grey or a linear r,g,b");
    else
      settings.background = {v[0], v[1], v[2]};
  }
  if (settings.camera[0] == 0 && settings.camera[1] == 0 && settings.camera[2] == 0)
    return fail("brdf-render", "the camera cannot sit at the origin, where it looks");

  Mesh mesh;
  std::string meshName = cl.value("--mesh").value_or("sphere");
  if (meshName == "sphere")
    mesh = makeSphere();
  else if (meshName == "torus")
    mesh = makeTorus();
  else if (std::string error = loadObj(meshName, mesh); !error.empty())
    return fail("brdf-render", error);

  LoadedModule m = loadModule(cl.positional()[0], std::cerr);
  if (!m.function)
    return 1;
  if (std::string error = runPipelineFromCommandLine(cl, *m.function); !error.empty())
    return fail("brdf-render", error);
  settings.params = defaultParamValues(*m.function);
  if (settings.lightIntensity < 0)
    settings.lightIntensity = m.function->cosineIncluded ? 1.0f : 3.14159265f;
  if (std::string error = applyParamOverrides(*m.function, cl.values("--param"), settings.params); !error.empty())
    return fail("brdf-render", error);

  std::string backend = cl.value("--backend").value_or("gl");
  LinearImage image;
  std::string error;
  if (backend == "gl")
    error = renderWithGl(*m.function, mesh, settings, image);
  else if (backend == "cpu") {
    if (settings.width * settings.height > 512 * 512)
      settings.progress = [](double done) {
        std::cerr << "\rbrdf-render: " << int(done * 100) << "%" << (done >= 1 ? "\n" : "") << std::flush;
      };
    error = renderWithCpu(*m.function, mesh, settings, image);
  } else
    return fail("brdf-render", "unknown backend '" + backend + "'; use gl or cpu");
  if (!error.empty())
    return fail("brdf-render", error);
  bool pfm = output->size() > 4 && output->substr(output->size() - 4) == ".pfm";
  std::string e = pfm ? writePfm(*output, image, settings)
                      : writePng(*output, image.width, image.height, toneMap(image, settings));
  if (!e.empty())
    return fail("brdf-render", e);
  return 0;
}

int main(int argc, char **argv) { return runTool("brdf-render", argc, argv, toolMain); }
