// What an OpenGL front end needs of a BRDF to draw it: the GLSL pair and
// the uniforms its parameters became. No GL calls, so the studio's session
// (lib/Studio) builds it without a context.
#pragma once
#include "brdf/Expected.h"
#include "brdf/Function.h"
#include <string>
#include <vector>

namespace brdf {

// The vertex + fragment pair `brdf-emit --target=glsl` writes for a BRDF,
// and its parameters' uniform names (from the reflection) and kinds.
struct GlslProgramSources {
  std::string vertex, fragment;
  std::vector<std::string> uniforms;
  std::vector<ParamKind> kinds;
};
// Fails with the target's error.
Status emitGlslProgram(const Function &f, GlslProgramSources &out);

} // namespace brdf
