// The OpenGL backend of brdf-render: an OpenGL 3.3 core context from
// OSMesa (llvmpipe, no GPU or display) and the drawing brdf-studio shares
// (GlScene), with exactly the shaders `brdf-emit --target=glsl` writes.
#include "brdf/GlScene.h"
#include <GL/osmesa.h>
#include <memory>

namespace brdf {
namespace {
struct ContextDeleter {
  void operator()(osmesa_context *c) const { OSMesaDestroyContext(c); }
};
} // namespace

Status renderWithGl(const Function &f, const Mesh &mesh, const RenderSettings &s, LinearImage &out) {
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  std::unique_ptr<osmesa_context, ContextDeleter> context(OSMesaCreateContextAttribs(attributes, nullptr));
  if (!context)
    return failure("OSMesa could not create an OpenGL 3.3 core context");
  std::vector<unsigned char> window(size_t(s.width) * s.height * 4);
  if (!OSMesaMakeCurrent(context.get(), window.data(), GL_UNSIGNED_BYTE, GLsizei(s.width), GLsizei(s.height)))
    return failure("OSMesa could not make its context current");
  GlslProgramSources sources;
  if (Status status = emitGlslProgram(f, sources); !status)
    return status;
  GlScene scene; // destroyed before the context
  if (Status status = scene.setProgram(sources); !status)
    return status;
  scene.setMesh(mesh);
  return scene.render(s, out);
}

} // namespace brdf
