// A BRDF Explorer "analytic" file: the header line, the parameters block
// (read here, a line at a time) and the shader section (GlslTranslator.cpp),
// put together as a source of this language and compiled by the frontend.
#include <unordered_set>
#include "brdf/Limits.h"
#include "brdf/Utf8.h"
#include "brdf/BrdfExplorerImport.h"
#include "GlslTranslator.h"
#include "brdf/ModuleLoader.h"
#include "brdf/NumberFormat.h"
#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

namespace brdf {
namespace {

using import::ExplorerParameter;
using import::ExplorerParamKind;

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r'))
      ++i;
    size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r')
      ++i;
    if (i > start)
      out.push_back(line.substr(start, i - start));
  }
  return out;
}

std::string_view trimmed(std::string_view line) {
  std::vector<std::string_view> w = words(line);
  if (w.empty())
    return {};
  return std::string_view(w.front().data(), size_t(w.back().data() + w.back().size() - w.front().data()));
}

bool isComment(std::string_view line) {
  std::string_view t = trimmed(line);
  return t.empty() || t[0] == '#';
}

bool isIdentifier(std::string_view s) {
  if (s.empty() || !(std::isalpha((unsigned char)s[0]) || s[0] == '_'))
    return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum((unsigned char)c) || c == '_'; });
}

std::optional<double> parseNumber(std::string_view s) {
  if (!s.empty() && s[0] == '+')
    s.remove_prefix(1);
  double x = 0;
  auto result = std::from_chars(s.data(), s.data() + s.size(), x);
  if (result.ec != std::errc() || result.ptr != s.data() + s.size() || !std::isfinite(x))
    return std::nullopt;
  return x;
}

SourceRange wordRange(uint32_t line, std::string_view lineText, std::string_view word) {
  uint32_t column = uint32_t(word.data() - lineText.data()) + 1;
  return SourceRange({line, column}, {line, column + uint32_t(word.size())});
}

// Names the language reserves: its builtins and keywords, and its functions.
bool reservedInLanguage(const std::string &name) {
  static const std::set<std::string> reserved = {"I", "O", "N", "H", "R", "T", "B", "pi", "param", "color",
                                                 "bool", "true", "false", "in", "float", "vec3"};
  const std::vector<std::string> &functions = builtinFunctionNames();
  return reserved.count(name) || std::find(functions.begin(), functions.end(), name) != functions.end();
}

// One line of the parameters block; false (with a diagnostic) when malformed.
bool parseParameter(uint32_t lineNumber, std::string_view line, DiagnosticEngine &diags, ExplorerParameter &p) {
  std::vector<std::string_view> w = words(line);
  const std::string_view kind = w[0];
  size_t want = kind == "float" ? 5 : kind == "color" ? 5 : kind == "bool" ? 3 : 0;
  if (!want) {
    diags.error(wordRange(lineNumber, line, kind), "unknown parameter type '" + std::string(kind) +
                                                       "': a BRDF Explorer parameter is 'float NAME MIN MAX DEFAULT', "
                                                       "'bool NAME DEFAULT' or 'color NAME R G B'");
    return false;
  }
  static const char *const kForms[] = {"float NAME MIN MAX DEFAULT", "color NAME R G B", "bool NAME DEFAULT"};
  const char *form = kind == "float" ? kForms[0] : kind == "color" ? kForms[1] : kForms[2];
  if (w.size() != want) {
    SourceRange where = w.size() > want ? wordRange(lineNumber, line, w[want])
                                        : SourceRange({lineNumber, uint32_t(w.back().data() - line.data() +
                                                                            w.back().size() + 1)});
    diags.error(where, "a '" + std::string(kind) + "' parameter is '" + form + "': " +
                           (w.size() > want ? "too many fields" : "missing fields"));
    return false;
  }
  if (!isIdentifier(w[1])) {
    diags.error(wordRange(lineNumber, line, w[1]), "'" + std::string(w[1]) + "' is not a GLSL name");
    return false;
  }
  p.kind = kind == "float" ? ExplorerParamKind::Float : kind == "color" ? ExplorerParamKind::Color : ExplorerParamKind::Bool;
  p.name = std::string(w[1]);
  p.loc = {lineNumber, uint32_t(w[1].data() - line.data()) + 1};
  for (size_t i = 2; i < w.size(); ++i) {
    std::optional<double> x = parseNumber(w[i]);
    if (p.kind == ExplorerParamKind::Bool && !x && (w[i] == "true" || w[i] == "false"))
      x = w[i] == "true" ? 1 : 0;
    if (!x) {
      diags.error(wordRange(lineNumber, line, w[i]),
                  "'" + std::string(w[i]) + "' is not a number (a '" + std::string(kind) + "' parameter is '" +
                      form + "')");
      return false;
    }
    p.values[i - 2] = *x;
  }
  if (p.kind == ExplorerParamKind::Float && p.values[0] > p.values[1]) {
    diags.error(wordRange(lineNumber, line, w[2]), "the range's minimum " + std::string(w[2]) +
                                                       " is above its maximum " + std::string(w[3]));
    return false;
  }
  return true;
}

