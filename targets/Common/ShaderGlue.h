// The vertex and fragment glue around a BRDF function, written once for
// every shading language: the vertex stage's transforms and the fragment
// stage's directions, frame, call and radiance, from one ShaderInterface.
// A target overrides only the hooks where its spelling differs (as Slang's
// emitXImpl hooks do): its names for the interface values, its types, and
// the few expressions that are not the same text everywhere (matrix
// products, vector constructors, a local's declaration).
#pragma once
#include "ShaderInterface.h"
#include <string>

namespace brdf {

// The fragment stage's statements up to the BRDF's value, and the radiance
// to output: value * max(dot(N, I), 0) * light intensity, or without the
// cosine for an @cosine file.
struct ShaderBody {
  std::string statements;
  std::string radiance;
};

class ShaderGlue {
public:
  // The target's names for vec3, vec4, mat3 and mat4.
  struct TypeNames {
    std::string vec3, vec4, mat3, mat4;
  };
  explicit ShaderGlue(TypeNames types) : types_(std::move(types)) {}
  virtual ~ShaderGlue() = default;

  // The vertex stage's statements, indented two spaces: the world position,
  // the varyings, then the clip-space position.
  std::string vertexStatements(const ShaderInterface &s) const;
  // The fragment stage's: N, I, O (and T, B) from the varyings and the
  // scene, then `value = entry(...)`. The entry points' locals are these
  // names and `world` (vertex stage): a target whose language rejects a
  // local named like a global reserves them before naming the parameters
  // (Godot reserves `value`).
  // A fragment-only target still names the vertex values; nothing calls
  // those hooks unless it prints a vertex stage.
  ShaderBody fragmentStatements(const ShaderInterface &s) const;

  // The target's names: how the vertex stage reads an attribute and writes
  // a varying, how the fragment stage reads one, how either reads a scene
  // value, and where the clip-space position goes.
  virtual std::string input(VertexInput v) const = 0;
  virtual std::string varyingOut(Varying v) const = 0;
  virtual std::string varyingIn(Varying v) const = 0;
  virtual std::string scene(SceneValue v) const = 0;
  virtual std::string clipPosition() const = 0;
  std::string typeName(InterfaceShape shape) const;

protected:
  // `matrix * vector` (HLSL: mul(matrix, vector)).
  virtual std::string transform(const std::string &matrix, const std::string &vector) const;
  // A direction by the model matrix's 3x3: GLSL's mat3(M) * v.
  virtual std::string transformDirection(const std::string &matrix, const std::string &vector) const;
  // A four-vector from a three-vector and w, in the target's constructor.
  virtual std::string vector4(const std::string &xyz, const std::string &w) const;
  // `TYPE name = value;` (WGSL: `let name = value;`).
  virtual std::string localDeclaration(InterfaceShape shape, const std::string &name, const std::string &value) const;
  // The world-space normal the vertex stage passes on, and the comment
  // lines (each "  // ...\n") that explain a target's own form of it.
  virtual std::string worldNormal() const;
  virtual std::string worldNormalComment() const { return ""; }
  // The unnormalised directions toward the light and the eye, and the
  // light's intensity at the point (an engine that gives them, as Godot's
  // light() does, says so here).
  virtual std::string towardLight() const;
  virtual std::string towardEye() const;
  virtual std::string lightIntensity() const { return scene(SceneValue::LightIntensity); }

private:
  TypeNames types_;
};

} // namespace brdf
