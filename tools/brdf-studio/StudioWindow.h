// brdf-studio's window: the formula editor with its diagnostics, the
// viewport (and a second one to compare against), the parameter panel,
// the generated code at the chosen -O level, the plots and brdf-check's
// verdict. It compiles in-process through the public API (StudioSession).
#pragma once
#include "FormulaEditor.h"
#include "brdf/Debouncer.h"
#include "brdf/NumericCheck.h"
#include "brdf/Plot.h"
#include "brdf/StudioSession.h"
#include <QFileSystemWatcher>
#include <QFutureWatcher>
#include <QMainWindow>
#include <QTimer>
#include <memory>
#include <optional>

class QComboBox;
class QFormLayout;
class QLabel;
class QListWidget;
class QTabWidget;
class QPlainTextEdit;
class QPushButton;
class QSplitter;
class QDoubleSpinBox;

namespace brdf::studio {

// Writes `image` as a PNG through the tools' atomic writer: the whole file
// or, on an error (a full disk), the old one untouched (issue #34, G06:
// QImage::save truncated an existing screenshot to a partial PNG).
Status saveImageAtomically(const QImage &image, const QString &path);

class FormulaEditor;
class ParameterPanel;
class Viewport;

struct StudioOptions {
  QString file;
  QString mesh = "sphere"; // sphere, torus or an OBJ path
  QStringList params;      // NAME=VALUE, as brdf-render's --param
  QString level = "-O2";
  QStringList compare;     // BRDFs to compare with, each in its own view
  QString tab;             // parameters, code, plots, view
  std::vector<std::string> warnings; // -W options without the -W
  std::chrono::milliseconds debounce{250};
  // Restore the window's geometry and splitter positions from the last run
  // and save them on close (QSettings): the interactive studio does; tests
  // and --screenshot do not, so they see the default layout.
  bool rememberLayout = false;
};

class StudioWindow : public QMainWindow {
  Q_OBJECT
public:
  explicit StudioWindow(const StudioOptions &options, QWidget *parent = nullptr);
  ~StudioWindow() override;
  // Shows compared BRDF k's values in its panel, viewport and plots.
  void pushCompareValues(size_t k);
  // The width the editor needs for 80 columns of its font, its line
  // numbers and its frame: the default layout gives it that.
  int editorWidthFor80Columns() const;

  // Errors from the command line (an unreadable file, a bad --param), to
  // print before the window opens.
  const QStringList &startupErrors() const { return startupErrors_; }
  // The editor's text does not compile now (no build, or the last good one
  // is shown stale): --screenshot then exits 1, as docs/studio.md says.
  bool buildFailed() const { return !session_.hasBuild() || session_.stale(); }

  // For tests and --screenshot.
  FormulaEditor *editor() const { return editor_; }
  Viewport *viewport() const { return viewport_; }
  // The first compared BRDF's view (nullptr without one), and every view:
  // the edited BRDF's first, then each compared one's.
  Viewport *compareViewport() const { return compared_.empty() ? nullptr : compared_.front().view; }
  std::vector<Viewport *> allViewports() const;
  size_t comparedCount() const { return compared_.size(); }
  const QString &comparedLabel(size_t k) const { return compared_.at(k).label; }
  const std::vector<Vec3d> &comparedValues(size_t k) const { return compared_.at(k).session->values(); }
  // File > Save plot: the Plots tab's current plot of the shown BRDFs at
  // 960 x 720, PNG or SVG by the extension.
  Status savePlot(const QString &path) const;
  // Shows or hides BRDF k's view and its curves (0: the edited one; then
  // the compared ones, in order); solo shows k alone.
  void setVisible(size_t k, bool visible);
  void solo(size_t k);
  bool isShown(size_t k) const { return k == 0 ? mainVisible_ : compared_.at(k - 1).visible; }
  QListWidget *diagnosticList() const { return diagnosticList_; }
  StudioSession &session() { return session_; }
  const QString &file() const { return file_; }
  QString statusText() const;
  QString checkText() const;
  bool checkRunning() const; // or one is waiting to run
  bool plotsPending() const { return plotTimer_.isActive(); }
  // The brdf-render command that gives the viewport's image.
  // The brdf-render command that draws what a viewport shows: BRDF k's (0:
  // the edited one; then the compared ones).
  QString renderCommand(const QString &output, size_t k = 0) const;
  // Recompiles now (what the debouncer does when typing stops).
  void recompileNow();

Q_SIGNALS:
  void compiled(bool ok); // after every compile attempt

protected:
  void showEvent(QShowEvent *event) override;

private:
  void buildMenus();
  QWidget *buildViewTab();
  void loadFile(const QString &path);
  void textEdited();
  void applyAttempt(const StudioAttempt &attempt);
  void pushValues();
  const Diagnostic *fixItTarget() const;
  void showFixIt();
  void applyFixIt();
  void refreshCode();
  // Every plot, or only the one of kind `only` (the 3D lobe as it turns).
  void refreshPlots(std::optional<PlotKind> only = std::nullopt);
  PlotSettings plotSettings(PlotKind kind) const;
  // The BRDFs shown (the edited one, then each compared one), to plot.
  std::vector<PlotInput> plotInputs() const;
  // "GGX: theta_h 10.5°, theta_d 40.5°: f_r 0.23" under a point of the slice plot.
  QString sliceReadout(QPointF at) const;
  void startCheck();
  void fileChangedOnDisk(const QString &path);
  // Opens a BRDF to compare with; a scene file (.json, docs/scenes.md)
  // opens each of its materials, with the material's values.
  void loadCompare(const QString &path);
  void loadCompareScene(const QString &path);
  void setMesh(const QString &name);

  StudioOptions options_;
  StudioSession session_;
  // A BRDF compared with the edited one: its file, session, view and tab
  // of parameters.
  struct Compared {
    QString file, label; // the label: the file's name, or a scene material's
    std::unique_ptr<StudioSession> session;
    Viewport *view = nullptr;
    ParameterPanel *parameters = nullptr;
    bool visible = true;
  };
  std::vector<Compared> compared_;
  bool mainVisible_ = true;
  // The View tab's rows of Show/Solo per BRDF, rebuilt as BRDFs open.
  void rebuildVisibilityRows();
  QFormLayout *visibilityForm_ = nullptr;
  int visibilityFirstRow_ = 0;
  Debouncer debouncer_;
  QTimer debounceTimer_, plotTimer_;
  QFileSystemWatcher watcher_;
  QString file_, diskText_, compiledText_;
  QStringList startupErrors_;

  FormulaEditor *editor_;
  QListWidget *diagnosticList_;
  QPushButton *fixButton_;
  Viewport *viewport_;
  QTabWidget *parameterTabs_;
  ParameterPanel *parameters_;
  QTabWidget *tabs_, *plotTabs_;
  QWidget *viewRow_;
  QSplitter *split_, *leftSplit_;
  bool sized_ = false;
  QComboBox *levelBox_, *meshBox_;
  QLabel *compileLabel_, *checkLabel_;
  std::vector<std::pair<QComboBox *, QPlainTextEdit *>> codePanes_; // the code view's two columns
  std::vector<QLabel *> plotLabels_;
  std::vector<SliceImage> slices_;      // the slice plot's values, for its readout
  double lobeView_[2] = {-60, 25};      // the 3D lobe's camera: azimuth, elevation (degrees)
  QFutureWatcher<std::pair<unsigned, CheckReport>> checkWatcher_;
  QString checkText_;
  bool checkPending_ = false;
};

} // namespace brdf::studio
