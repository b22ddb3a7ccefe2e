// libFuzzer harness: any bytes as a scene file (docs/scenes.md) whose
// materials may name the examples; the scene builder must report errors
// as values, never throw, and its manifest must be JSON.
#include "brdf/Scene.h"
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (size > 8192)
    return -1;
  // The scene is a file (materials are found beside it): one per process,
  // rewritten each run, in the examples' folder's parent through a link.
  static const std::string path = [] {
    std::string dir = "/tmp/brdf-fuzz-scene-" + std::to_string(::getpid());
    std::system(("mkdir -p " + dir + " && ln -sfn " BRDF_SOURCE_DIR "/examples " + dir + "/examples").c_str());
    return dir + "/scene.json";
  }();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char *>(data), std::streamsize(size));
  }
  try {
    std::ostringstream diagnostics;
    brdf::SceneBuildResult r = brdf::buildScene(path, {}, diagnostics);
    if (r.errors.empty()) {
      auto manifest = r.files.find("manifest.json");
      if (manifest == r.files.end() || !nlohmann::json::accept(manifest->second)) {
        std::fprintf(stderr, "fuzz oracle failed: a scene built without a valid manifest\n");
        std::abort();
      }
    }
  } catch (const std::exception &e) {
    std::fprintf(stderr, "fuzz oracle failed: an exception escaped buildScene: %s\n", e.what());
    std::abort();
  }
  return 0;
}
