// three.js TSL backend: one ES module per BRDF for three.js's
// WebGPURenderer, whose materials are node graphs written in TSL (three's
// shading language, JavaScript calls that build the graph it compiles to
// WGSL on WebGPU and to GLSL on its WebGL 2 fallback). The module exports
// the BRDF as a TSL function, a LightingModel whose direct() evaluates it
// for each of the scene's lights, a NodeMaterial that uses that model, and
// the same createMaterial/setParameter pair as the threejs target.
// The function is the shared printer's, with TSL's two tables: its calls
// (TslOperations.def) and, since JavaScript has no operators on nodes,
// the operators as calls (TslOperators.def).
// Interface: docs/targets/threejs-tsl.md.
#include "CLikeEmitter.h"
#include "Reflection.h"
#include "TargetSupport.h"
#include "ThreeJsModule.h"
#include "brdf/JsonText.h"
#include "brdf/Target.h"
#include <numbers>
#include <set>

namespace brdf {
namespace {

const OperationTable &tslOperations() {
  static const OperationSpelling rows[] = {
#include "TslOperations.def"
  };
  static const OperationTable table(rows);
  return table;
}

const OperationTable &tslOperators() {
  static const OperationSpelling rows[] = {
#include "TslOperators.def"
  };
  static const OperationTable table(rows);
  return table;
}

// What the module imports from three/tsl: every function the two tables
// call, the constructors the printer writes, and what direct() reads.
const std::set<std::string> &importedNames() {
  static const std::set<std::string> names = [] {
    std::set<std::string> out = {"float",       "vec3", "uniform", "normalView", "positionViewDirection",
                                 "tangentView", "bitangentView"};
    for (const OperationTable *table : {&tslOperations(), &tslOperators()})
      for (unsigned i = 0; i < kOpcodeCount; ++i) {
        std::string_view form = table->form(Opcode(i));
        size_t paren = form.find('(');
        // A helper ($h) is the module's own function, not TSL's.
        if (paren != std::string_view::npos && !table->callsHelper(Opcode(i)))
          out.insert(std::string(form.substr(0, paren)));
      }
    return out;
  }();
  return names;
}

class TslEmitter final : public CLikeEmitter {
public:
  TslEmitter() : CLikeEmitter(tslOperations(), &tslOperators()) {}
  // The entry function is exported, so a user's own TSL can call it.
  void exportFunction(const std::string &name) { exported_ = name; }

protected:
  // TSL's constructors: float(x) and vec3(x, y, z) build nodes.
  std::string typeName(Type t) const override { return t == Type::Vec3 ? "vec3" : "float"; }
  bool isReserved(const std::string &name) const override {
    // JavaScript's reserved words and the names a module may not rebind
    // (ECMAScript 2024, 13.1 and strict mode), the module's own exports
    // and imports, and the builtin directions.
    static const std::set<std::string> words = {
        "await", "break", "case", "catch", "class", "const", "continue", "debugger", "default", "delete", "do",
        "else", "enum", "export", "extends", "false", "finally", "for", "function", "if", "import", "in",
        "instanceof", "new", "null", "return", "super", "switch", "this", "throw", "true", "try", "typeof", "var",
        "void", "while", "with", "yield", "let", "static", "implements", "interface", "package", "private",
        "protected", "public", "arguments", "eval", "undefined", "NaN", "Infinity", "globalThis", "Math",
        "Object", "Number", "Array", "Error", "THREE", "reflection", "createMaterial", "setParameter",
        "setVector", "BrdfLightingModel", "BrdfMaterial", "I", "O", "N", "H", "R", "T", "B"};
    return words.count(name) != 0 || importedNames().count(name) != 0;
  }
  std::string declareLocal(Type, const std::string &name, const std::string &value) const override {
    return "const " + name + " = " + value + ";";
  }
  std::string functionHeader(Type, const std::string &name, const std::vector<Argument> &args) const override {
    std::string list;
    for (const Argument &a : args)
      list += (list.empty() ? "" : ", ") + a.name;
    return std::string(name == exported_ ? "export " : "") + "function " + name + "(" + list + ")";
  }
  // JavaScript has one function per name.
  bool hasOverloading() const override { return false; }

private:
  std::string exported_;
};

// The lighting model and the material: what three.js's node system calls.
std::string lightingModel(const Function &f, const std::string &entry) {
  std::string out =
      "// three.js calls direct() once per light of the scene and per pixel, with\n"
      "// lightDirection (toward the light) in view space, where normalView and\n"
      "// positionViewDirection (toward the camera) are, and lightColor: the light's\n"
      "// colour times its intensity and falloff.\n"
      "export class BrdfLightingModel extends THREE.LightingModel {\n"
      "  // `parameters`: the BRDF's uniform nodes, in reflection order.\n"
      "  constructor(parameters) {\n"
      "    super();\n"
      "    this.parameters = parameters;\n"
      "  }\n\n"
      "  direct({ lightDirection, lightColor, reflectedLight }) {\n"
      "    const N = normalize(normalView);\n"
      "    const I = normalize(lightDirection);\n"
      "    const O = normalize(positionViewDirection);\n";
  if (f.tangentFrame)
    out += "    // The interpolated tangent is no longer orthogonal to N: Gram-Schmidt, and B\n"
           "    // from N x T with the bitangent's sign, as brdf-render builds the frame.\n"
           "    const T = normalize(sub(tangentView, mul(N, dot(N, tangentView))));\n"
           "    const B = mul(cross(N, T), sub(mul(step(0.0, dot(cross(N, T), bitangentView)), 2.0), 1.0));\n";
  out += "    const value = " + entry + "(" + CLikeEmitter::builtinArguments(f) + ", ...this.parameters);\n";
  if (f.cosineIncluded)
    out += "    // @cosine: the formula already holds the cosine factor.\n"
           "    reflectedLight.directDiffuse.addAssign(mul(value, lightColor));\n";
  else
    out += "    reflectedLight.directDiffuse.addAssign(mul(mul(value, max(dot(N, I), 0.0)), lightColor));\n";
  return out + "  }\n}\n";
}

constexpr const char *kMaterial = R"js(
// A NodeMaterial the scene's lights shade through BrdfLightingModel. Its
// parameters are TSL uniform nodes in material.uniforms, under their
// uniform names (reflection.parameters[i].uniform), as a ShaderMaterial's.
export class BrdfMaterial extends THREE.NodeMaterial {
  static get type() { return 'BrdfMaterial'; }

