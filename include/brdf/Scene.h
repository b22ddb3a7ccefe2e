// Scene files (docs/scenes.md): materials that name a .brdf, bind most
// parameters to constants and keep a few live, and the targets an engine
// ships on. Building a scene specialises each material the scene uses and
// emits it for every target, sharing the output of identical materials.
#pragma once
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

namespace brdf {

struct SceneBuildOptions {
  unsigned optimizationLevel = 2;
  bool report = false; // per material: instructions, uniforms, varyings before and after
};

struct SceneBuildResult {
  std::map<std::string, std::string> files; // file name in the output folder -> contents
  std::string report;                       // the --report table, when asked for
  std::vector<std::string> errors;          // "scene.json: materials[2].bind.ks: ..." each
};

// Reads and builds `scenePath`; diagnostics of the .brdf files go to `diagnostics`.
// On any error `files` (and `report`) are empty: nothing of a scene with an
// error reaches its output, even from the materials that built.
SceneBuildResult buildScene(const std::string &scenePath, const SceneBuildOptions &options, std::ostream &diagnostics);

// buildScene, then every file into `outDir` at once, the manifest last:
// nothing is written unless everything was generated. Returns the number
// of files written; on failure, 0 and the errors in `result.errors`.
size_t writeScene(const std::string &scenePath, const std::string &outDir, const SceneBuildOptions &options,
                  std::ostream &diagnostics, SceneBuildResult &result);

} // namespace brdf
