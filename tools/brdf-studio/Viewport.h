// The viewport: exactly the GLSL pair brdf-emit writes, drawn on the mesh
// through the drawing brdf-render shares (GlScene) in a Qt OpenGL 3.3 core
// context, tone-mapped as brdf-render tone-maps. Drag turns the mesh
// (arcball), Shift-drag or right-drag moves the point light, the wheel
// zooms; the light is drawn as a marker with its direction to the origin.
#pragma once
#include "brdf/GlScene.h"
#include <QImage>
#include <QOpenGLWidget>
#include <memory>
#include <optional>

namespace brdf::studio {

// The context every viewport needs (OpenGL 3.3 core, a depth buffer), as
// the default format: call before the QApplication is made.
void useStudioSurfaceFormat();

class Viewport : public QOpenGLWidget {
  Q_OBJECT
public:
  explicit Viewport(QWidget *parent = nullptr);
  ~Viewport() override;

  // A new program (applied at the next frame; a failing one keeps the old).
  void setProgram(const GlslProgramSources &sources);
  void setMesh(const Mesh &mesh);
  // Camera, light, rotation, tone and parameter values; width and height
  // follow the widget.
  RenderSettings &settings() { return settings_; }
  const RenderSettings &settings() const { return settings_; }
  void setParameterValues(const std::vector<Vec3d> &values);
  void setShowLight(bool show);
  bool showsLight() const { return showLight_; }
  void setCaption(const QString &caption);

  // The tone-mapped frame last drawn, without the marker: what "Save image"
  // writes and what brdf-render gives for settings().
  const QImage &frame() const { return frame_; }
  // The driver's message when the last program failed to compile or link.
  const QString &glError() const { return glError_; }
  unsigned framesDrawn() const { return framesDrawn_; }
  // Where the light marker is drawn, in widget coordinates: the light's
  // direction from the mesh's centre, kLightMarkerDistance out (the light
  // itself where it is nearer), so it is in view wherever the light is,
  // even behind the camera as at the default (2.5, 3, 4). Empty where
  // even that point is behind the camera.
  static constexpr float kLightMarkerDistance = 1.35f;
  std::optional<QPointF> lightMarkerAt() const;

Q_SIGNALS:
  void viewChanged(); // the mesh turned, the light moved or the camera zoomed
  void frameDrawn();

protected:
  void initializeGL() override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent *event) override;
  void mouseMoveEvent(QMouseEvent *event) override;
  void mouseReleaseEvent(QMouseEvent *event) override;
  void wheelEvent(QWheelEvent *event) override;

private:
  QPointF normalised(QPointF p) const;
  // A world-space point on the widget; empty behind the camera.
  std::optional<QPointF> toWidget(const std::array<float, 3> &p) const;
  std::unique_ptr<GlScene> scene_;
  std::optional<GlslProgramSources> pendingProgram_;
  std::optional<Mesh> pendingMesh_;
  RenderSettings settings_;
  QImage frame_;
  QString glError_, caption_;
  bool showLight_ = true;
  unsigned framesDrawn_ = 0;
  enum class Drag { None, Rotate, Light } drag_ = Drag::None;
  QPointF last_;
};

} // namespace brdf::studio
