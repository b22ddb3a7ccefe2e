// What brdf-studio does between keystrokes and pixels, with no Qt in it:
// compile the editor's text through the public API (brdfc::Compiler),
// keep the last good build on screen when a new one fails, carry the
// parameter values across recompiles by name, read and write presets, and
// say which brdf-render command gives the viewport's image.
#pragma once
#include "brdf/ModuleIR.h"
#include "brdf/Expected.h"
#include "brdf/GlslProgram.h"
#include "brdf/Render.h"
#include "brdfc/Compiler.h"
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace brdf {

struct StudioAttempt {
  bool ok = false;
  brdfc::Diagnostics diagnostics; // errors, or the warnings of a good build
  double milliseconds = 0;        // compile, optimise and emit the GLSL pair
};

// Values for `now`'s parameters: a name `before` also had, with the same
// kind, keeps its value; the others start at their defaults.
std::vector<Vec3d> carryParameterValues(const Function &now, const Function *before,
                                        const std::vector<Vec3d> &values);

// A preset: {"brdf": PATH, "bind": {"ks": 0.3, "kd": [0.7, 0.05, 0.05],
// "metal": true}}, the form of one material of a scene file (docs/scenes.md).
std::string presetJson(const Function &f, const std::vector<Vec3d> &values, const std::string &brdfPath);
// Applies a preset's "bind" to `values`: all of it, or nothing and an error
// (a name the BRDF does not declare, a value of the wrong kind).
Status applyPreset(const Function &f, std::string_view json, std::vector<Vec3d> &values);

class StudioSession {
public:
  explicit StudioSession(std::string level = "-O2");
  // The -W options every compile takes ("no-shadow-builtin", "error").
  void setWarnings(std::vector<std::string> warnings) { compileOptions_.warnings = std::move(warnings); }
  const std::vector<std::string> &warnings() const { return compileOptions_.warnings; }

  // Compiles `text`; on success it becomes the current build and the
  // parameter values carry over. On failure the last good build stays.
  StudioAttempt compile(std::string_view text, std::string_view displayName);
  // Recompiles the last text at another -O level ("-O0" ... "-O3").
  StudioAttempt setLevel(const std::string &level);
  const std::string &level() const { return level_; }

  bool hasBuild() const { return module_.has_value(); }
  // The last attempt failed while an older build is still shown.
  bool stale() const { return stale_; }
  const Function &function() const { return moduleFunction(*module_); }
  const brdfc::Module &module() const { return *module_; }
  const GlslProgramSources &glsl() const { return glsl_; }
  // Bumped by every good build: the viewport relinks when it changes.
  unsigned buildNumber() const { return buildNumber_; }

  // The source text of the current build (for work off the GUI thread,
  // which compiles its own copy: a Module is not shared between threads).
  const std::string &buildText() const { return buildText_; }
  const std::string &buildName() const { return buildName_; }

  std::vector<Vec3d> &values() { return values_; }
  const std::vector<Vec3d> &values() const { return values_; }
  void resetValues();

  // The code view's panes: "glsl.frag", "glsl.vert", "hlsl.ps", "hlsl.vs",
  // "cpp", "unity", "unreal.ush", "unreal.node", "ir", at the session's level; a failure for an
  // unknown pane.
  Expected<std::string> code(const std::string &pane) const;

  // The brdf-render command that gives the viewport's image: every field
  // of `s` and every parameter value, to 9 significant digits.
  std::string renderCommand(const RenderSettings &s, const std::string &brdfPath,
                            const std::string &output) const;

private:
  brdfc::Compiler compiler_;
  brdfc::CompileOptions compileOptions_;
  std::string level_, text_, displayName_, buildText_, buildName_;
  std::optional<brdfc::Module> module_;
  GlslProgramSources glsl_;
  std::vector<Vec3d> values_;
  bool stale_ = false;
  unsigned buildNumber_ = 0;
};

} // namespace brdf
