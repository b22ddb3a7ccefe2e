// Godot backend: a spatial shader whose light() function is the BRDF, for
// Godot 4 (`.gdshader`, the default profile "4") and Godot 3 (`.shader`,
// profile "3"). Godot calls light() once per light and pixel with the
// directions in view space, so the shader needs no light or camera
// uniforms; the tangent frame (for an anisotropic BRDF) comes from the
// mesh's TANGENT and BINORMAL through varyings, since light() has neither.
// The shading language is GLSL ES 3.0's, so the BRDF function is the GLSL
// target's printer; what differs is here: no overloading (Godot rejects a
// second function of the same name), Godot's own reserved names, and the
// uniform hints. Interface and conventions: docs/targets/godot.md.
#include "GlslEmitter.h"
#include "Reflection.h"
#include "GlslGlue.h"
#include "TargetSupport.h"
#include "brdf/JsonText.h"
#include "brdf/NumberFormat.h"
#include "ShaderTarget.h"
#include <set>

namespace brdf {
namespace {

enum class GodotVersion { Godot3, Godot4 };

class GodotEmitter final : public GlslEmitter {
protected:
  bool isReserved(const std::string &name) const override {
    // The shading language's keywords and hints (3.x and 4.x), its
    // processor functions, and the built-ins of a spatial shader's stages.
    static const std::set<std::string> godot = {
        "shader_type", "render_mode", "instance", "global", "group_uniforms", "hint_range", "hint_color",
        "hint_albedo", "hint_black", "hint_white", "hint_black_albedo", "hint_normal", "hint_aniso",
        "hint_anisotropy", "source_color", "hint_default_white", "hint_default_black",
        "hint_default_transparent", "hint_roughness_r", "hint_roughness_g", "hint_roughness_b",
        "hint_roughness_a", "hint_roughness_normal", "hint_roughness_gray", "hint_screen_texture",
        "hint_depth_texture", "hint_normal_roughness_texture", "hint_enum", "filter_nearest", "filter_linear",
        "filter_nearest_mipmap", "filter_linear_mipmap", "filter_nearest_mipmap_anisotropic",
        "filter_linear_mipmap_anisotropic", "repeat_enable", "repeat_disable", "samplerExternalOES",
        "vertex", "fragment", "light", "start", "process", "sky", "fog",
        "TIME", "PI", "TAU", "E", "VERTEX", "NORMAL", "TANGENT", "BINORMAL", "UV", "UV2", "COLOR",
        "POINT_SIZE", "INSTANCE_ID", "INSTANCE_CUSTOM", "VERTEX_ID", "ROUGHNESS", "WORLD_MATRIX",
        "MODEL_MATRIX", "MODEL_NORMAL_MATRIX", "INV_CAMERA_MATRIX", "CAMERA_MATRIX", "VIEW_MATRIX",
        "INV_VIEW_MATRIX", "PROJECTION_MATRIX", "INV_PROJECTION_MATRIX", "MODELVIEW_MATRIX",
        "MODELVIEW_NORMAL_MATRIX", "VIEWPORT_SIZE", "OUTPUT_IS_SRGB", "FRAGCOORD", "FRONT_FACING", "VIEW",
        "SCREEN_UV", "POINT_COORD", "ALBEDO", "ALPHA", "ALPHA_SCISSOR", "ALPHA_SCISSOR_THRESHOLD", "METALLIC",
        "SPECULAR", "RIM", "RIM_TINT", "CLEARCOAT", "CLEARCOAT_GLOSS", "CLEARCOAT_ROUGHNESS", "ANISOTROPY",
        "ANISOTROPY_FLOW", "SSS_STRENGTH", "SSS_TRANSMITTANCE_COLOR", "TRANSMISSION", "BACKLIGHT", "AO",
        "AO_LIGHT_AFFECT", "EMISSION", "SCREEN_TEXTURE", "DEPTH_TEXTURE", "DEPTH", "NORMALMAP",
        "NORMALMAP_DEPTH", "NORMAL_MAP", "NORMAL_MAP_DEPTH", "LIGHT", "LIGHT_COLOR", "LIGHT_IS_DIRECTIONAL",
        "SPECULAR_AMOUNT", "ATTENUATION", "SHADOW_ATTENUATION", "DIFFUSE_LIGHT", "SPECULAR_LIGHT",
        "LIGHT_VERTEX", "CAMERA_POSITION_WORLD", "CAMERA_DIRECTION_WORLD", "NODE_POSITION_WORLD",
        "NODE_POSITION_VIEW", "VIEW_INDEX", "VIEW_MONO_LEFT", "VIEW_RIGHT", "EYE_OFFSET", "CUSTOM0",
        "CUSTOM1", "CUSTOM2", "CUSTOM3", "BONE_INDICES", "BONE_WEIGHTS", "INSTANCE_INDEX", "POSITION",
        "EXPOSURE", "IRRADIANCE", "RADIANCE", "PREMUL_ALPHA_FACTOR"};
    return GlslEmitter::isReserved(name) || godot.count(name) != 0;
  }
  // Godot's shading language has no overloading: the vec3 form of a
  // helper needs a name of its own.
  bool hasOverloading() const override { return false; }
  // Godot rejects a local or an argument named like a uniform ("Redefinition
  // of 'f0'"), so the helpers' own names cannot be a parameter's.
  std::string helperVariable(const std::string &name) const override { return "brdf_" + name; }
};

// `uniform float alpha : hint_range(0.01, 1.0) = 0.5;`: the inspector's
// slider from the range, the colour picker from the kind (Godot 3's
// hint_color takes only a vec4, so a Godot 3 colour is three numbers).
std::string uniforms(const ShaderInterface &s, GodotVersion version) {
  std::string out;
  for (const ParameterDeclaration &d : s.parameters) {
    const Parameter &p = *d.source;
    std::string hint;
    if (p.kind == ParamKind::Color && version == GodotVersion::Godot4)
      hint = " : source_color";
    else if (p.kind == ParamKind::Bool)
      hint = " : hint_range(0.0, 1.0, 1.0)";
    else if (p.kind == ParamKind::Float && p.range)
      hint = " : hint_range(" + formatFloatLiteral(p.range->first) + ", " + formatFloatLiteral(p.range->second) + ")";
    std::string comment = parameterComment(d, {});
    if (!p.doc.empty())
      comment += (comment.empty() ? "" : "; ") + sanitizedForComment(p.doc);
    out += "uniform " + std::string(d.type == Type::Vec3 ? "vec3 " : "float ") + d.name + hint + " = " +
           glslDefaultValue(p) + ";" + (comment.empty() ? "" : "  // " + comment) + "\n";
  }
  return out;
}

// Godot's names: light() gets the normal, the directions toward the light
// and the eye, and the light's colour in view space; only the tangent
// frame is this shader's own varyings.
class GodotGlue final : public GlslGlue {
public:
  std::string varyingIn(Varying v) const override { return v == Varying::Normal ? "NORMAL" : varyingOut(v); }
  // What vertex() hands light(): the values Godot does not give it.
  static bool passed(Varying v) { return v == Varying::Tangent || v == Varying::Bitangent; }

protected:
  std::string towardLight() const override { return "LIGHT"; }
  std::string towardEye() const override { return "VIEW"; }
  std::string lightIntensity() const override { return "LIGHT_COLOR * ATTENUATION"; }
};

class GodotTarget final : public ShaderTarget<GodotEmitter> {
public:
  std::string_view name() const override { return "godot"; }
  // Every kind, the material file (.tres) included, but the gradient.
  bool supports(EmitKind kind) const override { return kind != EmitKind::Gradient; }
  std::vector<TargetOutput> outputs(const std::string &profile) const override {
    return {targetOutput(profile == "3" ? ".shader" : ".gdshader", EmitKind::Shader, ShaderStage::Fragment, profile),
            targetOutput(".tres", EmitKind::Material, ShaderStage::Fragment, profile)};
  }

protected:
  // light()'s own local: a uniform of that name would be redefined.
  void reserveNames(GodotEmitter &emitter, const TargetOptions &) const override { emitter.reserveName("value"); }

