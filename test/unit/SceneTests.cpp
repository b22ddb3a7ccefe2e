// buildScene's all-or-nothing contract, at the library level where a
// caller other than writeScene (an engine's importer, the Python module)
// sees it: a scene with any error returns its errors and no file, not
// the files of the materials that did build.
#include "brdf/Scene.h"
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace brdf;

namespace {
std::string writeScene(const std::string &name, const std::string &materials) {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("brdf-scene-test-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::string path = (dir / name).string();
  std::ofstream(path) << "{\"targets\": [\"glsl\", \"cpp\"], \"materials\": [" << materials << "]}\n";
  return path;
}
const std::string ggx = BRDF_SOURCE_DIR "/examples/ggx.brdf";
} // namespace

TEST_CASE("scene: an error anywhere returns no file at all", "[scene]") {
  std::ostringstream diagnostics;
  std::string good = "{\"name\": \"good\", \"brdf\": \"" + ggx + "\"}";
  SceneBuildResult ok = buildScene(writeScene("ok.json", good), {}, diagnostics);
  REQUIRE(ok.errors.empty());
  CHECK(ok.files.count("manifest.json") == 1);
  CHECK(ok.files.count("good.h") == 1);

  std::string bad = "{\"name\": \"bad\", \"brdf\": \"" + ggx + "\", \"bind\": {\"alpah\": 0.5}}";
  SceneBuildResult failed = buildScene(writeScene("failed.json", good + ", " + bad), {}, diagnostics);
  REQUIRE(failed.errors.size() == 1);
  CHECK(failed.errors[0].find("materials[1].bind.alpah") != std::string::npos);
  CHECK(failed.files.empty());
  CHECK(failed.report.empty());
}
