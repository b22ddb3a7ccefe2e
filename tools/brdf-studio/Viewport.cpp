#include "Viewport.h"
#include "brdf/Camera.h"
#include "brdf/Arcball.h"
#include <QMouseEvent>
#include <QPainter>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <cmath>

namespace brdf::studio {

void useStudioSurfaceFormat() {
  QSurfaceFormat format;
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  QSurfaceFormat::setDefaultFormat(format);
}

Viewport::Viewport(QWidget *parent) : QOpenGLWidget(parent) {
  settings_.background.fill(kNeutralGreyBackground);
  // Small enough that two fit side by side or stacked in the narrowest
  // viewport area (ViewportRow sizes them; a minimum above that would make
  // one overlap the other).
  setMinimumSize(16, 16);
  setFocusPolicy(Qt::StrongFocus);
}

Viewport::~Viewport() {
  makeCurrent(); // the scene's GL objects go with its context
  scene_.reset();
  doneCurrent();
}

void Viewport::setProgram(const GlslProgramSources &sources) {
  pendingProgram_ = sources;
  update();
}

void Viewport::setMesh(const Mesh &mesh) {
  pendingMesh_ = mesh;
  update();
}

void Viewport::setParameterValues(const std::vector<Vec3d> &values) {
  settings_.params = values;
  update();
}

void Viewport::setShowLight(bool show) {
  showLight_ = show;
  update();
}

void Viewport::setCaption(const QString &caption) {
  caption_ = caption;
  update();
}

void Viewport::initializeGL() { scene_ = std::make_unique<GlScene>(); }

void Viewport::paintGL() {
  if (pendingProgram_) {
    std::string error = scene_->setProgram(*pendingProgram_).error();
    glError_ = QString::fromStdString(error);
    pendingProgram_.reset();
  }
  if (pendingMesh_) {
    scene_->setMesh(*pendingMesh_);
    pendingMesh_.reset();
  }
  const qreal ratio = devicePixelRatioF();
  settings_.width = unsigned(std::max(1, int(std::lround(width() * ratio))));
  settings_.height = unsigned(std::max(1, int(std::lround(height() * ratio))));
  QPainter painter(this);
  if (scene_->hasProgram()) {
    painter.beginNativePainting();
    LinearImage linear;
    std::string error = scene_->render(settings_, linear).error();
    painter.endNativePainting();
    if (error.empty()) {
      std::vector<unsigned char> bytes = toneMap(linear, settings_);
      frame_ = QImage(bytes.data(), int(linear.width), int(linear.height), QImage::Format_RGBA8888).copy();
      frame_.setDevicePixelRatio(ratio);
    } else {
      glError_ = QString::fromStdString(error);
    }
  }
  if (frame_.isNull())
    painter.fillRect(rect(), QColor(118, 118, 118));
  else
    painter.drawImage(QRectF(0, 0, width(), height()), frame_);
  if (showLight_) {
    // The marker: the light's direction from the surface, a line from the
    // point of the unit sphere facing the light out to the marker.
    if (std::optional<QPointF> marker = lightMarkerAt()) {
      std::array<float, 3> l = settings_.light;
      float length = std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
      std::optional<QPointF> surface =
          length > 1 ? toWidget({l[0] / length, l[1] / length, l[2] / length}) : std::nullopt;
      painter.setRenderHint(QPainter::Antialiasing);
      if (surface) {
        painter.setPen(QPen(QColor(255, 220, 90, 220), 2, Qt::DashLine));
        painter.drawLine(*surface, *marker);
      }
      painter.setPen(QPen(Qt::black, 1));
      painter.setBrush(QColor(255, 220, 90));
      painter.drawEllipse(*marker, 7, 7);
    }
  }
  if (!caption_.isEmpty()) {
    painter.setPen(Qt::white);
    painter.drawText(rect().adjusted(8, 6, -8, -6), Qt::AlignLeft | Qt::AlignTop, caption_);
  }
  painter.end();
  ++framesDrawn_;
  Q_EMIT frameDrawn();
}

std::optional<QPointF> Viewport::toWidget(const std::array<float, 3> &p) const {
  std::array<float, 4> c = transformPoint(viewProjection(settings_), p);
  if (c[3] <= 0)
    return std::nullopt; // behind the camera
  return QPointF((c[0] / c[3] * 0.5 + 0.5) * width(), (1 - (c[1] / c[3] * 0.5 + 0.5)) * height());
}

std::optional<QPointF> Viewport::lightMarkerAt() const {
  std::array<float, 3> l = settings_.light;
  float length = std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
  if (!(length > 0))
    return std::nullopt;
  float d = std::min(length, kLightMarkerDistance) / length;
  return toWidget({l[0] * d, l[1] * d, l[2] * d});
}

QPointF Viewport::normalised(QPointF p) const {
  return {2 * p.x() / std::max(1, width()) - 1, 1 - 2 * p.y() / std::max(1, height())};
}

void Viewport::mousePressEvent(QMouseEvent *event) {
  // The marker is a handle: a left drag that starts on it moves the light.
  std::optional<QPointF> marker = showLight_ ? lightMarkerAt() : std::nullopt;
  bool onMarker = marker && QLineF(*marker, event->position()).length() <= 10;
  bool light = event->button() == Qt::RightButton ||
               (event->button() == Qt::LeftButton && ((event->modifiers() & Qt::ShiftModifier) || onMarker));
  drag_ = light ? Drag::Light : event->button() == Qt::LeftButton ? Drag::Rotate : Drag::None;
  last_ = event->position();
}

void Viewport::mouseMoveEvent(QMouseEvent *event) {
  if (drag_ == Drag::None)
    return;
  QPointF a = normalised(last_), b = normalised(event->position());
  if (drag_ == Drag::Rotate)
    settings_.rotation =
        compose(settings_.rotation,
                arcballRotation(float(a.x()), float(a.y()), float(b.x()), float(b.y()), settings_.camera));
  else
    settings_.light = dragLight(settings_.light, float(b.x() - a.x()), float(b.y() - a.y()));
  last_ = event->position();
  Q_EMIT viewChanged();
  update();
}

void Viewport::mouseReleaseEvent(QMouseEvent *) { drag_ = Drag::None; }

void Viewport::wheelEvent(QWheelEvent *event) {
  float scale = std::pow(0.999f, float(event->angleDelta().y()));
  float distance = std::sqrt(settings_.camera[0] * settings_.camera[0] + settings_.camera[1] * settings_.camera[1] +
                             settings_.camera[2] * settings_.camera[2]);
  float next = std::clamp(distance * scale, 1.3f, 20.0f);
  for (float &c : settings_.camera)
    c *= next / distance;
  Q_EMIT viewChanged();
  update();
}

} // namespace brdf::studio
