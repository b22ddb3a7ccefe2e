#include "brdf/RenderCommandLine.h"

namespace brdf {

std::vector<OptionSpec> renderOptionSpecs() {
  std::vector<OptionSpec> specs;
  for (const char *name : {"--size", "--light", "--light-intensity", "--camera", "--exposure", "--gamma", "--rotation",
                           "--background"})
    specs.push_back({name, true});
  return specs;
}

namespace {

// `count` numbers separated by commas, or false.
bool numbers(const std::string &text, size_t count, std::vector<double> &v) {
  return parseNumberList(text, v) && v.size() == count;
}

Status sizeFromText(const std::string &text, RenderSettings &settings) {
  const char *error = "--size is W or WxH, each 1 to 8192";
  size_t x = text.find('x');
  double w, h;
  if (!parseNumber(text.substr(0, x), w) || !(w >= 1 && w <= 8192))
    return failure(error);
  h = w;
  if (x != std::string::npos && (!parseNumber(text.substr(x + 1), h) || !(h >= 1 && h <= 8192)))
    return failure(error);
  settings.width = unsigned(w);
  settings.height = unsigned(h);
  return {};
}

} // namespace

Status renderSettingsFromCommandLine(const CommandLine &cl, RenderSettings &settings) {
  std::vector<double> v;
  if (auto size = cl.value("--size"))
    if (Status status = sizeFromText(*size, settings); !status)
      return status;
  for (auto [name, target] : {std::pair{"--light", &settings.light}, std::pair{"--camera", &settings.camera}})
    if (auto text = cl.value(name)) {
      if (!numbers(*text, 3, v))
        return failure(std::string(name) + " takes x,y,z");
      *target = {float(v[0]), float(v[1]), float(v[2])};
    }
  for (auto [name, target] : {std::pair{"--light-intensity", &settings.lightIntensity},
                              std::pair{"--exposure", &settings.exposure}})
    if (auto text = cl.value(name)) {
      if (!numbers(*text, 1, v))
        return failure(std::string(name) + " takes a number");
      *target = float(v[0]);
    }
  if (auto gamma = cl.value("--gamma")) {
    if (*gamma == "srgb")
      settings.gamma = 0;
    else if (!numbers(*gamma, 1, v) || !(v[0] > 0))
      return failure("--gamma takes a positive number or srgb");
    else
      settings.gamma = float(v[0]);
  }
  if (auto text = cl.value("--rotation")) {
    if (!numbers(*text, 4, v) || !(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3] > 0))
      return failure("--rotation takes a quaternion w,x,y,z, not all zero");
    settings.rotation = {float(v[0]), float(v[1]), float(v[2]), float(v[3])};
  }
  if (auto text = cl.value("--background")) {
    if (*text == "black")
      settings.background = {0, 0, 0};
    else if (*text == "grey" || *text == "gray")
      settings.background.fill(kNeutralGreyBackground);
    else if (!numbers(*text, 3, v))
      return failure("--background takes black, grey or a linear r,g,b");
    else
      settings.background = {float(v[0]), float(v[1]), float(v[2])};
  }
  if (settings.camera[0] == 0 && settings.camera[1] == 0 && settings.camera[2] == 0)
    return failure("the camera cannot sit at the origin, where it looks");
  return {};
}

Status meshNamed(const std::string &name, Mesh &mesh) {
  if (name == "sphere")
    mesh = makeSphere();
  else if (name == "torus")
    mesh = makeTorus();
  else
    return loadObj(name, mesh);
  return {};
}

} // namespace brdf
