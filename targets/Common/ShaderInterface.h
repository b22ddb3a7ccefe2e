// One BRDF's shader interface as a value, computed once per emission: what
// the mesh gives the vertex stage, what the vertex stage passes on, the
// scene values the engine sets, the parameters as the target declares
// them, and the BRDF function the fragment stage calls. Every target's
// glue (ShaderGlue.h) renders this one description; none lists the
// interface again. I, O and N are always there and the tangent frame when
// the function takes it, so the pair, like the function, is the same at
// every -O level.
#pragma once
#include "ParameterLayout.h"
#include "brdf/Function.h"
#include <optional>
#include <string>
#include <vector>

namespace brdf {

// A vertex attribute (its location is its index in vertexInputs).
enum class VertexInput { Position, Normal, Tangent };
// A value the vertex stage hands the fragment stage, in world space (its
// location is its index in varyings).
enum class Varying { WorldPosition, Normal, Tangent, Bitangent };
// What the engine sets for every BRDF: the transforms (vertex stage) and
// the camera and light (fragment stage).
enum class SceneValue { ModelMatrix, ViewProjectionMatrix, NormalMatrix, LightPosition, CameraPosition, LightIntensity };

// The shape of an interface value, for a target's type names.
enum class InterfaceShape { Vec3, Vec4, Mat3, Mat4 };
InterfaceShape shapeOf(VertexInput v);
InterfaceShape shapeOf(SceneValue v);
// What a scene value means ("object to world"), for the comments a target
// writes beside its declaration.
const char *meaningOf(SceneValue v);
// Each value's one name, in camelCase ("worldPosition", "modelMatrix"),
// that every target's spelling derives from: GLSL's brdf_vWorldPosition
// and brdf_ModelMatrix, HLSL's members, WGSL's world_position.
const char *nameOf(VertexInput v);
const char *nameOf(Varying v);
const char *nameOf(SceneValue v);
// "modelMatrix" -> "ModelMatrix", and -> "model_matrix".
std::string capitalized(const std::string &camelCase);
std::string snakeCase(const std::string &camelCase);
// The scene value's global name where a target declares it as one
// (GLSL's uniforms, HLSL's constant buffers): "brdf_LightPosition".
std::string sceneGlobalName(SceneValue v);
// "brdf_LightPosition;   // world space": a declaration whose name is the
// last thing before its ';', padded so that the comments of the scene's
// names line up.
std::string withAlignedComment(const std::string &declaration, const std::string &name, const std::string &comment);

// A parameter as every target declares it: the one place its emitted name,
// its default's text, its description and its buffer offset are decided.
struct ParameterDeclaration {
  const Parameter *source;
  std::string name; // in the target's code (CLikeEmitter::assignParamNames)
  Type type;
  std::string detail;   // describeParameter: "colour, range [0, 1]", or ""
  unsigned offset = 0;  // in the parameter buffer, where the target has one
};

// How a target spells a value: a colour as open + r + separator + g +
// separator + b + close; numbers as float literals ("1.0") or shortest
// ("1").
struct ValueSpelling {
  std::string open = "(", separator = ", ", close = ")";
  bool floatLiterals = false;
};
// A parameter's default in `spelling`: the one default formatting.
std::string defaultValueText(const Parameter &p, const ValueSpelling &spelling = {});

// "offset 16, default 0.5, range [0, 1]": what a declaration's comment
// says, the offset and the default (in its spelling) only where asked
// for, the detail where there is one.
struct CommentParts {
  bool offset = false;
  std::optional<ValueSpelling> defaultValue{};
};
std::string parameterComment(const ParameterDeclaration &p, CommentParts parts);

struct ShaderInterface {
  bool tangentFrame = false;
  bool cosineIncluded = false; // @cosine: the formula already holds cos(theta_i)
  std::vector<VertexInput> vertexInputs;
  std::vector<Varying> varyings;
  std::vector<SceneValue> vertexScene, fragmentScene;
  std::vector<ParameterDeclaration> parameters;
  // The BRDF function the fragment stage calls, with its direction
  // arguments in order and, under --params=struct, the struct it passes.
  std::string entry;
  std::vector<Builtin> entryBuiltins;
  std::string parameterArgument;
  // Where the target keeps the parameters in one buffer: its layout.
  std::optional<ParameterBufferLayout> bufferPlacement;

  // The parameters' emitted names, in order.
  std::vector<std::string> parameterNames() const;

  // The stages' values alone (no parameters, no entry), for a caller that
  // only counts them.
  static ShaderInterface stagesOf(const Function &f);
  // `names` are the parameters' emitted names; `layout`, where the target
  // has a parameter buffer, their offsets.
  static ShaderInterface describe(const Function &f, const std::vector<std::string> &names, const std::string &entry,
                                  std::optional<ParameterBufferLayout> layout = std::nullopt);
};

} // namespace brdf