  Expected<std::string> print(const Function &f, ShaderInterface &interface, GodotEmitter &emitter,
                              const TargetOptions &options) const override {
    GodotVersion version;
    if (options.profile.empty() || options.profile == "4")
      version = GodotVersion::Godot4;
    else if (options.profile == "3")
      version = GodotVersion::Godot3;
    else
      return failure("unknown Godot profile '" + options.profile + "'; the profiles are 4 (the default) and 3");
    if (options.parameters != ParameterPassing::Uniforms)
      return failure("the Godot target passes parameters as uniforms only (Godot owns the material's layout); "
                     "drop --params");
    if (options.stage == ShaderStage::Vertex)
      return failure("the Godot target writes one shader (vertex() and light() in one file); drop --stage=vertex");
    const std::string &entry = interface.entry;
    std::vector<std::string> names = interface.parameterNames();
    std::string declarations = uniforms(interface, version);
    Expected<std::string> function = emitter.emitFunction(f, entry);
    if (!function)
      return forward(function);
    if (options.emit == EmitKind::Reflection)
      return jsonText(reflect(f, "godot", entry, names));
    std::string godot = version == GodotVersion::Godot4 ? "Godot 4" : "Godot 3";
    if (options.emit == EmitKind::Function)
      return generatedHeader(f, "the BRDF function and its uniforms, to paste into a " + godot + " spatial shader") +
             "// Interface: docs/targets/godot.md\n" + declarations + "\n" + *function;
    std::string code = shader(f, interface, declarations, *function, godot);
    if (options.emit == EmitKind::Material)
      return material(f, interface, code, version);
    return code;
  }

private:
  // A ShaderMaterial resource (.tres) that holds the shader itself (a
  // sub-resource, so the one file is the whole material, with no path to
  // keep in step) and every parameter at its default, as Godot's editor
  // saves one: format 2 and `shader_param/` for Godot 3, format 3 and
  // `shader_parameter/` for Godot 4, where a colour is a Color.
  static std::string material(const Function &f, const ShaderInterface &s, const std::string &code,
                              GodotVersion version) {
    bool four = version == GodotVersion::Godot4;
    // Godot's resource strings escape a backslash and a double quote
    // (VariantWriter: c_escape_multiline); newlines stay as they are.
    std::string escaped;
    for (char c : code)
      escaped += c == '\\' || c == '"' ? std::string("\\") + c : std::string(1, c);
    std::string out = four ? "[gd_resource type=\"ShaderMaterial\" load_steps=2 format=3]\n\n"
                             "[sub_resource type=\"Shader\" id=\"Shader_brdf\"]\n"
                           : "[gd_resource type=\"ShaderMaterial\" load_steps=2 format=2]\n\n"
                             "[sub_resource type=\"Shader\" id=1]\n";
    out += "code = \"" + escaped + "\"\n\n[resource]\n";
    std::string name;
    for (char c : sanitizedForComment(f.name))
      name += c == '"' ? '\'' : c;
    out += "resource_name = \"" + name + "\"\n";
    out += four ? "shader = SubResource(\"Shader_brdf\")\n" : "shader = SubResource( 1 )\n";
    ValueSpelling spelling = four ? ValueSpelling{"Color(", ", ", ", 1)", true} : ValueSpelling{"Vector3( ", ", ", " )", true};
    for (const ParameterDeclaration &p : s.parameters)
      out += std::string(four ? "shader_parameter/" : "shader_param/") + p.name + " = " +
             defaultValueText(*p.source, spelling) + "\n";
    return out;
  }

