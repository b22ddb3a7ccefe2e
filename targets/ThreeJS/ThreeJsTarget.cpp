// three.js backend: one ES module per BRDF that exports a factory for a
// THREE.ShaderMaterial (GLSL ES 3.00, `glslVersion: THREE.GLSL3`), its
// vertex and fragment shaders, and the reflection JSON a GUI builds its
// sliders from. The GLSL is the GLSL target's printer (the function, the
// parameter uniforms, the shader body); only the wrapper is three.js's:
// three.js prepends `#version 300 es`, the precision and its own
// uniforms and attributes (modelMatrix, cameraPosition, position, ...) to
// a ShaderMaterial's code, so the shaders use those names and declare
// nothing three.js already does. Interface: docs/targets/threejs.md.
#include "GlslEmitter.h"
#include "ThreeJsModule.h"
#include "Reflection.h"
#include "GlslGlue.h"
#include "TargetSupport.h"
#include "brdf/JsonText.h"
#include "ShaderTarget.h"
#include <numbers>
#include <set>

namespace brdf {
namespace {

// GLSL's rules, plus every name three.js's ShaderMaterial prefix declares
// or #defines (three r187, WebGLProgram.js and the colour-space and
// tone-mapping chunks it includes): a parameter of that name would clash
// with it or be rewritten by the preprocessor.
class ThreeJsGlslEmitter final : public GlslEmitter {
protected:
  bool isReserved(const std::string &name) const override {
    static const std::set<std::string> three = {
        "modelMatrix", "modelViewMatrix", "projectionMatrix", "viewMatrix", "normalMatrix", "cameraPosition",
        "isOrthographic", "position", "normal", "uv", "uv1", "uv2", "uv3", "tangent", "color", "skinIndex",
        "skinWeight", "instanceMatrix", "instanceColor", "morphTexture", "pc_fragColor", "gl_FragColor",
        "SHADER_TYPE", "SHADER_NAME", "HIGH_PRECISION", "TONE_MAPPING", "OPAQUE", "DITHERING", "DOUBLE_SIDED",
        "FLIP_SIDED", "PREMULTIPLIED_ALPHA", "USE_TANGENT", "USE_COLOR", "USE_FOG", "saturate", "toneMapping",
        "toneMappingExposure", "linearToOutputTexel", "luminance", "sRGBTransferEOTF", "sRGBTransferOETF",
        "LinearTransferOETF", "LinearToneMapping", "ReinhardToneMapping", "CineonToneMapping",
        "ACESFilmicToneMapping", "AgXToneMapping", "NeutralToneMapping", "CustomToneMapping", "RRTAndODTFit",
        "agxDefaultContrastApprox", "LINEAR_REC2020_TO_LINEAR_SRGB", "LINEAR_SRGB_TO_LINEAR_REC2020",
        "texture2D", "textureCube", "texture2DProj", "texture2DLodEXT", "texture2DProjLodEXT",
        "textureCubeLodEXT", "texture2DGradEXT", "texture2DProjGradEXT", "textureCubeGradEXT",
        "gl_FragDepthEXT"};
    return GlslEmitter::isReserved(name) || three.count(name) != 0;
  }
};

// GLSL inside a JavaScript template literal: a backquote, `${` and a
// backslash would end it or be interpreted.
std::string templateLiteral(const std::string &text) {
  std::string out = "`";
  for (size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (c == '`' || c == '\\' || (c == '$' && i + 1 < text.size() && text[i + 1] == '{'))
      out += '\\';
    out += c;
  }
  return out + "`";
}

// three.js's names: it declares the attributes and matrices itself
// (modelMatrix, viewMatrix, projectionMatrix, normalMatrix) and sets
// cameraPosition; the varyings and the light are GLSL's.
class ThreeJsGlue final : public GlslGlue {
public:
  std::string input(VertexInput v) const override { return nameOf(v); }
  // three.js's uniforms have the interface's own names (modelMatrix,
  // normalMatrix), and it has no view-projection product.
  std::string scene(SceneValue v) const override {
    if (v == SceneValue::ViewProjectionMatrix)
      return "projectionMatrix * viewMatrix";
    if (v == SceneValue::ModelMatrix || v == SceneValue::NormalMatrix)
      return nameOf(v);
    return GlslGlue::scene(v);
  }

protected:
  std::string worldNormal() const override { return "normalize((normalMatrix * normal) * mat3(viewMatrix))"; }
  std::string worldNormalComment() const override {
    return "  // normalMatrix takes a normal to view space; the view matrix is a rigid\n"
           "  // motion, so its transpose (v * M is M's transpose times v) takes it on\n"
           "  // to world space, where the light and camera are.\n";
  }
};

std::string vertexShader(const Function &f, const ShaderInterface &s) {
  ThreeJsGlue glue;
  std::string out = generatedHeader(f, "the three.js material's vertex shader") +
                    "// three.js prepends #version 300 es, the precision, position, normal and the\n"
                    "// matrices (modelMatrix, viewMatrix, projectionMatrix, normalMatrix).\n";
  if (s.tangentFrame)
    out += "#ifndef USE_TANGENT\n"
           "in vec4 tangent; // xyz: tangent, w: bitangent sign (BufferGeometry.computeTangents())\n"
           "#endif\n";
  return out + "\n" + glue.varyingDeclarations(s, /*vertexStage=*/true) + "\nvoid main() {\n" +
         glue.vertexStatements(s) + "}\n";
}

std::string fragmentShader(const Function &f, const ShaderInterface &s, const std::string &function) {
  ThreeJsGlue glue;
  std::string out = generatedHeader(f, "the three.js material's fragment shader") +
                    "// three.js prepends #version 300 es, the precision, cameraPosition and its\n"
                    "// colour-space and tone-mapping functions.\n\n";
  if (!s.parameters.empty())
    out += "// Parameters (createMaterial sets them)\n" + glslParameterUniforms(s, /*es=*/true) + "\n";
  out += glue.sceneUniform(SceneValue::LightPosition, /*commented=*/true) +
         glue.sceneUniform(SceneValue::LightIntensity, /*commented=*/false) +
         "// three.js sets cameraPosition, in world space, for every ShaderMaterial.\n"
         "#define brdf_CameraPosition cameraPosition\n\n" +
         glue.varyingDeclarations(s, /*vertexStage=*/false);
  out += "layout(location = 0) out vec4 brdf_FragColor;\n\n" + function + "\nvoid main() {\n";
  ShaderBody body = glue.fragmentStatements(s);
  return out + body.statements + "  vec4 radiance = vec4(" + body.radiance +
         ", 1.0);\n"
         "  // The renderer's tone mapping and output colour space, as three.js's own\n"
         "  // materials apply them (no tone mapping and sRGB by default).\n"
         "#ifdef TONE_MAPPING\n"
         "  radiance.rgb = toneMapping(radiance.rgb);\n"
         "#endif\n"
         "  brdf_FragColor = linearToOutputTexel(radiance);\n}\n";
}

// The module's JavaScript: the same for every BRDF, driven by the
// reflection it exports, so a GUI and the factory agree on every name.
constexpr const char *kFactory = R"js(
// createMaterial({ parameters: { NAME: VALUE, ... }, lightPosition, lightIntensity })
// returns a THREE.ShaderMaterial. Parameters are named as in the source
// (reflection.parameters[i].name) and default to the source's defaults: a
// colour is a THREE.Color or [r, g, b] (linear), a bool true or false, a
// float a number. lightPosition (world space) is a THREE.Vector3 or
// [x, y, z]; lightIntensity a number or [r, g, b].
export function createMaterial(options = {}) {
  const known = new Set(['parameters', 'lightPosition', 'lightIntensity']);
  for (const key of Object.keys(options))
    if (!known.has(key))
      throw new Error(`createMaterial: unknown option '${key}' (the options are ${[...known].join(', ')})`);
  const uniforms = {
    [reflection.threejs.uniforms.light_position]: { value: new THREE.Vector3(...reflection.threejs.light_position) },
    [reflection.threejs.uniforms.light_intensity]: { value: new THREE.Vector3().setScalar(reflection.threejs.light_intensity) },
  };
  for (const p of reflection.parameters)
    uniforms[p.uniform] = { value: p.type === 'color' ? new THREE.Color(...p.default) : Number(p.default) };
  // three.js puts the name in a #define line: printable ASCII only.
  const name = reflection.name.replace(/[^\x20-\x7e]|\\/g, '?');
  const material = new THREE.ShaderMaterial({ name, glslVersion: THREE.GLSL3, uniforms, vertexShader, fragmentShader });
  for (const [name, value] of Object.entries(options.parameters ?? {}))
    setParameter(material, name, value);
  if (options.lightPosition !== undefined)
    setVector(material.uniforms[reflection.threejs.uniforms.light_position].value, options.lightPosition, 'lightPosition');
  if (options.lightIntensity !== undefined)
    setVector(material.uniforms[reflection.threejs.uniforms.light_intensity].value, options.lightIntensity, 'lightIntensity');
  return material;
}

)js";

class ThreeJsTarget final : public ShaderTarget<ThreeJsGlslEmitter> {
public:
  std::string_view name() const override { return "threejs"; }
  // A whole ES module, or its reflection; the function alone is the GLSL target's.
  bool supports(EmitKind kind) const override { return kind == EmitKind::Shader || kind == EmitKind::Reflection; }
  std::string unsupportedKind(EmitKind kind) const override {
    if (kind == EmitKind::Function)
      return "the threejs target writes a whole ES module; for the GLSL ES function alone use "
             "--target=glsl --profile=es300 --emit=function";
    return Target::unsupportedKind(kind);
  }
  // An ES module, which a page imports by file name.
  std::vector<TargetOutput> outputs(const std::string &profile) const override {
    return {targetOutput(".mjs", EmitKind::Shader, ShaderStage::Fragment, profile)};
  }

protected:
  // The glue's own names: the light and camera, the output and the varyings.
  void reserveNames(ThreeJsGlslEmitter &emitter, const TargetOptions &) const override {
    ThreeJsGlue glue;
    for (SceneValue v : {SceneValue::LightPosition, SceneValue::CameraPosition, SceneValue::LightIntensity})
      emitter.reserveName(glue.scene(v));
    for (Varying v : {Varying::WorldPosition, Varying::Normal, Varying::Tangent, Varying::Bitangent})
      emitter.reserveName(glue.varyingOut(v));
    emitter.reserveName("brdf_FragColor");
  }

