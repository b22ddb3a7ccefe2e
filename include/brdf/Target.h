// The one interface every backend implements, and the registry of targets.
#pragma once
#include "brdf/Expected.h"
#include "brdf/Function.h"
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace brdf {

// What a target writes: a complete shader (or module, or header), the
// function alone, the reflection JSON, or an engine's material file that
// holds the shader with the parameters' values (Godot's .tres).
// Gradient: the shader (the C++ header) with the value's partial
// derivatives too (docs/derivatives.md); only targets that say so write it.
enum class EmitKind { Shader, Function, Reflection, Material, Gradient };
// "shader", "function", "reflection", "material", "gradient": the --emit spellings.
std::string_view emitKindName(EmitKind kind);
enum class ShaderStage { Fragment, Vertex };
// --params: how the parameters reach the function.
enum class ParameterPassing {
  Uniforms, // globals: uniforms, a constant buffer (the default)
  Struct,   // one struct argument, for engines that own their uniform layout
  // GLSL: the uniforms as members of one std140 uniform block, whose
  // offsets the reflection gives (HLSL's constant buffer already is one).
  UniformBlock,
};

// "uniforms", "struct", "ubo": the --params spellings; nullopt for another.
std::optional<ParameterPassing> parameterPassingNamed(std::string_view name);

struct TargetOptions;
class OperationTable; // targets/Common/OperationTable.h

// The spellings the tools (--emit, --stage, --params, --prefix) and the
// Python module share: fills `options`, or fails naming the option as
// `--emit`, `--stage`, ... .
Status targetOptionsNamed(std::string_view emit, std::string_view stage, std::string_view profile,
                               std::string_view prefix, std::string_view parameters, TargetOptions &options);

struct TargetOptions {
  EmitKind emit = EmitKind::Shader;
  ShaderStage stage = ShaderStage::Fragment;
  std::string profile; // target-specific ("330", "450", ...); "" for the default
  // Starts every global name the target emits (function, helpers,
  // uniforms, constant buffer), so several BRDFs share one shader.
  std::string prefix;
  ParameterPassing parameters = ParameterPassing::Uniforms;
};

// One file a target writes for a BRDF: a suffix for the BRDF's name and
// the options that emit it.
struct TargetOutput {
  std::string suffix; // ".frag", ".330.frag", ".ps.hlsl", ".h", Unity ".hlsl", Unreal ".ush" and ".custom-node.hlsl"
  TargetOptions options;
};

// An output of a complete shader or function for one stage, in `profile`.
TargetOutput targetOutput(std::string suffix, EmitKind emit, ShaderStage stage, const std::string &profile);

class Target {
public:
  virtual ~Target() = default;
  virtual std::string_view name() const = 0;
  // How this target spells the call-like operations (its own table, or the
  // language's it is written in): the unit tests check every registered
  // target's table against Opcodes.def, so a new target is checked too.
  virtual const OperationTable &operations() const = 0;
  // The generated text, or why this target cannot write it with these
  // options. A kind the target does not write (supports()) fails here with
  // unsupportedKind()'s message, so no target refuses each kind itself.
  Expected<std::string> emit(const Function &f, const TargetOptions &options) const;
  // Whether emit() writes this kind at all (a shader, the function alone,
  // the reflection JSON, a material file). Tests that go over every target
  // ask this rather than assume every kind, and check that emit() fails for
  // the kinds a target leaves out (test/unit/TargetTests.cpp). By default
  // every kind but a material file, which only an engine's target writes.
  virtual bool supports(EmitKind kind) const { return kind != EmitKind::Material && kind != EmitKind::Gradient; }
  // Why this target does not write `kind` and what to use instead; by
  // default, the kinds it does write.
  virtual std::string unsupportedKind(EmitKind kind) const;
  // The files this target writes for one BRDF (a GLSL pair, an HLSL pair,
  // a C++ header...): what a scene writes per material, what the library's
  // emitAll returns and what brdf_add_shaders generates (brdf-emit
  // --list-outputs). `profile` is the target's dialect ("" for its
  // default). Unless a target says otherwise: one shader, ".<name>".
  virtual std::vector<TargetOutput> outputs(const std::string &profile) const {
    return {targetOutput("." + std::string(name()), EmitKind::Shader, ShaderStage::Fragment, profile)};
  }

protected:
  // What emit() calls for a kind the target supports.
  virtual Expected<std::string> generate(const Function &f, const TargetOptions &options) const = 0;
};

struct TargetInfo {
  std::string_view name;
  std::string_view description;
  std::unique_ptr<Target> (*create)();
};

const std::vector<TargetInfo> &registeredTargets();
std::unique_ptr<Target> createTarget(std::string_view name);
std::string knownTargetList();

} // namespace brdf