std::string parameterStatement(const ExplorerParameter &p) {
  const std::string &name = p.emittedName;
  switch (p.kind) {
  case ExplorerParamKind::Color:
    return "param " + name + ": color = rgb(" + formatShortest(p.values[0]) + ", " + formatShortest(p.values[1]) +
           ", " + formatShortest(p.values[2]) + ")";
  case ExplorerParamKind::Bool:
    return "param " + name + ": bool = " + (p.values[0] != 0 ? "true" : "false");
  case ExplorerParamKind::Float:
    return "param " + name + " = " + formatShortest(p.values[2]) + " in [" + formatShortest(p.values[0]) + ", " +
           formatShortest(p.values[1]) + "]";
  }
  return "";
}

} // namespace

BrdfExplorerTranslation translateBrdfExplorer(const SourceBuffer &file, DiagnosticEngine &diags,
                                              const std::string &name) {
  BrdfExplorerTranslation result;
  std::vector<ExplorerParameter> parameters;
  std::unordered_set<std::string> declaredNames;
  import::ShaderSection shader;
  bool sawHeader = false, sawShader = false, ok = true;
  enum class Section { None, Parameters, Shader } section = Section::None;
  SourceLocation sectionStart;
  for (uint32_t n = 1; n <= file.lineCount(); ++n) {
    std::string_view line = file.lineText(n);
    std::string_view t = trimmed(line);
    if (section == Section::Shader) {
      if (t == "::end shader") {
        section = Section::None;
        continue;
      }
      shader.text += std::string(line) + "\n";
      continue;
    }
    if (isComment(line))
      continue;
    SourceLocation at{n, uint32_t(t.data() - line.data()) + 1};
    if (!sawHeader) {
      if (t != "analytic") {
        diags.error(SourceRange(at, {n, at.column + uint32_t(t.size())}),
                    "a BRDF Explorer file starts with 'analytic' (measured BRDFs are not imported)");
        return result;
      }
      sawHeader = true;
      continue;
    }
    if (section == Section::Parameters) {
      if (t == "::end parameters") {
        section = Section::None;
        continue;
      }
      ExplorerParameter p;
      if (!parseParameter(n, line, diags, p)) {
        ok = false;
        continue;
      }
      if (!declaredNames.insert(p.name).second) { // a set: 100 000 parameters must not be quadratic (G23)
        diags.error(p.loc, "parameter '" + p.name + "' is declared twice");
        ok = false;
        continue;
      }
      if (parameters.size() >= kMaxParameters) { // the language's limit, said once, here
        if (parameters.size() == kMaxParameters)
          diags.error(p.loc, "this is parameter number " + std::to_string(kMaxParameters + 1) + "; the limit is " +
                                 std::to_string(kMaxParameters) + " (docs/reliability.md)");
        parameters.push_back(p);
        ok = false;
        continue;
      }
      parameters.push_back(p);
      continue;
    }
    if (t == "::begin parameters") {
      section = Section::Parameters;
      sectionStart = at;
    } else if (t == "::begin shader") {
      if (sawShader) {
        diags.error(at, "a second shader section");
        ok = false;
      }
      section = Section::Shader;
      sawShader = true;
      sectionStart = at;
      shader.begin = at;
      shader.firstLine = n + 1;
      shader.text.clear();
    } else {
      diags.error(SourceRange(at, {n, at.column + uint32_t(t.size())}),
                  "expected '::begin parameters' or '::begin shader' here");
      ok = false;
    }
  }
  if (!sawHeader) {
    diags.error(SourceLocation{1, 1}, "a BRDF Explorer file starts with 'analytic'");
    return result;
  }
  if (section != Section::None) {
    diags.error(sectionStart, std::string("this section has no '::end ") +
                                  (section == Section::Shader ? "shader" : "parameters") + "' line");
    return result;
  }
  if (!sawShader) {
    diags.error(SourceLocation{file.lineCount(), 1}, "the file has no '::begin shader' section");
    return result;
  }
  if (!ok)
    return result;

  // The parameters keep their names unless the language reserves one.
  std::vector<std::string> reserved;
  for (ExplorerParameter &p : parameters) {
    p.emittedName = p.name;
    if (reservedInLanguage(p.name)) {
      p.emittedName = p.name + "_";
      diags.warning(Warning::ImportRenamed, p.loc, "parameter '" + p.name + "' is named '" + p.emittedName + "': the language reserves '" +
                               p.name + "'");
    }
    reserved.push_back(p.emittedName);
  }
  std::vector<import::TranslatedLine> lines;
  // The file's name goes into a comment and @name: a newline or a byte that
  // is not UTF-8 in it would break the translation (issue #34, G22), so
  // either becomes '?'.
  auto lineSafe = [](std::string_view text) {
    std::string out;
    for (size_t i = 0; i < text.size();) {
      unsigned char c = (unsigned char)text[i];
      size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
      if (n == 1 && c >= 0x20 && c != 0x7f) {
        out += char(c);
      } else if (n > 1 && i + n <= text.size() && isValidUtf8(text.substr(i, n))) {
        out += text.substr(i, n);
      } else {
        out += '?';
        n = 1;
      }
      i += n ? n : 1;
    }
    return out;
  };
  std::string base = lineSafe(file.name().substr(file.name().find_last_of('/') + 1));
  lines.push_back({"# Imported by brdf-import from " + base + ", a BRDF Explorer analytic BRDF.", {}});
  std::string quotedName;
  for (char c : lineSafe(name))
    if (c != '"' && c != '\\')
      quotedName += c;
  lines.push_back({"@name \"" + quotedName + "\"", {}});
  for (const ExplorerParameter &p : parameters)
    lines.push_back({parameterStatement(p), p.loc});
  if (!import::translateShader(file, shader, parameters, reserved, diags, lines) || diags.hasErrors())
    return result;
  for (const import::TranslatedLine &line : lines) {
    result.source += line.text + "\n";
    result.origins.push_back(line.origin);
  }
  return result;
}

