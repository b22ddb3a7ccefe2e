// Drawing a BRDF's generated GLSL on a mesh into a float framebuffer, in
// whatever OpenGL 3.3 core context is current: OSMesa's for brdf-render,
// Qt's for brdf-studio. One drawing path, so the studio's viewport and
// `brdf-render --backend=gl` give the same pixels for the same state.
#pragma once
#include "brdf/Expected.h"
#include "brdf/GlslProgram.h"
#include "brdf/Render.h"
#include <memory>
#include <string>
#include <vector>

namespace brdf {

class GlScene {
public:
  // Needs a current context; so does every member, the destructor included.
  GlScene();
  ~GlScene();
  GlScene(const GlScene &) = delete;
  GlScene &operator=(const GlScene &) = delete;

  // Compiles and links the pair; on failure keeps the previous program and
  // returns the driver's log.
  Status setProgram(const GlslProgramSources &sources);
  bool hasProgram() const;
  void setMesh(const Mesh &mesh);
  // Draws with the program, the mesh and `s` (camera, light, rotation,
  // parameters) into a float colour target of s.width x s.height and reads
  // it back; row 0 at the top, alpha 0 where no triangle covers a pixel.
  // Leaves the framebuffer binding and viewport as it found them.
  Status render(const RenderSettings &s, LinearImage &out);

private:
  struct State;
  std::unique_ptr<State> state_;
};

} // namespace brdf
