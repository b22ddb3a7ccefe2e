#include "ParameterPanel.h"
#include "brdf/SliderMapping.h"
#include <QCheckBox>
#include <QColorDialog>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QToolButton>
#include <cmath>

namespace brdf::studio {
namespace {
QString swatchStyle(const Vec3d &v) {
  auto byte = [](double c) { return int(std::lround(std::clamp(c, 0.0, 1.0) * 255)); };
  return QString("background-color: rgb(%1, %2, %3); min-width: 60px;").arg(byte(v[0])).arg(byte(v[1])).arg(byte(v[2]));
}
} // namespace

ParameterPanel::ParameterPanel(QWidget *parent) : QWidget(parent), form_(new QFormLayout) {
  auto *outer = new QVBoxLayout(this);
  outer->addLayout(form_);
  auto *reset = new QPushButton(tr("Reset all to defaults"));
  reset->setObjectName("reset-all");
  connect(reset, &QPushButton::clicked, this, &ParameterPanel::resetAll);
  outer->addWidget(reset);
  outer->addStretch();
}

void ParameterPanel::show(const Function &f, const std::vector<Vec3d> &values) {
  std::vector<Signature> next;
  for (const Parameter &p : f.params)
    next.push_back({p.name, p.kind, p.range, p.defaultValue});
  if (next != signature_) {
    signature_ = std::move(next);
    rebuild(f);
  }
  for (size_t i = 0; i < showers_.size() && i < values.size(); ++i)
    showers_[i](values[i]);
}

void ParameterPanel::rebuild(const Function &f) {
  while (form_->rowCount() > 0)
    form_->removeRow(0);
  showers_.clear();
  if (f.params.empty())
    form_->addRow(new QLabel(tr("This BRDF has no parameters.")));
  for (unsigned i = 0; i < f.params.size(); ++i) {
    const Parameter &p = f.params[i];
    QString name = QString::fromStdString(p.name), tip = QString::fromStdString(p.doc);
    auto *row = new QWidget;
    auto *layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 0, 0, 0);
    auto *label = new QLabel(name);
    label->setToolTip(tip);
    auto *reset = new QToolButton;
    reset->setText(QString::fromUtf8("\u21ba"));
    reset->setToolTip(tr("Reset to the default"));
    Vec3d defaults = p.defaultValue;
    connect(reset, &QToolButton::clicked, this, [this, i, defaults] { Q_EMIT valueChanged(i, defaults); });
    if (p.kind == ParamKind::Bool) {
      auto *box = new QCheckBox;
      box->setObjectName("param-" + name);
      box->setToolTip(tip);
      connect(box, &QCheckBox::toggled, this, [this, i](bool on) { Q_EMIT valueChanged(i, {on ? 1.0 : 0.0, 0, 0}); });
      layout->addWidget(box);
      showers_.push_back([box](const Vec3d &v) {
        QSignalBlocker block(box);
        box->setChecked(v[0] != 0);
      });
    } else if (p.kind == ParamKind::Color) {
      auto *button = new QPushButton;
      button->setObjectName("param-" + name);
      button->setToolTip(tip);
      auto current = std::make_shared<Vec3d>(defaults);
      connect(button, &QPushButton::clicked, this, [this, i, current, name] {
        const Vec3d &v = *current;
        QColor chosen = QColorDialog::getColor(QColor::fromRgbF(float(v[0]), float(v[1]), float(v[2])), this,
                                               tr("Colour of %1").arg(name));
        if (chosen.isValid())
          Q_EMIT valueChanged(i, {chosen.redF(), chosen.greenF(), chosen.blueF()});
      });
      layout->addWidget(button);
      auto *values = new QLabel;
      layout->addWidget(values);
      showers_.push_back([button, values, current](const Vec3d &v) {
        *current = v;
        button->setStyleSheet(swatchStyle(v));
        values->setText(QString("%1, %2, %3").arg(v[0], 0, 'g', 3).arg(v[1], 0, 'g', 3).arg(v[2], 0, 'g', 3));
      });
    } else {
      auto [lo, hi] = sliderRangeFor(p.defaultValue[0], p.range ? &*p.range : nullptr);
      auto mapping = std::make_shared<SliderMapping>(lo, hi);
      auto *slider = new QSlider(Qt::Horizontal);
      slider->setObjectName("param-" + name + "-slider");
      slider->setRange(0, mapping->steps());
      slider->setToolTip(tip + (mapping->logarithmic() ? tr("\n(logarithmic slider)") : QString()));
      auto *spin = new QDoubleSpinBox;
      spin->setObjectName("param-" + name);
      spin->setToolTip(tip);
      spin->setDecimals(4);
      // The box takes any value the declared range allows; an undeclared
      // range only bounds the slider.
      spin->setRange(p.range ? p.range->first : -1e6, p.range ? p.range->second : 1e6);
      spin->setSingleStep((hi - lo) / 100);
      spin->setKeyboardTracking(false);
      connect(slider, &QSlider::valueChanged, this,
              [this, i, mapping](int position) { Q_EMIT valueChanged(i, {mapping->value(position), 0, 0}); });
      connect(spin, &QDoubleSpinBox::valueChanged, this, [this, i](double v) { Q_EMIT valueChanged(i, {v, 0, 0}); });
      layout->addWidget(slider, 1);
      layout->addWidget(spin);
      showers_.push_back([slider, spin, mapping](const Vec3d &v) {
        QSignalBlocker a(slider), b(spin);
        slider->setValue(mapping->position(v[0]));
        spin->setValue(v[0]);
      });
    }
    layout->addWidget(reset);
    form_->addRow(label, row);
  }
}

} // namespace brdf::studio
