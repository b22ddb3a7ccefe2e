#include "brdf/StudioSession.h"
#include "brdf/Specialization.h"
#include "brdf/ToolSupport.h"
#include <chrono>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace brdf {

std::vector<Vec3d> carryParameterValues(const Function &now, const Function *before,
                                        const std::vector<Vec3d> &values) {
  std::vector<Vec3d> out = defaultParamValues(now);
  if (!before)
    return out;
  for (size_t i = 0; i < now.params.size(); ++i)
    for (size_t j = 0; j < before->params.size() && j < values.size(); ++j)
      if (before->params[j].name == now.params[i].name && before->params[j].kind == now.params[i].kind)
        out[i] = values[j];
  return out;
}

std::string presetJson(const Function &f, const std::vector<Vec3d> &values, const std::string &brdfPath) {
  nlohmann::ordered_json bind = nlohmann::ordered_json::object();
  for (size_t i = 0; i < f.params.size() && i < values.size(); ++i) {
    const Vec3d &v = values[i];
    switch (f.params[i].kind) {
    case ParamKind::Color: bind[f.params[i].name] = {v[0], v[1], v[2]}; break;
    case ParamKind::Bool: bind[f.params[i].name] = v[0] != 0; break;
    case ParamKind::Float: bind[f.params[i].name] = v[0]; break;
    }
  }
  nlohmann::ordered_json j = {{"brdf", brdfPath}, {"bind", bind}};
  return j.dump(2) + "\n";
}

