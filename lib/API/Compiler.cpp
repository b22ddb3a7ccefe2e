#include "brdf/Specialization.h"
#include "brdf/NumberFormat.h"
#include <cmath>
#include <memory>
#include <optional>
#include "ApiInternals.h"
#include "brdf/Derivative.h"
#include "brdf/Expansions.h"
#include "brdf/Interpreter.h"
#include "brdf/Sampler.h"
#include "brdf/ModuleLoader.h"
#include "brdf/OutputFile.h"
#include "brdf/Pass.h"
#include "brdf/TargetOutputs.h"
#include "brdf/ToolSupport.h"
#include <nlohmann/json.hpp>

namespace brdfc {

// The targets, created once: Target::emit is const, so every thread may
// use them at once.
struct Compiler::Impl {
  std::vector<std::pair<std::string, std::unique_ptr<brdf::Target>>> targets;

  const brdf::Target *find(std::string_view name) const {
    for (const auto &[n, t] : targets)
      if (n == name)
        return t.get();
    return nullptr;
  }
};

Compiler::Compiler() : impl_(std::make_unique<Impl>()) {
  for (const brdf::TargetInfo &info : brdf::registeredTargets())
    impl_->targets.emplace_back(std::string(info.name), info.create());
}
Compiler::~Compiler() = default;
Compiler::Compiler(Compiler &&) noexcept = default;
Compiler &Compiler::operator=(Compiler &&) noexcept = default;

brdf::TargetOptions internalOptions(const EmitOptions &o) {
  brdf::TargetOptions t;
  switch (o.emit) {
  case EmitKind::Shader: t.emit = brdf::EmitKind::Shader; break;
  case EmitKind::Function: t.emit = brdf::EmitKind::Function; break;
  case EmitKind::Reflection: t.emit = brdf::EmitKind::Reflection; break;
  case EmitKind::Material: t.emit = brdf::EmitKind::Material; break;
  case EmitKind::Gradient: t.emit = brdf::EmitKind::Gradient; break;
  }
  t.stage = o.stage == ShaderStage::Vertex ? brdf::ShaderStage::Vertex : brdf::ShaderStage::Fragment;
  t.profile = o.profile;
  t.prefix = o.prefix;
  switch (o.parameters) {
  case ParameterPassing::Uniforms: t.parameters = brdf::ParameterPassing::Uniforms; break;
  case ParameterPassing::Struct: t.parameters = brdf::ParameterPassing::Struct; break;
  case ParameterPassing::UniformBlock: t.parameters = brdf::ParameterPassing::UniformBlock; break;
  }
  return t;
}

static EmitOptions publicOptions(const brdf::TargetOptions &t) {
  EmitOptions o;
  switch (t.emit) {
  case brdf::EmitKind::Shader: o.emit = EmitKind::Shader; break;
  case brdf::EmitKind::Function: o.emit = EmitKind::Function; break;
  case brdf::EmitKind::Reflection: o.emit = EmitKind::Reflection; break;
  case brdf::EmitKind::Material: o.emit = EmitKind::Material; break;
  case brdf::EmitKind::Gradient: o.emit = EmitKind::Gradient; break;
  }
  o.stage = t.stage == brdf::ShaderStage::Vertex ? ShaderStage::Vertex : ShaderStage::Fragment;
  o.profile = t.profile;
  o.prefix = t.prefix;
  switch (t.parameters) {
  case brdf::ParameterPassing::Uniforms: o.parameters = ParameterPassing::Uniforms; break;
  case brdf::ParameterPassing::Struct: o.parameters = ParameterPassing::Struct; break;
  case brdf::ParameterPassing::UniformBlock: o.parameters = ParameterPassing::UniformBlock; break;
  }
  return o;
}

brdf::Pipeline internalPipeline(const Pipeline &p) {
  brdf::Pipeline q;
  q.level = p.level;
  q.passes = p.passes;
  switch (p.passOptions.fresnel) {
  case FresnelExpansion::Schlick: q.passOptions.fresnel = brdf::FresnelExpansion::Schlick; break;
  case FresnelExpansion::Exact: q.passOptions.fresnel = brdf::FresnelExpansion::Exact; break;
  case FresnelExpansion::SphericalGaussian: q.passOptions.fresnel = brdf::FresnelExpansion::SphericalGaussian; break;
  }
  q.passOptions.fastMath = p.passOptions.fastMath;
  q.passOptions.assumeFinite = p.passOptions.assumeFinite;
  q.passOptions.guard = p.passOptions.guard;
  q.passOptions.precision =
      p.passOptions.precision == Precision::Half ? brdf::PassOptions::Precision::Half : brdf::PassOptions::Precision::Float;
  q.passOptions.maxRelativeError = p.passOptions.maxRelativeError;
  q.bindings = p.bindings;
  q.pruneInterface = p.pruneInterface;
  q.preciseMath = p.preciseMath;
  q.verify = p.verify;
  return q;
}

template <class T> static Result<T> failure(std::string message) {
  Result<T> r;
  r.diagnostics.addError(std::move(message));
  return r;
}

Result<Module> Compiler::compile(std::string_view source, std::string_view displayName,
                                 const CompileOptions &options) const {
  brdf::WarningPolicy warnings;
  if (brdf::Status s = warnings.applyAll(options.warnings); !s)
    return failure<Module>(s.error());
  brdf::LoadedModule loaded = brdf::loadModuleFromText(std::string(displayName), std::string(source), warnings);
  Result<Module> r;
  r.diagnostics = publicDiagnostics(loaded.diagnostics, loaded.source);
  if (loaded.function)
    r.value.emplace(std::make_unique<Module::Impl>(Module::Impl{std::move(loaded.function), std::move(loaded.source)}));
  return r;
}

Result<Module> Compiler::compileFile(const std::string &path, const CompileOptions &options) const {
  // A C string would stop at the NUL and open another file than the one named.
  if (path.find('\0') != std::string::npos)
    return failure<Module>("the path '" + path.substr(0, path.find('\0')) + "\\0...' contains a NUL character");
  brdf::Expected<std::string> text = brdf::readWholeFile(path);
  if (!text)
    return failure<Module>(text.error());
  return compile(*text, path == "-" ? "<stdin>" : path, options);
}

Diagnostics Compiler::optimize(Module &module, const Pipeline &pipeline) const {
  Diagnostics d = publicDiagnostics({}, module.impl().source);
  if (brdf::Status ran = brdf::runPipeline(*module.impl().function, internalPipeline(pipeline)); !ran)
    d.addError(ran.error());
  return d;
}

Result<Pipeline> parsePipeline(std::string_view levelOrPasses) {
  Pipeline pipeline;
  if (levelOrPasses.substr(0, 2) == "-O") {
    std::string_view level = levelOrPasses.substr(2);
    if (level.size() != 1 || level[0] < '0' || level[0] > '3')
      return failure<Pipeline>("unknown optimisation level '" + std::string(levelOrPasses) +
                               "'; use -O0, -O1, -O2 or -O3");
    pipeline.level = unsigned(level[0] - '0');
  } else {
    pipeline.passes.emplace_back(levelOrPasses);
  }
  return {pipeline, {}};
}

Result<EmitOptions> emitOptionsNamed(std::string_view emit, std::string_view stage, std::string_view profile,
                                     std::string_view prefix, std::string_view parameters) {
  brdf::TargetOptions options;
  if (brdf::Status named = brdf::targetOptionsNamed(emit, stage, profile, prefix, parameters, options); !named)
    return failure<EmitOptions>(named.error());
  return {publicOptions(options), {}};
}

Diagnostics Compiler::optimize(Module &module, std::string_view levelOrPasses) const {
  Result<Pipeline> pipeline = parsePipeline(levelOrPasses);
  return pipeline ? optimize(module, *pipeline) : pipeline.diagnostics;
}

Result<std::string> Compiler::emit(const Module &module, std::string_view target, const EmitOptions &options) const {
  const brdf::Target *t = impl_->find(target);
  if (!t)
    return failure<std::string>("unknown target '" + std::string(target) + "'; the targets are: " +
                                brdf::knownTargetList());
  brdf::Expected<std::string> text = t->emit(*module.impl().function, internalOptions(options));
  if (!text)
    return failure<std::string>(text.error());
  Result<std::string> r;
  r.value = std::move(*text);
  return r;
}

Result<std::vector<Output>> Compiler::emitAll(const Module &module, std::string_view target,
                                              const EmitOptions &options) const {
  std::vector<brdf::TargetOutput> outputs = brdf::targetOutputs(target, options.profile);
  if (outputs.empty()) // no such target: emit's diagnostic names the known ones
    return {std::nullopt, emit(module, target, options).diagnostics};
  Result<std::vector<Output>> r;
  r.value.emplace();
  for (const brdf::TargetOutput &o : outputs) {
    EmitOptions each = options;
    EmitOptions listed = publicOptions(o.options);
    each.emit = listed.emit;
    each.stage = listed.stage;
    Result<std::string> text = emit(module, target, each);
    if (!text)
      return {std::nullopt, text.diagnostics};
    r.value->push_back({brdf::outputFileStem(module.impl().function->sourceFile, module.name()) + o.suffix, std::move(*text)});
  }
  return r;
}

static ParamKind kindNamed(const std::string &name) {
  if (name == "color")
    return ParamKind::Color;
  if (name == "bool")
    return ParamKind::Bool;
  return ParamKind::Float;
}

// The target's reflection JSON is the one description of names in its
// code (a prefix, a keyword moved aside): read it rather than recompute.
static Reflection reflectionFromJson(std::string text) {
  nlohmann::json j = nlohmann::json::parse(text);
  Reflection r;
  r.name = j.at("name").get<std::string>();
  r.target = j.at("target").get<std::string>();
  r.function = j.at("function").get<std::string>();
  r.cosineIncluded = j.at("cosine_included").get<bool>();
  for (const nlohmann::json &p : j.at("parameters")) {
    ParameterReflection q;
    q.name = p.at("name").get<std::string>();
    q.uniform = p.at("uniform").get<std::string>();
    q.kind = kindNamed(p.at("type").get<std::string>());
    const nlohmann::json &d = p.at("default");
    if (d.is_array())
      for (size_t k = 0; k < 3; ++k)
        q.defaultValue[k] = d.at(k).get<double>();
    else
      q.defaultValue[0] = d.is_boolean() ? double(d.get<bool>()) : d.get<double>();
    if (!p.at("range").is_null())
      q.range = std::make_pair(p["range"].at(0).get<double>(), p["range"].at(1).get<double>());
    q.implicit = p.at("implicit").get<bool>();
    q.doc = p.value("doc", "");
    q.widget = p.at("widget").get<std::string>();
    q.logScale = p.value("scale", "") == "log";
    if (p.contains("offset"))
      q.offset = p["offset"].get<unsigned>();
    r.parameters.push_back(std::move(q));
  }
  if (j.contains("parameter_buffer")) {
    const nlohmann::json &b = j["parameter_buffer"];
    r.buffer = ParameterBufferReflection{b.at("name").get<std::string>(), b.at("layout").get<std::string>(),
                                         b.at("binding").is_null() ? "" : b["binding"].get<std::string>(),
                                         b.at("size").get<unsigned>()};
  }
  for (const nlohmann::json &b : j.at("builtins"))
    r.builtins.push_back(b.get<std::string>());
  r.json = std::move(text);
  return r;
}

Result<Reflection> Compiler::reflect(const Module &module, std::string_view target, const EmitOptions &options) const {
  EmitOptions reflection = options;
  reflection.emit = EmitKind::Reflection;
  Result<std::string> text = emit(module, target, reflection);
  if (!text)
    return {std::nullopt, text.diagnostics};
  Result<Reflection> r;
  r.value = reflectionFromJson(std::move(*text));
  return r;
}

namespace {

// The parameter values brdf-eval's --param assignments give.
brdf::Expected<std::vector<brdf::Vec3d>> parameterValues(const brdf::Function &f,
                                                         const std::vector<std::string> &parameters) {
  std::vector<brdf::Vec3d> values = brdf::defaultParamValues(f);
  for (const std::string &assignment : parameters) {
    brdf::ParameterBinding binding;
    if (brdf::Status parsed = brdf::parseParameterAssignment(f, assignment, binding); !parsed)
      return brdf::failure(parsed.error());
    values[binding.index] = binding.value;
  }
  return values;
}

// Direction `i / 3` of `v`, checked as brdf-eval checks it: unit length
// (language.md's I and O are unit vectors; elsewhere the formula's value
// means nothing), or normalised under `normalize`.
brdf::Status direction(const char *name, size_t i, std::span<const double> v, bool normalize, brdf::Vec3d &out) {
  out = {v[i], v[i + 1], v[i + 2]};
  double length = std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
  if (std::fabs(length - 1) <= 1e-6)
    return {};
  std::string shown = std::string(name) + "[" + std::to_string(i / 3) + "] = (" + brdf::formatShortest(out[0]) +
                      ", " + brdf::formatShortest(out[1]) + ", " + brdf::formatShortest(out[2]) + ")";
  if (!normalize || !(length > 0) || !std::isfinite(length))
    return brdf::failure(shown + (normalize ? " has no direction to normalise"
                                            : " is not a unit vector (length " + brdf::formatShortest(length) +
                                                  "); give unit vectors, or evaluate with normalize"));
  for (double &x : out)
    x /= length;
  return {};
}

brdf::Status pairedDirections(std::span<const double> wi, std::span<const double> wo, const char *what) {
  if (wi.size() != wo.size() || wi.size() % 3 != 0)
    return brdf::failure(std::string(what) + " wants as many incident as outgoing directions, each three numbers; got " +
                         std::to_string(wi.size()) + " and " + std::to_string(wo.size()) + " numbers");
  return {};
}

// A module's sampler at the parameter values the assignments give (held
// together: the sampler refers to its plan).
struct BoundSampler {
  brdf::SamplingPlan plan;
  std::vector<brdf::Vec3d> values;
  std::optional<brdf::Sampler> sampler;
};
brdf::Expected<std::unique_ptr<BoundSampler>> boundSampler(const brdf::Function &f,
                                                           const std::vector<std::string> &parameters) {
  brdf::Expected<std::vector<brdf::Vec3d>> values = parameterValues(f, parameters);
  if (!values)
    return brdf::failure(values.error());
  auto bound = std::make_unique<BoundSampler>();
  bound->plan = brdf::planSampling(f);
  bound->values = std::move(*values);
  bound->sampler.emplace(f, bound->plan);
  return bound;
}

} // namespace

Result<std::vector<double>> Compiler::evaluate(const Module &module, std::span<const double> wi,
                                               std::span<const double> wo,
                                               const std::vector<std::string> &parameters,
                                               const EvaluateOptions &options) const {
  if (brdf::Status s = pairedDirections(wi, wo, "evaluate"); !s)
    return failure<std::vector<double>>(s.error());
  const brdf::Function &f = *module.impl().function;
  brdf::Expected<std::vector<brdf::Vec3d>> values = parameterValues(f, parameters);
  if (!values)
    return failure<std::vector<double>>(values.error());
  brdf::Interpreter<double> interpreter(f);
  Result<std::vector<double>> r;
  r.value.emplace();
  r.value->reserve(wi.size());
  for (size_t i = 0; i < wi.size(); i += 3) {
    brdf::Vec3d in, out;
    if (brdf::Status s = direction("wi", i, wi, options.normalize, in); !s)
      return failure<std::vector<double>>(s.error());
    if (brdf::Status s = direction("wo", i, wo, options.normalize, out); !s)
      return failure<std::vector<double>>(s.error());
    brdf::Vec3d rgb = interpreter.evaluate(in, out, *values);
    r.value->insert(r.value->end(), rgb.begin(), rgb.end());
  }
  return r;
}

Result<GradientValues> Compiler::gradient(const Module &module, std::span<const double> wi,
                                          std::span<const double> wo, const std::vector<std::string> &parameters,
                                          const std::vector<std::string> &withRespectTo,
                                          const EvaluateOptions &options) const {
  if (brdf::Status s = pairedDirections(wi, wo, "gradient"); !s)
    return failure<GradientValues>(s.error());
  brdf::Function f = brdf::cloneFunction(*module.impl().function);
  if (brdf::Status d = brdf::differentiate(f, withRespectTo); !d)
    return failure<GradientValues>(d.error());
  brdf::Expected<std::vector<brdf::Vec3d>> values = parameterValues(f, parameters);
  if (!values)
    return failure<GradientValues>(values.error());
  brdf::Interpreter<double> interpreter(f);
  Result<GradientValues> r;
  r.value.emplace();
  for (const brdf::Partial &d : f.partials)
    r.value->names.push_back(brdf::partialName(f, d));
  for (size_t i = 0; i < wi.size(); i += 3) {
    brdf::Vec3d in, out;
    if (brdf::Status s = direction("wi", i, wi, options.normalize, in); !s)
      return failure<GradientValues>(s.error());
    if (brdf::Status s = direction("wo", i, wo, options.normalize, out); !s)
      return failure<GradientValues>(s.error());
    brdf::Vec3d rgb = interpreter.evaluate(in, out, *values);
    r.value->values.insert(r.value->values.end(), rgb.begin(), rgb.end());
    for (const brdf::Vec3d &partial : interpreter.partials())
      r.value->values.insert(r.value->values.end(), partial.begin(), partial.end());
  }
  return r;
}

Result<std::vector<SampleValue>> Compiler::sample(const Module &module, std::span<const double> u,
                                                  std::span<const double> wo,
                                                  const std::vector<std::string> &parameters,
                                                  const EvaluateOptions &options) const {
  if (u.size() % 2 != 0 || wo.size() % 3 != 0 || u.size() / 2 != wo.size() / 3)
    return failure<std::vector<SampleValue>>(
        "sample wants one (u1, u2) pair per outgoing direction; got " + std::to_string(u.size()) + " numbers of u and " +
        std::to_string(wo.size()) + " of wo");
  brdf::Expected<std::unique_ptr<BoundSampler>> bound = boundSampler(*module.impl().function, parameters);
  if (!bound)
    return failure<std::vector<SampleValue>>(bound.error());
  brdf::Sampler &sampler = *(*bound)->sampler;
  const std::vector<brdf::Vec3d> &values = (*bound)->values;
  Result<std::vector<SampleValue>> r;
  r.value.emplace();
  for (size_t k = 0; k < u.size() / 2; ++k) {
    const double u1 = u[2 * k], u2 = u[2 * k + 1];
    if (!(u1 >= 0 && u1 < 1) || !(u2 >= 0 && u2 < 1))
      return failure<std::vector<SampleValue>>("u[" + std::to_string(k) + "] = (" + brdf::formatShortest(u1) + ", " +
                                               brdf::formatShortest(u2) + ") is not in [0, 1)^2");
    brdf::Vec3d out;
    if (brdf::Status s = direction("wo", 3 * k, wo, options.normalize, out); !s)
      return failure<std::vector<SampleValue>>(s.error());
    brdf::SampleResult drawn = sampler.sample(u1, u2, out, values);
    r.value->push_back({drawn.wi, drawn.pdf, drawn.value});
  }
  return r;
}

Result<std::vector<double>> Compiler::pdf(const Module &module, std::span<const double> wi,
                                          std::span<const double> wo, const std::vector<std::string> &parameters,
                                          const EvaluateOptions &options) const {
  if (brdf::Status s = pairedDirections(wi, wo, "pdf"); !s)
    return failure<std::vector<double>>(s.error());
  brdf::Expected<std::unique_ptr<BoundSampler>> bound = boundSampler(*module.impl().function, parameters);
  if (!bound)
    return failure<std::vector<double>>(bound.error());
  brdf::Sampler &sampler = *(*bound)->sampler;
  const std::vector<brdf::Vec3d> &values = (*bound)->values;
  Result<std::vector<double>> r;
  r.value.emplace();
  for (size_t i = 0; i < wi.size(); i += 3) {
    brdf::Vec3d in, out;
    if (brdf::Status s = direction("wi", i, wi, options.normalize, in); !s)
      return failure<std::vector<double>>(s.error());
    if (brdf::Status s = direction("wo", i, wo, options.normalize, out); !s)
      return failure<std::vector<double>>(s.error());
    r.value->push_back(sampler.pdf(in, out, values));
  }
  return r;
}

std::string Compiler::samplingStrategy(const Module &module) const {
  return brdf::planSampling(*module.impl().function).strategy();
}

std::vector<RegistryEntry> Compiler::targets() const {
  std::vector<RegistryEntry> list;
  for (const brdf::TargetInfo &info : brdf::registeredTargets())
    list.push_back({std::string(info.name), std::string(info.description)});
  return list;
}

std::vector<RegistryEntry> Compiler::passes() const {
  std::vector<RegistryEntry> list;
  for (const brdf::PassInfo &info : brdf::registeredPasses())
    list.push_back({std::string(info.name), std::string(info.description)});
  return list;
}

} // namespace brdfc
