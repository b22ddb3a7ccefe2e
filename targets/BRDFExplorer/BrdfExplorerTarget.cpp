// BRDF Explorer backend (Disney's BRDF Explorer): an "analytic" .brdf file
// with a parameters section and a shader section defining
//   vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)
// with L = I, V = O, X = T, Y = B. Its GLSL is the GLSL target's printer.
// The loader skips every line whose first non-blank character is '#', so the
// shader holds no preprocessor lines and no '#' comments (it uses //), and
// the '#' lines outside the sections are free comments.
#include "GlslEmitter.h"
#include "brdf/JsonText.h"
#include "Reflection.h"
#include "ShaderInterface.h"
#include "TargetSupport.h"
#include "brdf/NumberFormat.h"
#include "brdf/Target.h"
#include <algorithm>

namespace brdf {
namespace {

// Uniforms BRDF Explorer declares itself; a parameter of the same name is
// renamed.
const char *const kExplorerUniforms[] = {"incidentVector", "incidentTheta", "incidentPhi", "brightness",
                                         "gamma", "exposure", "useNDotL", "useThetaHSquared", "showChroma",
                                         "logPlot", "BRDF", "L", "V", "X", "Y"};

class BrdfExplorerTarget final : public Target {
public:
  std::string_view name() const override { return "brdf-explorer"; }
  // One whole .brdf file, or its reflection; no function alone.
  bool supports(EmitKind kind) const override { return kind == EmitKind::Shader || kind == EmitKind::Reflection; }
  const OperationTable &operations() const override { return glslOperations(); }
  // BRDF Explorer opens .brdf files; ".explorer" keeps the file from taking
  // the name of the source it is generated from.
  std::vector<TargetOutput> outputs(const std::string &profile) const override {
    return {targetOutput(".explorer.brdf", EmitKind::Shader, ShaderStage::Fragment, profile)};
  }

  Expected<std::string> generate(const Function &f, const TargetOptions &options) const override {
    if (!options.profile.empty() || options.stage == ShaderStage::Vertex || !options.prefix.empty() ||
        options.parameters != ParameterPassing::Uniforms)
      return failure("the brdf-explorer target writes one whole .brdf file for one BRDF: no profile, stage, "
                     "--prefix or --params=struct|ubo");
    GlslEmitter emitter;
    for (const char *name : kExplorerUniforms)
      emitter.reserveName(name);
    std::vector<std::string> names = emitter.assignParamNames(f);
    // BRDF Explorer declares a bool parameter as `uniform bool` (a
    // checkbox); the formula reads it as a number, 1 or 0.
    std::vector<std::string> references = names;
    for (size_t i = 0; i < f.params.size(); ++i)
      if (f.params[i].kind == ParamKind::Bool)
        references[i] = "float(" + names[i] + ")";
    emitter.setParamReferences(references);
    std::string entry = "brdf_" + snakeCaseIdentifier(f.name);
    if (options.emit == EmitKind::Reflection)
      return jsonText(reflect(f, "brdf-explorer", "BRDF", names));

    std::string out = "analytic\n\n" + generatedHeader(f, "a BRDF Explorer analytic BRDF", "# ");
    for (size_t i = 0; i < f.params.size(); ++i)
      if (names[i] != f.params[i].name)
        out += "# parameter '" + f.params[i].name + "' is named '" + names[i] +
               "' here: BRDF Explorer or GLSL reserves '" + f.params[i].name + "'\n";
    out += "\n::begin parameters\n";
    for (size_t i = 0; i < f.params.size(); ++i) {
      const Parameter &p = f.params[i];
      if (p.kind == ParamKind::Color) {
        out += "color " + names[i] + " " + defaultValueText(p, {"", " ", ""}) + "\n";
        continue;
      }
      if (p.kind == ParamKind::Bool) {
        // The loader reads the default with `>>` into a bool: 1 or 0.
        out += "bool " + names[i] + " " + (p.defaultValue[0] != 0 ? "1" : "0") + "\n";
        continue;
      }
      // A parameter without a range gets a slider from min(0, default) to
      // max(1, 2 default).
      double d = p.defaultValue[0];
      double lo = p.range ? p.range->first : std::min(0.0, d);
      double hi = p.range ? p.range->second : std::max(1.0, 2 * d);
      out += "float " + names[i] + " " + formatShortest(lo) + " " + formatShortest(hi) + " " + formatShortest(d) + "\n";
    }
    out += "::end parameters\n\n::begin shader\n\n";
    Expected<std::string> emitted = emitter.emitFunction(f, entry);
    if (!emitted)
      return forward(emitted);
    std::string function = std::move(*emitted);
    out += function + "\n";
    out += "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)\n{\n";
    std::vector<std::string> arguments(kBuiltinCount);
    arguments[unsigned(Builtin::I)] = "L";
    arguments[unsigned(Builtin::O)] = "V";
    arguments[unsigned(Builtin::N)] = "N";
    arguments[unsigned(Builtin::T)] = "X";
    arguments[unsigned(Builtin::B)] = "Y";
    std::string call = entry + "(" + CLikeEmitter::builtinArguments(f, arguments) + ")";
    if (f.cosineIncluded)
      // BRDF Explorer wants f_r and applies N.L itself (useNDotL).
      out += "  // @cosine: the formula holds max(0, N.L); BRDF Explorer wants f_r.\n"
             "  return " + call + " / max(dot(N, L), 1e-6);\n";
    else
      out += "  return " + call + ";\n";
    out += "}\n\n::end shader\n";
    return out;
  }
};

} // namespace

std::unique_ptr<Target> createBrdfExplorerTarget() { return std::make_unique<BrdfExplorerTarget>(); }

} // namespace brdf
