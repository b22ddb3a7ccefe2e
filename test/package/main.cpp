// Evaluates both generated headers and validates every generated shader.
#include "paths.h"
#include <cstdio>
#include <cstdlib>
#include <string>

bool checkLambert();
bool checkGlossy();

int main() {
  bool ok = checkLambert();
  ok = checkGlossy() && ok;
  for (const char *shader : kShaders) {
    std::string command = std::string(kGlslangValidator) + " " + shader + " > /dev/null";
    bool valid = std::system(command.c_str()) == 0;
    std::printf("%s: %s\n", std::string(shader).substr(std::string(shader).rfind('/') + 1).c_str(),
                valid ? "glslang accepts it" : "REJECTED by glslang");
    ok = ok && valid;
  }
  return ok ? 0 : 1;
}
