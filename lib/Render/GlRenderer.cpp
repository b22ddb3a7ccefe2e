// The OpenGL backend: an OpenGL 3.3 core context from OSMesa (llvmpipe, no
// GPU or display), and exactly the shaders `brdf-emit --target=glsl`
// writes, driven through the uniforms docs/targets/glsl.md documents and
// the parameters' names from the reflection JSON.
#define GL_GLEXT_PROTOTYPES
#include "Camera.h"
#include "brdf/Render.h"
#include "brdf/Target.h"
#include <GL/osmesa.h>
#include <GL/glcorearb.h>
#include <memory>
#include <nlohmann/json.hpp>

namespace brdf {
namespace {

struct ContextDeleter {
  void operator()(osmesa_context *c) const { OSMesaDestroyContext(c); }
};

std::string emitGlsl(const Function &f, EmitKind kind, ShaderStage stage, std::string &error) {
  TargetOptions options;
  options.emit = kind;
  options.stage = stage;
  return createTarget("glsl")->emit(f, options, error);
}

std::string compile(GLenum kind, const std::string &source, GLuint &shader) {
  shader = glCreateShader(kind);
  const char *text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok)
    return "";
  char log[4096] = {};
  glGetShaderInfoLog(shader, sizeof log, nullptr, log);
  return std::string(kind == GL_VERTEX_SHADER ? "the vertex" : "the fragment") + " shader does not compile:\n" + log;
}

} // namespace

std::string renderWithGl(const Function &f, const Mesh &mesh, const RenderSettings &s, LinearImage &out) {
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  std::unique_ptr<osmesa_context, ContextDeleter> context(OSMesaCreateContextAttribs(attributes, nullptr));
  if (!context)
    return "OSMesa could not create an OpenGL 3.3 core context";
  std::vector<unsigned char> window(size_t(s.width) * s.height * 4);
  if (!OSMesaMakeCurrent(context.get(), window.data(), GL_UNSIGNED_BYTE, GLsizei(s.width), GLsizei(s.height)))
    return "OSMesa could not make its context current";

  std::string error;
  std::string vertexSource = emitGlsl(f, EmitKind::Shader, ShaderStage::Vertex, error);
  std::string fragmentSource = error.empty() ? emitGlsl(f, EmitKind::Shader, ShaderStage::Fragment, error) : "";
  std::string reflection = error.empty() ? emitGlsl(f, EmitKind::Reflection, ShaderStage::Fragment, error) : "";
  if (!error.empty())
    return error;
  GLuint vs = 0, fs = 0;
  if (std::string e = compile(GL_VERTEX_SHADER, vertexSource, vs); !e.empty())
    return e;
  if (std::string e = compile(GL_FRAGMENT_SHADER, fragmentSource, fs); !e.empty())
    return e;
  GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  GLint linked = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  if (!linked) {
    char log[4096] = {};
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    return std::string("the shaders do not link:\n") + log;
  }

  // A float colour target, so both backends tone-map the same linear values.
  GLuint fbo, color, depth;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(1, &color);
  glBindRenderbuffer(GL_RENDERBUFFER, color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, GLsizei(s.width), GLsizei(s.height));
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, GLsizei(s.width), GLsizei(s.height));
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    return "the float framebuffer is incomplete";

  GLuint vao, buffers[4];
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(4, buffers);
  auto attribute = [&](GLuint index, GLuint buffer, const void *data, size_t bytes, GLint components) {
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
    glEnableVertexAttribArray(index);
    glVertexAttribPointer(index, components, GL_FLOAT, GL_FALSE, 0, nullptr);
  };
  attribute(0, buffers[0], mesh.positions.data(), mesh.positions.size() * 12, 3);
  attribute(1, buffers[1], mesh.normals.data(), mesh.normals.size() * 12, 3);
  attribute(2, buffers[2], mesh.tangents.data(), mesh.tangents.size() * 16, 4);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[3]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * 4), mesh.indices.data(), GL_STATIC_DRAW);

  glUseProgram(program);
  const float identity4[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const float identity3[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  Matrix4 vp = viewProjection(s);
  // Inactive uniforms have location -1, which glUniform ignores.
  glUniformMatrix4fv(glGetUniformLocation(program, "brdf_ModelMatrix"), 1, GL_FALSE, identity4);
  glUniformMatrix4fv(glGetUniformLocation(program, "brdf_ViewProjectionMatrix"), 1, GL_FALSE, vp.data());
  glUniformMatrix3fv(glGetUniformLocation(program, "brdf_NormalMatrix"), 1, GL_FALSE, identity3);
  glUniform3fv(glGetUniformLocation(program, "brdf_LightPosition"), 1, s.light.data());
  glUniform3fv(glGetUniformLocation(program, "brdf_CameraPosition"), 1, s.camera.data());
  glUniform3f(glGetUniformLocation(program, "brdf_LightIntensity"), s.lightIntensity, s.lightIntensity,
              s.lightIntensity);
  auto j = nlohmann::json::parse(reflection);
  for (size_t i = 0; i < j["parameters"].size() && i < s.params.size(); ++i) {
    std::string uniform = j["parameters"][i]["uniform"];
    GLint location = glGetUniformLocation(program, uniform.c_str());
    const Vec3d &v = s.params[i];
    if (f.params[i].kind == ParamKind::Color)
      glUniform3f(location, float(v[0]), float(v[1]), float(v[2]));
    else
      glUniform1f(location, float(v[0]));
  }
  glViewport(0, 0, GLsizei(s.width), GLsizei(s.height));
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDrawElements(GL_TRIANGLES, GLsizei(mesh.indices.size()), GL_UNSIGNED_INT, nullptr);
  std::vector<float> pixels(size_t(s.width) * s.height * 4);
  glReadPixels(0, 0, GLsizei(s.width), GLsizei(s.height), GL_RGBA, GL_FLOAT, pixels.data());
  if (GLenum e = glGetError(); e != GL_NO_ERROR)
    return "OpenGL error " + std::to_string(e);
  out.width = s.width;
  out.height = s.height;
  out.rgba.resize(pixels.size());
  for (unsigned y = 0; y < s.height; ++y) // GL's row 0 is the bottom
    std::copy_n(&pixels[size_t(s.height - 1 - y) * s.width * 4], s.width * 4, &out.rgba[size_t(y) * s.width * 4]);
  // The fragment shader writes alpha 1 where it ran.
  return "";
}

} // namespace brdf
