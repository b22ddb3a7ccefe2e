// brdfc::Compiler, the library's entry point: compile a BRDF from memory
// or a file, optimise it, emit it for any registered target, evaluate it
// with the reference interpreter and reflect its interface. A Compiler
// holds no mutable state: use one per thread, or share one between threads
// (every member is const). Errors are returned as Diagnostics, never thrown.
//
// include/brdfc/ is the installed API, and includes nothing else of the
// compiler's (docs/api.md states what stays stable).
#pragma once
#include "brdfc/Diagnostics.h"
#include "brdfc/Module.h"
#include "brdfc/Reflection.h"
#include <cstddef>
#include <memory>
#include <optional>
#include <array>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace brdfc {

// What a target writes (--emit): a complete shader (or module, or
// header), the function alone, the reflection JSON, or an engine's
// material file (Godot's .tres).
enum class EmitKind { Shader, Function, Reflection, Material, Gradient };
enum class ShaderStage { Fragment, Vertex };
// How the parameters reach the function (--params): uniforms, a constant
// buffer (the default); one struct argument; GLSL's std140 uniform block.
enum class ParameterPassing { Uniforms, Struct, UniformBlock };

// The options of brdf-emit: --emit, --stage, --profile, --prefix, --params.
struct EmitOptions {
  EmitKind emit = EmitKind::Shader;
  ShaderStage stage = ShaderStage::Fragment;
  std::string profile; // target-specific ("330", "450", "es300", "3"); "" for the default
  // Starts every global name the target emits (function, helpers,
  // uniforms, constant buffer), so several BRDFs share one shader.
  std::string prefix;
  ParameterPassing parameters = ParameterPassing::Uniforms;
};

// --fresnel: how fresnel(f0, c) is expanded (docs/passes.md).
enum class FresnelExpansion { Schlick, Exact, SphericalGaussian };
// --precision: the precision the guards are chosen for.
enum class Precision { Float, Half };

// The pass options of brdf-opt (docs/passes.md).
struct PassOptions {
  FresnelExpansion fresnel = FresnelExpansion::Schlick;
  bool fastMath = false;     // --fast-math
  bool assumeFinite = false; // what --bind implies
  bool guard = true;         // --no-guard turns it off
  Precision precision = Precision::Float;
  double maxRelativeError = 0; // --max-rel-error; 0: no approximations
};

// -O level, -passes lists, pass options, --bind: what brdf-opt takes.
struct Pipeline {
  std::optional<unsigned> level;   // -O0..-O3, run first
  std::vector<std::string> passes; // each "a,b,c", run after the level's passes
  PassOptions passOptions;
  // "NAME=VALUE" or "NAME=r,g,b": parameters made constants before any
  // pass (specialisation); binding any implies passOptions.assumeFinite.
  std::vector<std::string> bindings;
  bool pruneInterface = false; // --prune-interface (bindings imply it)
  bool preciseMath = false;    // --precise-math
  bool verify = true;          // --disable-verify turns it off
};

// A value, or the diagnostics that say why there is none. Warnings come
// with a value too.
template <class T> struct Result {
  std::optional<T> value;
  Diagnostics diagnostics;

  explicit operator bool() const { return value.has_value(); }
  T &operator*() & { return *value; }
  const T &operator*() const & { return *value; }
  // By value from a temporary, so `for (auto &o : *compiler.emitAll(...))`
  // iterates a live vector, not one destroyed with the Result.
  T operator*() && { return std::move(*value); }
  T *operator->() { return &*value; }
  const T *operator->() const { return &*value; }
};

// One generated file: a name (the BRDF's name and the target's suffix,
// "ggx.frag") and its contents.
struct Output {
  std::string name;
  std::string text;
};

struct RegistryEntry {
  std::string name;
  std::string description;
};

// How to compile a source. `warnings` are the tools' -W options without
// the "-W": "no-shadow-builtin", "error", "error=direction-power",
// "no-everything" (language.md v1.2; an unknown name is an error).
struct CompileOptions {
  std::vector<std::string> warnings;
};

// How to evaluate: a direction whose length is not 1 within 1e-6 is an
// error, as in brdf-eval, unless `normalize` is set.
struct EvaluateOptions {
  bool normalize = false;
};

// One direction the sampler drew (Compiler::sample).
struct SampleValue {
  std::array<double, 3> wi{};
  double pdf = 0;
  std::array<double, 3> value{};
};

// The value's partial derivatives at pairs of directions
// (Compiler::gradient, docs/derivatives.md): names[k] is partial k's
// parameter component ("alpha", "kd.r"); values holds, per pair, r, g, b
// and then three numbers per partial.
struct GradientValues {
  std::vector<std::string> names;
  std::vector<double> values;
};