  static std::string shader(const Function &f, const ShaderInterface &s, const std::string &declarations,
                            const std::string &function, const std::string &godot) {
    GodotGlue glue;
    std::string out = generatedHeader(f, "a " + godot + " spatial shader, the BRDF in light()") +
                      "// Interface: docs/targets/godot.md\n"
                      "shader_type spatial;\n"
                      "// Only the lights shade the surface: the BRDF's response to ambient light is\n"
                      "// not an albedo times it.\n"
                      "render_mode ambient_light_disabled;\n\n";
    if (!declarations.empty())
      out += "// Parameters\n" + declarations + "\n";
    std::string varyings;
    for (Varying v : s.varyings)
      if (GodotGlue::passed(v))
        varyings += "varying vec3 " + glue.varyingOut(v) + ";\n";
    if (!varyings.empty())
      out += "// light() has no TANGENT or BINORMAL: vertex() passes them on, in view space as NORMAL.\n" + varyings +
             "\n";
    out += function + "\n";
    if (s.tangentFrame)
      out += "void vertex() {\n  " + glue.varyingOut(Varying::Tangent) +
             " = normalize((MODELVIEW_MATRIX * vec4(TANGENT, 0.0)).xyz);\n  " + glue.varyingOut(Varying::Bitangent) +
             " = normalize((MODELVIEW_MATRIX * vec4(BINORMAL, 0.0)).xyz);\n}\n\n";
    ShaderBody body = glue.fragmentStatements(s);
    // LIGHT_COLOR is the light's colour times its energy times pi (both
    // versions), so f_r * cos * LIGHT_COLOR is what Godot's own Lambert
    // gives for albedo = pi f_r; an @cosine formula is already the shading
    // value for a unit light, as in brdf-render.
    std::string radiance = s.cosineIncluded ? body.radiance + " / 3.141592653589793" : body.radiance;
    out += "void light() {\n" + body.statements + "  DIFFUSE_LIGHT += " + radiance + ";\n}\n";
    return out;
  }
};

} // namespace

std::unique_ptr<Target> createGodotTarget() { return std::make_unique<GodotTarget>(); }

} // namespace brdf
