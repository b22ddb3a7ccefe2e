// The drawing both OpenGL front ends share (include/brdf/GlScene.h): the
// uniforms docs/targets/glsl.md documents, the parameters by their names
// in the reflection, a float colour target so both backends tone-map the
// same linear values.
#define GL_GLEXT_PROTOTYPES
#include "brdf/GlScene.h"
#include "brdf/Camera.h"
#include <GL/glcorearb.h>
#include <algorithm>

namespace brdf {
namespace {

Status compileShader(GLenum kind, const std::string &source, GLuint &shader) {
  shader = glCreateShader(kind);
  const char *text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok)
    return {};
  char log[4096] = {};
  glGetShaderInfoLog(shader, sizeof log, nullptr, log);
  glDeleteShader(shader);
  shader = 0;
  return failure(std::string(kind == GL_VERTEX_SHADER ? "the vertex" : "the fragment") + " shader does not compile:\n" + log);
}

} // namespace

struct GlScene::State {
  GLuint program = 0, vao = 0, buffers[4] = {}, fbo = 0, color = 0, depth = 0;
  GLsizei indexCount = 0;
  unsigned width = 0, height = 0;
  std::vector<std::string> uniforms;
  std::vector<ParamKind> kinds;
};

GlScene::GlScene() : state_(std::make_unique<State>()) {
  glGenVertexArrays(1, &state_->vao);
  glGenBuffers(4, state_->buffers);
}

GlScene::~GlScene() {
  if (state_->program)
    glDeleteProgram(state_->program);
  glDeleteBuffers(4, state_->buffers);
  glDeleteVertexArrays(1, &state_->vao);
  if (state_->fbo) {
    glDeleteFramebuffers(1, &state_->fbo);
    glDeleteRenderbuffers(1, &state_->color);
    glDeleteRenderbuffers(1, &state_->depth);
  }
}

bool GlScene::hasProgram() const { return state_->program != 0; }

Status GlScene::setProgram(const GlslProgramSources &sources) {
  GLuint vs = 0, fs = 0;
  if (Status e = compileShader(GL_VERTEX_SHADER, sources.vertex, vs); !e)
    return e;
  if (Status e = compileShader(GL_FRAGMENT_SHADER, sources.fragment, fs); !e) {
    glDeleteShader(vs);
    return e;
  }
  GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs); // kept alive by the program until it goes
  glDeleteShader(fs);
  GLint linked = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  if (!linked) {
    char log[4096] = {};
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    glDeleteProgram(program);
    return failure(std::string("the shaders do not link:\n") + log);
  }
  if (state_->program)
    glDeleteProgram(state_->program);
  state_->program = program;
  state_->uniforms = sources.uniforms;
  state_->kinds = sources.kinds;
  return {};
}

void GlScene::setMesh(const Mesh &mesh) {
  glBindVertexArray(state_->vao);
  auto attribute = [&](GLuint index, GLuint buffer, const void *data, size_t bytes, GLint components) {
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
    glEnableVertexAttribArray(index);
    glVertexAttribPointer(index, components, GL_FLOAT, GL_FALSE, 0, nullptr);
  };
  attribute(0, state_->buffers[0], mesh.positions.data(), mesh.positions.size() * 12, 3);
  attribute(1, state_->buffers[1], mesh.normals.data(), mesh.normals.size() * 12, 3);
  attribute(2, state_->buffers[2], mesh.tangents.data(), mesh.tangents.size() * 16, 4);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, state_->buffers[3]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * 4), mesh.indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  state_->indexCount = GLsizei(mesh.indices.size());
}

Status GlScene::render(const RenderSettings &s, LinearImage &out) {
  State &st = *state_;
  if (!st.program)
    return failure("no shader program to draw with");
  GLint previousFramebuffer = 0, previousViewport[4] = {};
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previousFramebuffer);
  glGetIntegerv(GL_VIEWPORT, previousViewport);
  if (!st.fbo) {
    glGenFramebuffers(1, &st.fbo);
    glGenRenderbuffers(1, &st.color);
    glGenRenderbuffers(1, &st.depth);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, st.fbo);
  if (st.width != s.width || st.height != s.height) {
    glBindRenderbuffer(GL_RENDERBUFFER, st.color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, GLsizei(s.width), GLsizei(s.height));
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, st.color);
    glBindRenderbuffer(GL_RENDERBUFFER, st.depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, GLsizei(s.width), GLsizei(s.height));
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, st.depth);
    st.width = s.width;
    st.height = s.height;
  }
  auto restore = [&] {
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previousFramebuffer));
    glViewport(previousViewport[0], previousViewport[1], previousViewport[2], previousViewport[3]);
  };
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    restore();
    return failure("the float framebuffer is incomplete");
  }

  glUseProgram(st.program);
  Matrix4 vp = viewProjection(s), model = modelMatrix(s);
  std::array<float, 9> normal = normalMatrix(s);
  // Inactive uniforms have location -1, which glUniform ignores.
  glUniformMatrix4fv(glGetUniformLocation(st.program, "brdf_ModelMatrix"), 1, GL_FALSE, model.data());
  glUniformMatrix4fv(glGetUniformLocation(st.program, "brdf_ViewProjectionMatrix"), 1, GL_FALSE, vp.data());
  glUniformMatrix3fv(glGetUniformLocation(st.program, "brdf_NormalMatrix"), 1, GL_FALSE, normal.data());
  glUniform3fv(glGetUniformLocation(st.program, "brdf_LightPosition"), 1, s.light.data());
  glUniform3fv(glGetUniformLocation(st.program, "brdf_CameraPosition"), 1, s.camera.data());
  glUniform3f(glGetUniformLocation(st.program, "brdf_LightIntensity"), s.lightIntensity, s.lightIntensity,
              s.lightIntensity);
  for (size_t i = 0; i < st.uniforms.size() && i < s.params.size(); ++i) {
    GLint location = glGetUniformLocation(st.program, st.uniforms[i].c_str());
    const Vec3d &v = s.params[i];
    if (st.kinds[i] == ParamKind::Color)
      glUniform3f(location, float(v[0]), float(v[1]), float(v[2]));
    else
      glUniform1f(location, float(v[0]));
  }
  glViewport(0, 0, GLsizei(s.width), GLsizei(s.height));
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glBindVertexArray(st.vao);
  glDrawElements(GL_TRIANGLES, st.indexCount, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
  glDisable(GL_DEPTH_TEST);
  std::vector<float> pixels(size_t(s.width) * s.height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, GLsizei(s.width), GLsizei(s.height), GL_RGBA, GL_FLOAT, pixels.data());
  glUseProgram(0);
  restore();
  if (GLenum e = glGetError(); e != GL_NO_ERROR)
    return failure("OpenGL error " + std::to_string(e));
  out.width = s.width;
  out.height = s.height;
  out.rgba.resize(pixels.size());
  for (unsigned y = 0; y < s.height; ++y) // GL's row 0 is the bottom
    std::copy_n(&pixels[size_t(s.height - 1 - y) * s.width * 4], s.width * 4, &out.rgba[size_t(y) * s.width * 4]);
  // The fragment shader writes alpha 1 where it ran.
  return {};
}

} // namespace brdf