  constructor() {
    super();
    this.isBrdfMaterial = true;
    this.lights = true;
    this.name = reflection.name;
    this.uniforms = {};
    for (const p of reflection.parameters)
      this.uniforms[p.uniform] = uniform(p.type === 'color' ? new THREE.Color(...p.default) : Number(p.default));
  }

  setupLightingModel() {
    return new BrdfLightingModel(reflection.parameters.map((p) => this.uniforms[p.uniform]));
  }
}

// createMaterial({ parameters: { NAME: VALUE, ... } }) returns a
// BrdfMaterial. Parameters are named as in the source
// (reflection.parameters[i].name) and default to the source's defaults: a
// colour is a THREE.Color or [r, g, b] (linear), a bool true or false, a
// float a number. The scene's lights light it (reflection.threejs.light
// says which light reproduces brdf-render's picture).
export function createMaterial(options = {}) {
  for (const key of Object.keys(options))
    if (key !== 'parameters')
      throw new Error(`createMaterial: unknown option '${key}' (the one option is parameters; the scene's lights light a TSL material)`);
  const material = new BrdfMaterial();
  for (const [name, value] of Object.entries(options.parameters ?? {}))
    setParameter(material, name, value);
  return material;
}

)js";

class TslTarget final : public Target {
public:
  std::string_view name() const override { return "threejs-tsl"; }
  const OperationTable &operations() const override { return tslOperations(); }
  std::vector<TargetOutput> outputs(const std::string &profile) const override {
    return {targetOutput(".mjs", EmitKind::Shader, ShaderStage::Fragment, profile)};
  }