// "-O2" (a level) or "constfold,cse,dce" (a pass list) as a Pipeline; the
// pass names are checked when it runs.
Result<Pipeline> parsePipeline(std::string_view levelOrPasses);

// The tools' spellings of the emit options ("shader", "vertex", "450",
// "my_", "ubo"), as brdf-emit reads them; an unknown one is an error
// naming the option.
Result<EmitOptions> emitOptionsNamed(std::string_view emit, std::string_view stage = "fragment",
                                     std::string_view profile = "", std::string_view prefix = "",
                                     std::string_view parameters = "uniforms");

class Compiler {
public:
  Compiler();
  ~Compiler();
  Compiler(Compiler &&) noexcept;
  Compiler &operator=(Compiler &&) noexcept;

  // A .brdf source or textual IR (.bir), told apart by content.
  // `displayName` is what diagnostics call it; its stem names the BRDF
  // unless the source has @name.
  Result<Module> compile(std::string_view source, std::string_view displayName = "<memory>",
                         const CompileOptions &options = {}) const;
  // Reads `path` and compiles it; a file that cannot be read is an error.
  Result<Module> compileFile(const std::string &path, const CompileOptions &options = {}) const;

  // Runs a pipeline on `module` in place. The returned diagnostics hold an
  // error when a pass name, option or binding is wrong.
  Diagnostics optimize(Module &module, const Pipeline &pipeline) const;
  // "-O2", "-O0", ... or a pass list "constfold,cse,dce".
  Diagnostics optimize(Module &module, std::string_view levelOrPasses) const;

  // The text brdf-emit writes for `target` with these options.
  Result<std::string> emit(const Module &module, std::string_view target, const EmitOptions &options = {}) const;
  // Every file the target writes for a BRDF (GLSL: .frag and .vert; HLSL:
  // .ps.hlsl and .vs.hlsl; C++: .h), with `options` for everything but the
  // emit kind and the stage.
  Result<std::vector<Output>> emitAll(const Module &module, std::string_view target,
                                      const EmitOptions &options = {}) const;

  // The target's reflection, as data.
  Result<Reflection> reflect(const Module &module, std::string_view target = "glsl",
                             const EmitOptions &options = {}) const;

  // The reference interpreter (double precision) at `wi.size() / 3` pairs of
  // directions (xyz triples in the local frame, N = +z); returns r, g, b per
  // pair. `parameters` are brdf-eval's --param assignments: "ks=0.5",
  // "albedo=1,0.5,0"; the others take their defaults.
  Result<std::vector<double>> evaluate(const Module &module, std::span<const double> wi, std::span<const double> wo,
                                       const std::vector<std::string> &parameters = {},
                                       const EvaluateOptions &options = {}) const;

  // The value and its derivatives with respect to the parameters
  // `withRespectTo` (all float and colour ones when empty), as brdf-eval
  // --gradient: the module's own partials where it has them (a .bir of
  // brdf-opt --gradient), else derived from it, unoptimised; the module
  // is not changed.
  Result<GradientValues> gradient(const Module &module, std::span<const double> wi, std::span<const double> wo,
                                  const std::vector<std::string> &parameters = {},
                                  const std::vector<std::string> &withRespectTo = {},
                                  const EvaluateOptions &options = {}) const;

  // The BRDF's importance sampler (docs/sampling.md), as brdf-eval
  // --sample: for each (u1, u2) in [0, 1)^2 (pairs in `u`) and each
  // outgoing direction (xyz triples in `wo`, as many), the direction drawn,
  // its density per unit solid angle and the BRDF's value there (f_r; 0 and
  // 0 for a direction below the surface).
  Result<std::vector<SampleValue>> sample(const Module &module, std::span<const double> u,
                                          std::span<const double> wo,
                                          const std::vector<std::string> &parameters = {},
                                          const EvaluateOptions &options = {}) const;
  // The density the sampler draws each wi with, given its wo (brdf-eval --pdf).
  Result<std::vector<double>> pdf(const Module &module, std::span<const double> wi, std::span<const double> wo,
                                  const std::vector<std::string> &parameters = {},
                                  const EvaluateOptions &options = {}) const;
  // The sampler's strategy: its lobes joined by "+" ("cosine+ggx").
  std::string samplingStrategy(const Module &module) const;

  // The registered targets and passes.
  std::vector<RegistryEntry> targets() const;
  std::vector<RegistryEntry> passes() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace brdfc
