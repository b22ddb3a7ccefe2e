// A control per parameter, made from the BRDF's parameters with no
// per-BRDF code: a slider and a number box per float within its range
// (logarithmic where the range spans two decades), a colour picker per
// colour, a checkbox per bool; the doc comment as tooltip; reset buttons.
#pragma once
#include "brdf/Function.h"
#include "brdf/Interpreter.h"
#include <QWidget>
#include <functional>
#include <vector>

class QFormLayout;

namespace brdf::studio {

class ParameterPanel : public QWidget {
  Q_OBJECT
public:
  explicit ParameterPanel(QWidget *parent = nullptr);
  // Rebuilds the controls when the parameters (names, kinds, ranges)
  // changed; otherwise only shows the values.
  void show(const Function &f, const std::vector<Vec3d> &values);
  // The control of a parameter: objectName "param-NAME" (a QDoubleSpinBox,
  // a QCheckBox or the colour QPushButton); "param-NAME-slider" for the
  // slider. For tests and for focus.

Q_SIGNALS:
  void valueChanged(unsigned index, Vec3d value);
  void resetAll();

private:
  struct Signature {
    std::string name;
    ParamKind kind;
    std::optional<std::pair<double, double>> range;
    Vec3d defaultValue;
    friend bool operator==(const Signature &, const Signature &) = default;
  };
  void rebuild(const Function &f);
  std::vector<Signature> signature_;
  std::vector<std::function<void(const Vec3d &)>> showers_; // set a control without emitting
  QFormLayout *form_;
};

} // namespace brdf::studio