std::unique_ptr<Function> importBrdfExplorer(const SourceBuffer &file, DiagnosticEngine &diags,
                                             const FrontendOptions &options, BrdfExplorerTranslation *translated) {
  BrdfExplorerTranslation translation = translateBrdfExplorer(file, diags, options.defaultName);
  if (translated)
    *translated = translation;
  if (translation.source.empty())
    return nullptr;
  SourceBuffer source(file.name() + " (translated)", translation.source);
  DiagnosticEngine frontend(&source);
  // The translation's own warnings are dropped below: -Werror must not
  // make them errors either.
  FrontendOptions translationOptions = options;
  translationOptions.warnings = WarningPolicy();
  std::unique_ptr<Function> function = compileSource(source, frontend, translationOptions);
  auto origin = [&](SourceLocation loc) {
    return loc.line >= 1 && loc.line <= translation.origins.size() ? translation.origins[loc.line - 1]
                                                                     : SourceLocation();
  };
  // The frontend's warnings are about the translation (a parameter named
  // like a lowercase builtin), not the user's file; its errors would be
  // the importer's, reported where the GLSL came from.
  for (const Diagnostic &d : frontend.diagnostics())
    if (d.severity == Severity::Error)
      diags.error(origin(d.range.begin), "the translation does not compile (an importer bug): " + d.message);
  if (!function || frontend.hasErrors())
    return nullptr;
  for (auto &instruction : function->body)
    instruction->loc = origin(instruction->loc);
  for (Parameter &p : function->params)
    p.loc = origin(p.loc);
  function->resultLoc = origin(function->resultLoc);
  function->sourceFile = file.name().substr(file.name().find_last_of('/') + 1);
  return function;
}

void enableBrdfExplorerImport() {
  setBrdfExplorerImporter([](const SourceBuffer &file, DiagnosticEngine &diags, const FrontendOptions &options) {
    return importBrdfExplorer(file, diags, options);
  });
}

} // namespace brdf
