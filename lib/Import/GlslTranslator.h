// The GLSL half of the BRDF Explorer import: the shader section, parsed by
// glslang, walked into statements of the language. Internal to lib/Import.
#pragma once
#include "brdf/Diagnostic.h"
#include <array>
#include <string>
#include <vector>

namespace brdf::import {

enum class ExplorerParamKind { Float, Color, Bool };

// One line of the `::begin parameters` block.
struct ExplorerParameter {
  ExplorerParamKind kind = ExplorerParamKind::Float;
  std::string name;        // as the GLSL reads it
  std::string emittedName; // as the language reads it (a reserved name moves aside)
  std::array<double, 3> values{}; // float: min, max, default; bool: default; color: r, g, b
  SourceLocation loc;
};

// The `::begin shader` section: its text and the file line its first line is.
struct ShaderSection {
  std::string text;
  uint32_t firstLine = 0;
  SourceLocation begin; // the `::begin shader` line, for what has no better place
};

// A statement of the translation and the place in the file it comes from.
struct TranslatedLine {
  std::string text;
  SourceLocation origin;
};

// Appends to `out` the statements that compute the shader's BRDF, the last
// one the result. Names in `reserved` are not used for locals. Returns false
// (with diagnostics in `diags`, pointing into `file`) when it cannot.
bool translateShader(const SourceBuffer &file, const ShaderSection &shader,
                     const std::vector<ExplorerParameter> &parameters, const std::vector<std::string> &reserved,
                     DiagnosticEngine &diags, std::vector<TranslatedLine> &out);

} // namespace brdf::import