  Expected<std::string> generate(const Function &f, const TargetOptions &options) const override {
    if (!options.profile.empty())
      return failure("the threejs-tsl target has no profiles: three.js compiles its TSL to WGSL (WebGPU) or GLSL "
                     "(its WebGL 2 fallback)");
    if (options.stage == ShaderStage::Vertex)
      return failure("the threejs-tsl target writes a lighting model; three.js's node material writes the vertex "
                     "stage: --stage does not apply");
    if (options.parameters != ParameterPassing::Uniforms)
      return failure("the threejs-tsl target keeps the parameters in the material's uniform nodes; --params=" +
                     std::string(options.parameters == ParameterPassing::Struct ? "struct" : "ubo") +
                     " does not apply");
    // WebGPU's WGSL has no infinite or NaN literal, and three.js writes
    // TSL's numbers into it as they are.
    if (std::string error = nonFiniteConstantError(f, "WGSL", "threejs-tsl"); !error.empty())
      return failure(error);
    TslEmitter emitter;
    emitter.configure(options);
    emitter.passParametersAsArguments();
    std::vector<std::string> names = emitter.assignParamNames(f);
    std::string entry = emitter.entryName(f);
    emitter.exportFunction(entry);
    Expected<std::string> function = emitter.emitFunction(f, entry);
    if (!function)
      return forward(function);
    nlohmann::ordered_json j = reflect(f, "threejs-tsl", entry, names);
    j["threejs"] = threeJson(f);
    if (options.emit == EmitKind::Reflection)
      return jsonText(j);
    std::string header = generatedHeader(f, options.emit == EmitKind::Function
                                                ? "the BRDF as a TSL function (three.js), with its imports"
                                                : "an ES module with a three.js TSL lighting model and NodeMaterial "
                                                  "(WebGPURenderer)") +
                         "// Interface: docs/targets/threejs-tsl.md\n";
    std::string imports = "import {";
    for (const std::string &name : importedNames())
      imports += " " + name + ",";
    imports.back() = ' ';
    imports += "} from 'three/tsl';\n";
    std::string functionComment = "// The BRDF f_r(" + CLikeEmitter::builtinArguments(f) +
                                  (f.params.empty() ? "" : ", parameters...") +
                                  ") as a TSL function of nodes\n"
                                  "// (the directions in any one frame, uniform nodes or numbers): a vec3 node.\n";
    if (options.emit == EmitKind::Function)
      return header + imports + "\n" + functionComment + *function;
    std::string reflection = jsonText(j);
    reflection.pop_back(); // the final newline, before the ';'
    return header + "import * as THREE from 'three/webgpu';\n" + imports +
           "\n// What the material holds: the parameters (name, uniform, type, default,\n"
           "// range, widget, scale) and the light that reproduces brdf-render's picture.\n"
           "export const reflection = " +
           reflection + ";\n\n" + functionComment + *function + "\n" + lightingModel(f, entry) + kMaterial +
           std::string(threeJsParameterSetters()) + "export default createMaterial;\n";
  }

private:
  static nlohmann::ordered_json threeJson(const Function &f) {
    nlohmann::ordered_json attributes = nlohmann::ordered_json::array({"position", "normal"});
    if (f.tangentFrame)
      attributes.push_back("tangent");
    // As brdf-render: pi for an f_r file, so a white Lambertian shows its
    // albedo, and 1 for an @cosine file, whose formula is the shading value.
    double intensity = f.cosineIncluded ? 1.0 : std::numbers::pi;
    return {{"factory", "createMaterial"},
            {"material", "NodeMaterial"},
            {"lighting_model", "BrdfLightingModel"},
            {"renderer", "WebGPURenderer"},
            {"three", "0.187.0"},
            {"attributes", attributes},
            {"light", {{"type", "PointLight"}, {"position", {2.5, 3.0, 4.0}}, {"intensity", intensity}, {"decay", 0}}}};
  }
};

} // namespace

std::unique_ptr<Target> createTslTarget() { return std::make_unique<TslTarget>(); }

} // namespace brdf