Status applyPreset(const Function &f, std::string_view text, std::vector<Vec3d> &values) {
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    return failure("the preset is not a JSON object");
  if (!j.contains("bind") || !j["bind"].is_object())
    return failure("the preset has no \"bind\" object");
  std::vector<Vec3d> out = values;
  out.resize(f.params.size());
  for (auto &[name, v] : j["bind"].items()) {
    size_t i = 0;
    while (i < f.params.size() && f.params[i].name != name)
      ++i;
    if (i == f.params.size())
      return failure(fmt::format("the preset sets '{}', which this BRDF does not declare", name));
    const Parameter &p = f.params[i];
    if (p.kind == ParamKind::Color && v.is_array() && v.size() == 3 && v[0].is_number() && v[1].is_number() &&
        v[2].is_number())
      out[i] = {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
    else if (p.kind == ParamKind::Color && v.is_number())
      out[i] = {v.get<double>(), v.get<double>(), v.get<double>()};
    else if (p.kind == ParamKind::Bool && v.is_boolean())
      out[i] = {v.get<bool>() ? 1.0 : 0.0, 0, 0};
    else if (p.kind == ParamKind::Float && v.is_number())
      out[i] = {v.get<double>(), 0, 0};
    else
      return failure(fmt::format("the preset's '{}' is not {}", name,
                                 p.kind == ParamKind::Color  ? "a colour: [r, g, b] or a number"
                                 : p.kind == ParamKind::Bool ? "a bool: true or false"
                                                             : "a number"));
    // The same range check as --bind and scene files (JSON itself has no
    // NaN or infinity: nlohmann refuses 1e999).
    ParameterBinding binding{unsigned(i), {out[i][0], out[i][1], out[i][2]}};
    if (Status inRange = checkParameterRange(f, binding); !inRange)
      return failure("the preset's '" + name + "': " + inRange.error());
  }
  values = std::move(out);
  return {};
}

StudioSession::StudioSession(std::string level) : level_(std::move(level)) {}

StudioAttempt StudioSession::compile(std::string_view text, std::string_view displayName) {
  auto start = std::chrono::steady_clock::now();
  text_ = text;
  displayName_ = displayName;
  StudioAttempt attempt;
  brdfc::Result<brdfc::Module> compiled = compiler_.compile(text, displayName, compileOptions_);
  attempt.diagnostics = compiled.diagnostics;
  GlslProgramSources glsl;
  if (compiled) {
    brdfc::Diagnostics d = compiler_.optimize(*compiled, level_);
    if (d.hasErrors())
      attempt.diagnostics = d;
    else if (Status status = emitGlslProgram(moduleFunction(*compiled), glsl); !status)
      attempt.diagnostics.addError(status.error());
    else
      attempt.ok = true;
  }
  attempt.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  stale_ = !attempt.ok && module_.has_value();
  if (!attempt.ok)
    return attempt;
  values_ = carryParameterValues(moduleFunction(*compiled), module_ ? &moduleFunction(*module_) : nullptr, values_);
  module_.emplace(std::move(*compiled));
  glsl_ = std::move(glsl);
  buildText_ = text_;
  buildName_ = displayName_;
  ++buildNumber_;
  return attempt;
}

StudioAttempt StudioSession::setLevel(const std::string &level) {
  level_ = level;
  std::string text = text_, name = displayName_;
  return compile(text, name);
}

void StudioSession::resetValues() {
  if (module_)
    values_ = defaultParamValues(moduleFunction(*module_));
}

Expected<std::string> StudioSession::code(const std::string &pane) const {
  if (!module_)
    return std::string();
  if (pane == "ir")
    return module_->ir();
  struct Pane {
    const char *name, *target;
    brdfc::EmitKind kind;
    brdfc::ShaderStage stage;
  };
  using brdfc::EmitKind, brdfc::ShaderStage;
  static const Pane panes[] = {{"glsl.frag", "glsl", EmitKind::Shader, ShaderStage::Fragment},
                               {"glsl.vert", "glsl", EmitKind::Shader, ShaderStage::Vertex},
                               {"hlsl.ps", "hlsl", EmitKind::Shader, ShaderStage::Fragment},
                               {"hlsl.vs", "hlsl", EmitKind::Shader, ShaderStage::Vertex},
                               {"cpp", "cpp", EmitKind::Shader, ShaderStage::Fragment},
                               {"unity", "unity", EmitKind::Shader, ShaderStage::Fragment},
                               {"unreal.ush", "unreal", EmitKind::Function, ShaderStage::Fragment},
                               {"unreal.node", "unreal", EmitKind::Shader, ShaderStage::Fragment}};
  for (const Pane &p : panes)
    if (pane == p.name) {
      brdfc::EmitOptions options;
      options.emit = p.kind;
      options.stage = p.stage;
      brdfc::Result<std::string> text = compiler_.emit(*module_, p.target, options);
      if (!text)
        return failure(text.diagnostics.format());
      return *text;
    }
  return failure("unknown code pane '" + pane + "'");
}

std::string StudioSession::renderCommand(const RenderSettings &s, const std::string &brdfPath,
                                         const std::string &output) const {
  auto triple = [](const auto &v) { return fmt::format("{:.9g},{:.9g},{:.9g}", v[0], v[1], v[2]); };
  std::string command = fmt::format("brdf-render --backend=gl {} --size={}x{} --light={} --camera={} "
                                    "--rotation={:.9g},{:.9g},{:.9g},{:.9g} --light-intensity={:.9g} "
                                    "--exposure={:.9g} --gamma={} --background={}",
                                    level_, s.width, s.height, triple(s.light), triple(s.camera), s.rotation[0],
                                    s.rotation[1], s.rotation[2], s.rotation[3], s.lightIntensity, s.exposure,
                                    s.gamma > 0 ? fmt::format("{:.9g}", s.gamma) : "srgb", triple(s.background));
  if (module_)
    for (size_t i = 0; i < moduleFunction(*module_).params.size() && i < values_.size(); ++i) {
      const Parameter &p = moduleFunction(*module_).params[i];
      command += p.kind == ParamKind::Color ? fmt::format(" --param {}={}", p.name, triple(values_[i]))
                                            : fmt::format(" --param {}={:.17g}", p.name, values_[i][0]);
    }
  return command + " " + brdfPath + " -o " + output;
}

} // namespace brdf
