// brdf-validate-shader [--hlsl] [--spirv] [--entry NAME] vert|frag FILE|-
// Validates one shader with glslang's C++ API: exit 0 when glslang accepts
// it, 1 with glslang's log otherwise. A test helper, used by lit tests.
#include "ShaderValidation.h"
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

int main(int argc, char **argv) {
  using namespace brdf::test;
  ShaderLanguage language = ShaderLanguage::GLSL;
  bool spirv = false;
  std::string entry = "main", stage, path;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--hlsl")
      language = ShaderLanguage::HLSL;
    else if (a == "--spirv")
      spirv = true;
    else if (a == "--entry" && i + 1 < argc)
      entry = argv[++i];
    else if (stage.empty())
      stage = a;
    else
      path = a;
  }
  if ((stage != "vert" && stage != "frag") || path.empty()) {
    std::cerr << "usage: brdf-validate-shader [--hlsl] [--spirv] [--entry NAME] vert|frag FILE|-\n";
    return 2;
  }
  std::stringstream text;
  if (path == "-") {
    text << std::cin.rdbuf();
  } else {
    std::ifstream in(path);
    if (!in) {
      std::cerr << "cannot open " << path << "\n";
      return 1;
    }
    text << in.rdbuf();
  }
  ShaderKind kind = stage == "vert" ? ShaderKind::Vertex : ShaderKind::Fragment;
  ValidationResult r = validateShader(text.str(), language, kind, entry);
  if (r.ok && spirv)
    r = validateSpirv(text.str(), language, kind, entry);
  if (!r.ok) {
    std::cerr << r.log;
    return 1;
  }
  std::cout << "ok\n";
  return 0;
}