  Expected<std::string> print(const Function &f, ShaderInterface &interface, ThreeJsGlslEmitter &emitter,
                              const TargetOptions &options) const override {
    if (!options.profile.empty())
      return failure("the threejs target has no profiles: it writes GLSL ES 3.00 (WebGL 2)");
    if (options.stage == ShaderStage::Vertex)
      return failure("the threejs target writes both stages in one module: --stage does not apply");
    if (options.parameters != ParameterPassing::Uniforms)
      return failure("the threejs target keeps the parameters in the material's uniforms; --params=" +
                     std::string(options.parameters == ParameterPassing::Struct ? "struct" : "ubo") +
                     " does not apply");
    const std::string &entry = interface.entry;
    std::vector<std::string> names = interface.parameterNames();
    Expected<std::string> emitted = emitter.emitFunction(f, entry);
    if (!emitted)
      return forward(emitted);
    std::string function = std::move(*emitted);
    nlohmann::ordered_json j = reflect(f, "threejs", entry, names);
    j["threejs"] = threeJson(interface);
    if (options.emit == EmitKind::Reflection)
      return jsonText(j);
    std::string reflection = jsonText(j);
    reflection.pop_back(); // the final newline, before the ';'
    return generatedHeader(f, "an ES module with a THREE.ShaderMaterial factory (GLSL ES 3.00)") +
           "// Interface: docs/targets/threejs.md\n"
           "import * as THREE from 'three';\n\n"
           "// What the material holds: the parameters (name, uniform, type, default,\n"
           "// range, widget, scale), the light's uniforms and the attributes it reads.\n"
           "export const reflection = " +
           reflection + ";\n\nexport const vertexShader = " + templateLiteral(vertexShader(f, interface)) +
           ";\n\nexport const fragmentShader = " + templateLiteral(fragmentShader(f, interface, function)) + ";\n" +
           kFactory + std::string(threeJsParameterSetters()) + "export default createMaterial;\n";
  }

private:
  static nlohmann::ordered_json threeJson(const ShaderInterface &s) {
    ThreeJsGlue glue;
    nlohmann::ordered_json attributes = nlohmann::ordered_json::array();
    for (VertexInput v : s.vertexInputs)
      attributes.push_back(glue.input(v));
    // As brdf-render: pi for an f_r file, so a white Lambertian shows its
    // albedo (three.js's own lights are scaled the same way), and 1 for an
    // @cosine file, whose formula is the shading value.
    double intensity = s.cosineIncluded ? 1.0 : std::numbers::pi;
    return {{"factory", "createMaterial"},
            {"material", "ShaderMaterial"},
            {"glsl_version", "300 es"},
            {"attributes", attributes},
            {"uniforms",
             {{"light_position", "brdf_LightPosition"},
              {"light_intensity", "brdf_LightIntensity"},
              {"camera_position", "cameraPosition"}}},
            {"light_position", {2.5, 3.0, 4.0}},
            {"light_intensity", intensity}};
  }
};

} // namespace

std::unique_ptr<Target> createThreeJsTarget() { return std::make_unique<ThreeJsTarget>(); }

} // namespace brdf
