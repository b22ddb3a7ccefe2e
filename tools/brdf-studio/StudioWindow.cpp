#include "StudioWindow.h"
#include <QSettings>
#include <functional>
#include <QMouseEvent>
#include <QToolTip>
#include <QStyle>
#include "FormulaEditor.h"
#include "ParameterPanel.h"
#include "Viewport.h"
#include "brdf/OutputFile.h"
#include "brdf/Plot.h"
#include "brdf/ToolSupport.h"
#include <QApplication>
#include <QCheckBox>
#include <QClipboard>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QBuffer>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QDir>
#include <QJsonObject>
#include <QJsonDocument>
#include <QJsonArray>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QToolButton>
#include <QTemporaryDir>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrent>

namespace brdf::studio {

Status saveImageAtomically(const QImage &image, const QString &path) {
  QByteArray png;
  QBuffer buffer(&png);
  buffer.open(QIODevice::WriteOnly);
  if (!image.save(&buffer, "PNG"))
    return failure("cannot encode the image as PNG");
  return writeFileAtomically(path.toStdString(), std::string_view(png.constData(), size_t(png.size())));
}
namespace {

// The code view's panes, in tab order (StudioSession::code's names).
const std::pair<const char *, const char *> kCodePanes[] = {
    {"GLSL fragment", "glsl.frag"}, {"GLSL vertex", "glsl.vert"}, {"HLSL pixel", "hlsl.ps"},
    {"HLSL vertex", "hlsl.vs"},     {"C++", "cpp"},               {"Unity Custom Function", "unity"},
    {"Unreal .ush", "unreal.ush"},  {"Unreal Custom node", "unreal.node"}, {"IR", "ir"}};
// The Plots tab's plots: the tab's title, the kind, and the name --tab
// takes after "plots:" (brdf-plot's --kind).
struct PlotTab {
  const char *title;
  PlotKind kind;
  const char *name;
};
const PlotTab kPlots[] = {{"Polar (45\u00b0)", PlotKind::Polar, "polar"}, {"\u03b8h", PlotKind::ThetaH, "theta-h"},
                          {"Albedo", PlotKind::Albedo, "albedo"},        {"Slice", PlotKind::Slice, "slice"},
                          {"3D lobe", PlotKind::Lobe3D, "lobe3d"}};

QString readText(const QString &path, QString &error) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) {
    error = QString("%1: cannot read it: %2").arg(path, f.errorString());
    return {};
  }
  return QString::fromUtf8(f.readAll());
}

// The studio's check: brdf-check's stress set and albedo, without the fp16
// study and with fewer albedo samples, so the verdict arrives while the
// user is still looking (docs/studio.md).
CheckReport quickCheck(const std::string &text, const std::string &name, const std::string &level,
                       const std::vector<Vec3d> &values) {
  brdfc::Compiler compiler;
  brdfc::Result<brdfc::Module> module = compiler.compile(text, name);
  if (!module || compiler.optimize(*module, level).hasErrors())
    return {};
  CheckOptions options;
  options.halfPrecision = false;
  options.albedoSamples = 1024;
  return runNumericCheck(moduleFunction(*module), values, options);
}

// The viewports in a grid: as many columns as make the views largest (so
// two sit side by side in a wide area and one above the other in a tall
// one), each view square (the camera's field of view is vertical, as
// brdf-render's, so a square view shows the whole mesh) and the grid
// centred on the grey it sits on. A hidden view takes no cell. Never one
// view clipping another: a view is as small as it must be (issue #37).
class ViewportRow : public QWidget {
public:
  void add(QWidget *view) {
    view->setParent(this);
    views_.push_back(view);
    view->show();
    relayout();
  }
  void relayout() {
    std::vector<QWidget *> shown;
    for (QWidget *v : views_)
      if (!v->isHidden())
        shown.push_back(v);
    if (shown.empty())
      return;
    int n = int(shown.size()), gap = 4, best = 0, columns = 1;
    for (int c = 1; c <= n; ++c) {
      int r = (n + c - 1) / c;
      int side = std::min((width() - gap * (c - 1)) / c, (height() - gap * (r - 1)) / r);
      if (side > best)
        best = side, columns = c;
    }
    int side = std::max(16, best), rows = (n + columns - 1) / columns;
    int x0 = (width() - side * columns - gap * (columns - 1)) / 2, y0 = (height() - side * rows - gap * (rows - 1)) / 2;
    for (int i = 0; i < n; ++i)
      shown[size_t(i)]->setGeometry(x0 + (i % columns) * (side + gap), y0 + (i / columns) * (side + gap), side, side);
  }

protected:
  void resizeEvent(QResizeEvent *) override { relayout(); }

private:
  std::vector<QWidget *> views_;
};

// A plot's picture that answers the mouse: a drag (the 3D lobe turns) and
// the position under a still cursor (the slice's readout).
class PlotLabel : public QLabel {
public:
  std::function<void(QPointF delta)> dragged;
  std::function<QString(QPointF at)> readout;

protected:
  void mousePressEvent(QMouseEvent *e) override { last_ = e->position(); }
  void mouseMoveEvent(QMouseEvent *e) override {
    if ((e->buttons() & Qt::LeftButton) && dragged) {
      dragged(e->position() - last_);
      last_ = e->position();
    } else if (readout) {
      QString text = readout(picturePoint(e->position()));
      setToolTip(text);
      QToolTip::showText(e->globalPosition().toPoint(), text, this);
    }
  }

private:
  // The picture is centred in the label.
  QPointF picturePoint(QPointF p) const {
    QSize picture = pixmap().size();
    return p - QPointF((width() - picture.width()) / 2.0, (height() - picture.height()) / 2.0);
  }
  QPointF last_;
};

} // namespace

StudioWindow::StudioWindow(const StudioOptions &options, QWidget *parent)
    : QMainWindow(parent), options_(options), session_(options.level.toStdString()), debouncer_(options.debounce) {
  setWindowTitle("brdf-studio");
  session_.setWarnings(options.warnings);
  editor_ = new FormulaEditor;
  diagnosticList_ = new QListWidget;
  diagnosticList_->setObjectName("diagnostics");
  // A message is read whole: wrapped, never cut mid-word (issue #37).
  diagnosticList_->setWordWrap(true);
  diagnosticList_->setTextElideMode(Qt::ElideNone);
  diagnosticList_->setResizeMode(QListView::Adjust);
  fixButton_ = new QPushButton;
  fixButton_->setObjectName("apply-fix");
  fixButton_->hide();
  auto *problems = new QWidget;
  auto *problemsLayout = new QVBoxLayout(problems);
  problemsLayout->setContentsMargins(0, 0, 0, 0);
  problemsLayout->addWidget(diagnosticList_);
  problemsLayout->addWidget(fixButton_);
  auto *left = new QSplitter(Qt::Vertical);
  left->addWidget(editor_);
  left->addWidget(problems);
  left->setStretchFactor(0, 4);
  left->setStretchFactor(1, 1);
  leftSplit_ = left;

  viewport_ = new Viewport;
  auto *views = new ViewportRow;
  views->setAutoFillBackground(true);
  views->setStyleSheet("background-color: rgb(118, 118, 118);");
  views->setMinimumSize(240, 240);
  views->add(viewport_);
  viewRow_ = views;

  tabs_ = new QTabWidget;
  // A tab of parameters per BRDF open (the tab bar shows only when
  // comparing): each BRDF's own controls (issue #37).
  parameterTabs_ = new QTabWidget;
  parameterTabs_->setTabBarAutoHide(true);
  parameters_ = new ParameterPanel;
  parameters_->setObjectName("parameters-0");
  parameterTabs_->addTab(parameters_, QFileInfo(options.file).fileName());
  tabs_->addTab(parameterTabs_, tr("Parameters"));
  // Two panes side by side, as Compiler Explorer shows source and output:
  // each picks any output (GLSL, HLSL, C++ or the IR).
  auto *codePage = new QWidget;
  auto *codeLayout = new QVBoxLayout(codePage);
  codeLayout->addWidget(new QLabel(tr("The code at the optimisation level chosen under View.")));
  auto *codeSplit = new QSplitter(Qt::Horizontal);
  for (int column = 0; column < 2; ++column) {
    auto *pane = new QWidget;
    auto *paneLayout = new QVBoxLayout(pane);
    paneLayout->setContentsMargins(0, 0, 0, 0);
    auto *bar = new QHBoxLayout;
    auto *choice = new QComboBox;
    choice->setObjectName(QString("code-choice-%1").arg(column));
    for (auto [title, name] : kCodePanes)
      choice->addItem(tr(title), QString(name));
    choice->setCurrentIndex(column == 0 ? 0 : int(std::size(kCodePanes)) - 1); // GLSL | IR
    // Copy and Export in a small menu, so two panes fit beside the viewport.
    auto *actions = new QToolButton;
    actions->setText(tr("Copy / Export"));
    actions->setPopupMode(QToolButton::InstantPopup);
    auto *menu = new QMenu(actions);
    QAction *copy = menu->addAction(tr("Copy"));
    QAction *exportAction = menu->addAction(tr("Export\u2026"));
    actions->setMenu(menu);
    bar->addWidget(choice, 1);
    bar->addWidget(actions);
    auto *text = new QPlainTextEdit;
    text->setReadOnly(true);
    text->setLineWrapMode(QPlainTextEdit::NoWrap);
    text->setFont(editor_->font());
    text->setObjectName(QString("code-%1").arg(column));
    text->setMinimumWidth(80); // the viewport, not the code, gets the room
    choice->setMinimumContentsLength(8);
    choice->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    paneLayout->addLayout(bar);
    paneLayout->addWidget(text);
    codeSplit->addWidget(pane);
    codePanes_.push_back({choice, text});
    connect(choice, &QComboBox::currentIndexChanged, this, [this] { refreshCode(); });
    connect(copy, &QAction::triggered, this, [text] { QApplication::clipboard()->setText(text->toPlainText()); });
    connect(exportAction, &QAction::triggered, this, [this, text] {
      QString path = QFileDialog::getSaveFileName(this, tr("Export code"));
      if (path.isEmpty())
        return;
      if (Status status = writeFileAtomically(path.toStdString(), text->toPlainText().toStdString()); !status)
        QMessageBox::warning(this, tr("Export"), QString::fromStdString(status.error()));
    });
  }
  codeLayout->addWidget(codeSplit, 1);
  tabs_->addTab(codePage, tr("Code"));
  plotTabs_ = new QTabWidget;
  plotTabs_->setObjectName("plot-tabs");
  for (auto [title, kind, name] : kPlots) {
    auto *label = new PlotLabel;
    label->setAlignment(Qt::AlignCenter);
    label->setMinimumSize(240, 180);
    label->setScaledContents(false);
    label->setMouseTracking(kind == PlotKind::Slice);
    label->setObjectName(QString("plot-%1").arg(plotLabels_.size()));
    if (kind == PlotKind::Lobe3D) // drag to turn the lobe
      label->dragged = [this](QPointF delta) {
        lobeView_[0] = std::fmod(lobeView_[0] - delta.x() * 0.5, 360.0);
        lobeView_[1] = std::clamp(lobeView_[1] + delta.y() * 0.5, -89.0, 89.0);
        refreshPlots(PlotKind::Lobe3D);
      };
    if (kind == PlotKind::Slice) // the value under the cursor
      label->readout = [this](QPointF at) { return sliceReadout(at); };
    plotLabels_.push_back(label);
    plotTabs_->addTab(label, tr(title));
  }
  tabs_->addTab(plotTabs_, tr("Plots"));
  tabs_->addTab(buildViewTab(), tr("View"));

  auto *split = new QSplitter(Qt::Horizontal);
  split->addWidget(left);
  split->addWidget(views);
  split->addWidget(tabs_);
  split->setStretchFactor(1, 1); // the viewport takes what the window grows by
  split_ = split;
  split_->setObjectName("main-split");
  setCentralWidget(split);

  compileLabel_ = new QLabel;
  compileLabel_->setObjectName("compile-status");
  checkLabel_ = new QLabel;
  checkLabel_->setObjectName("check-status");
  statusBar()->addWidget(compileLabel_, 1);
  statusBar()->addPermanentWidget(checkLabel_);
  buildMenus();

  debounceTimer_.setSingleShot(true);
  connect(&debounceTimer_, &QTimer::timeout, this, [this] {
    if (debouncer_.fire(Debouncer::Clock::now()))
      recompileNow();
    else if (auto deadline = debouncer_.deadline()) // pushed back meanwhile
      debounceTimer_.start(std::chrono::duration_cast<std::chrono::milliseconds>(*deadline - Debouncer::Clock::now()));
  });
  plotTimer_.setSingleShot(true);
  plotTimer_.setInterval(150);
  connect(&plotTimer_, &QTimer::timeout, this, [this] { refreshPlots(); });
  connect(editor_, &QPlainTextEdit::textChanged, this, &StudioWindow::textEdited);
  connect(diagnosticList_, &QListWidget::currentRowChanged, this, [this](int row) {
    const auto &d = editor_->diagnostics();
    if (row >= 0 && size_t(row) < d.size())
      editor_->goTo(d[size_t(row)].range.begin.line, d[size_t(row)].range.begin.column);
    showFixIt();
  });
  connect(diagnosticList_, &QListWidget::itemActivated, this, [this] { applyFixIt(); });
  connect(fixButton_, &QPushButton::clicked, this, [this] { applyFixIt(); });
  connect(parameters_, &ParameterPanel::valueChanged, this, [this](unsigned i, Vec3d v) {
    if (i < session_.values().size()) {
      session_.values()[i] = v;
      pushValues();
    }
  });
  connect(parameters_, &ParameterPanel::resetAll, this, [this] {
    session_.resetValues();
    pushValues();
  });
  connect(viewport_, &Viewport::viewChanged, this, [this] {
    for (Compared &c : compared_) {
      RenderSettings &other = c.view->settings();
      other.light = viewport_->settings().light;
      other.rotation = viewport_->settings().rotation;
      other.camera = viewport_->settings().camera;
      c.view->update();
    }
  });
  connect(&watcher_, &QFileSystemWatcher::fileChanged, this, &StudioWindow::fileChangedOnDisk);
  connect(&checkWatcher_, &QFutureWatcher<std::pair<unsigned, CheckReport>>::finished, this, [this] {
    auto [build, report] = checkWatcher_.result();
    if (checkPending_ || build != session_.buildNumber())
      return startCheck(); // the state moved on while it ran
    std::set<unsigned> lines;
    for (const ProblemOrigin &o : report.stress.origins)
      lines.insert(o.line);
    editor_->setFlaggedLines(lines);
    if (report.hasNonFinite()) {
      const ProblemOrigin *first = report.stress.origins.empty() ? nullptr : &report.stress.origins.front();
      checkText_ = QString("check: FAIL: %1 NaN/Inf in %2 evaluations%3")
                       .arg(report.stress.nan + report.stress.positiveInf + report.stress.negativeInf)
                       .arg(report.stress.evaluations)
                       .arg(first ? QString(", line %1: %2").arg(first->line).arg(QString::fromStdString(first->cause))
                                  : QString());
    } else {
      checkText_ = QString("check: no NaN or Inf in %1 evaluations").arg(report.stress.evaluations);
    }
    if (report.physics.albedoDefined)
      checkText_ += QString("; albedo \u2264 %1%2")
                        .arg(report.physics.maxAlbedo, 0, 'f', 3)
                        .arg(report.physics.energyGain ? tr(": gains energy") : QString());
    checkLabel_->setText(checkText_);
    checkLabel_->setStyleSheet(report.hasNonFinite() || report.physics.energyGain ? "color: #cb2431;" : "");
  });

  setMesh(options_.mesh);
  // --tab=NAME, or plots:PLOT for one of the plots.
  QString tab = options_.tab.section(':', 0, 0), plot = options_.tab.section(':', 1);
  if (!tab.isEmpty())
    for (int i = 0; i < tabs_->count(); ++i)
      if (tabs_->tabText(i).compare(tab, Qt::CaseInsensitive) == 0)
        tabs_->setCurrentIndex(i);
  if (!plot.isEmpty()) {
    QStringList names;
    for (size_t i = 0; i < std::size(kPlots); ++i) {
      names << kPlots[i].name;
      if (plot == kPlots[i].name)
        plotTabs_->setCurrentIndex(int(i));
    }
    if (!names.contains(plot))
      startupErrors_ << QString("unknown plot '%1' in --tab; the plots are %2").arg(plot, names.join(", "));
  }
  if (!options_.file.isEmpty())
    loadFile(options_.file);
  if (session_.hasBuild() && !options_.params.isEmpty()) {
    std::vector<std::string> assignments;
    for (const QString &p : options_.params)
      assignments.push_back(p.toStdString());
    if (Status status = applyParamOverrides(session_.function(), assignments, session_.values()); !status)
      startupErrors_ << QString::fromStdString(status.error());
    pushValues();
  }
  for (const QString &path : options_.compare)
    loadCompare(path);
  resize(1600, 900);
  if (options_.rememberLayout) {
    QSettings settings;
    restoreGeometry(settings.value("layout/geometry").toByteArray());
  }
}

StudioWindow::~StudioWindow() {
  checkWatcher_.waitForFinished();
  if (options_.rememberLayout && sized_) {
    QSettings settings;
    settings.setValue("layout/geometry", saveGeometry());
    settings.setValue("layout/split", split_->saveState());
    settings.setValue("layout/left", leftSplit_->saveState());
  }
}

int StudioWindow::editorWidthFor80Columns() const {
  QFontMetrics metrics(editor_->font());
  return metrics.horizontalAdvance(QString(80, QChar('x'))) + editor_->lineNumberAreaWidth() +
         2 * editor_->frameWidth() + int(editor_->document()->documentMargin() * 2) +
         editor_->style()->pixelMetric(QStyle::PM_ScrollBarExtent) + 4;
}

void StudioWindow::showEvent(QShowEvent *event) {
  QMainWindow::showEvent(event);
  if (sized_)
    return;
  sized_ = true;
  if (options_.rememberLayout) {
    QSettings settings;
    if (split_->restoreState(settings.value("layout/split").toByteArray()) &&
        leftSplit_->restoreState(settings.value("layout/left").toByteArray()))
      return;
  }
  // The editor: 80 columns where the window leaves the viewports at least
  // a third; the panels a quarter; the viewports the rest.
  int w = width(); // the splitter itself is not laid out yet
  int panels = w * 25 / 100, editor = std::min(editorWidthFor80Columns(), w * 45 / 100);
  split_->setSizes({editor, w - editor - panels, panels});
}

QWidget *StudioWindow::buildViewTab() {
  auto *page = new QWidget;
  auto *form = new QFormLayout(page);
  levelBox_ = new QComboBox;
  levelBox_->setObjectName("level");
  levelBox_->addItems({"-O0", "-O1", "-O2", "-O3"});
  levelBox_->setCurrentText(options_.level);
  connect(levelBox_, &QComboBox::currentTextChanged, this, [this](const QString &level) {
    applyAttempt(session_.setLevel(level.toStdString()));
    for (Compared &c : compared_)
      if (c.session->setLevel(level.toStdString()).ok)
        c.view->setProgram(c.session->glsl());
  });
  form->addRow(tr("Optimisation"), levelBox_);
  meshBox_ = new QComboBox;
  meshBox_->setObjectName("mesh");
  meshBox_->addItems({"sphere", "torus", tr("OBJ file\u2026")});
  connect(meshBox_, &QComboBox::activated, this, [this](int index) {
    if (index < 2)
      return setMesh(meshBox_->itemText(index));
    QString path = QFileDialog::getOpenFileName(this, tr("Open a mesh"), {}, tr("OBJ meshes (*.obj)"));
    if (!path.isEmpty())
      setMesh(path);
  });
  form->addRow(tr("Mesh"), meshBox_);
  auto number = [&](const QString &name, double lo, double hi, double value, double step, auto apply) {
    auto *box = new QDoubleSpinBox;
    box->setObjectName(name);
    box->setRange(lo, hi);
    box->setDecimals(3);
    box->setSingleStep(step);
    box->setValue(value);
    connect(box, &QDoubleSpinBox::valueChanged, this, [this, apply](double v) {
      for (Viewport *view : allViewports()) {
        apply(view->settings(), float(v));
        view->update();
      }
    });
    return box;
  };
  // Unset (< 0) until a BRDF is loaded: pi for f_r, 1 for @cosine, as brdf-render.
  form->addRow(tr("Light intensity"), number("light-intensity", 0, 1000, 3.14159265, 0.1,
                                              [](RenderSettings &s, float v) { s.lightIntensity = v; }));
  form->addRow(tr("Exposure"), number("exposure", 0, 100, 1, 0.1, [](RenderSettings &s, float v) { s.exposure = v; }));
  form->addRow(tr("Gamma (0: sRGB)"), number("gamma", 0, 5, 0, 0.1, [](RenderSettings &s, float v) { s.gamma = v; }));
  form->addRow(tr("Background (linear)"), number("background", 0, 1, kNeutralGreyBackground, 0.02,
                                                  [](RenderSettings &s, float v) { s.background.fill(v); }));
  auto *marker = new QPushButton(tr("Hide the light marker"));
  marker->setCheckable(true);
  marker->setObjectName("hide-light");
  connect(marker, &QPushButton::toggled, this, [this](bool hide) {
    for (Viewport *view : allViewports())
      view->setShowLight(!hide);
  });
  form->addRow(marker);
  visibilityForm_ = form;
  form->addRow(new QLabel(tr("Drag: turn the mesh. Shift-drag or right-drag: move the light. Wheel: zoom.")));
  return page;
}

void StudioWindow::buildMenus() {
  QMenu *file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open\u2026"), QKeySequence::Open, this, [this] {
    QString path = QFileDialog::getOpenFileName(this, tr("Open a BRDF"), {}, tr("BRDFs (*.brdf *.bir)"));
    if (!path.isEmpty())
      loadFile(path);
  });
  file->addAction(tr("&Save"), QKeySequence::Save, this, [this] {
    if (file_.isEmpty())
      return;
    std::string text = editor_->toPlainText().toStdString();
    if (Status status = writeFileAtomically(file_.toStdString(), text); !status)
      QMessageBox::warning(this, tr("Save"), QString::fromStdString(status.error()));
    else
      diskText_ = editor_->toPlainText();
  });
  file->addAction(tr("Compare &with\u2026"), this, [this] {
    QString path = QFileDialog::getOpenFileName(this, tr("Compare with"), {}, tr("BRDFs and scenes (*.brdf *.bir *.json)"));
    if (!path.isEmpty())
      loadCompare(path);
  });
  file->addSeparator();
  file->addAction(tr("Save &image\u2026"), this, [this] {
    QString path = QFileDialog::getSaveFileName(this, tr("Save image"), {}, tr("PNG (*.png)"));
    if (path.isEmpty())
      return;
    if (Status saved = saveImageAtomically(viewport_->frame(), path); !saved)
      QMessageBox::warning(this, tr("Save image"), QString::fromStdString(saved.error()));
  });
  file->addAction(tr("Save &plot\u2026"), this, [this] {
    QString path = QFileDialog::getSaveFileName(this, tr("Save plot"), {}, tr("PNG (*.png);;SVG (*.svg)"));
    if (path.isEmpty())
      return;
    if (Status saved = savePlot(path); !saved)
      QMessageBox::warning(this, tr("Save plot"), QString::fromStdString(saved.error()));
  });
  file->addAction(tr("Copy the brdf-render &command"), this,
                  [this] { QApplication::clipboard()->setText(renderCommand("out.png")); });
  file->addAction(tr("Save &preset\u2026"), this, [this] {
    if (!session_.hasBuild())
      return;
    QString path = QFileDialog::getSaveFileName(this, tr("Save preset"), {}, tr("Presets (*.json)"));
    if (path.isEmpty())
      return;
    std::string text = presetJson(session_.function(), session_.values(), file_.toStdString());
    if (Status status = writeFileAtomically(path.toStdString(), text); !status)
      QMessageBox::warning(this, tr("Save preset"), QString::fromStdString(status.error()));
  });
  file->addAction(tr("&Load preset\u2026"), this, [this] {
    if (!session_.hasBuild())
      return;
    QString path = QFileDialog::getOpenFileName(this, tr("Load preset"), {}, tr("Presets (*.json)"));
    QString error;
    QString text = path.isEmpty() ? QString() : readText(path, error);
    if (path.isEmpty())
      return;
    std::string problem = error.isEmpty()
                              ? applyPreset(session_.function(), text.toStdString(), session_.values()).error()
                              : error.toStdString();
    if (!problem.empty())
      QMessageBox::warning(this, tr("Load preset"), QString::fromStdString(problem));
    pushValues();
  });
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
}

void StudioWindow::setMesh(const QString &name) {
  Mesh mesh;
  if (name == "sphere")
    mesh = makeSphere();
  else if (name == "torus")
    mesh = makeTorus();
  else if (Status status = loadObj(name.toStdString(), mesh); !status) {
    startupErrors_ << QString::fromStdString(status.error());
    statusBar()->showMessage(QString::fromStdString(status.error()), 8000);
    return;
  }
  for (Viewport *view : allViewports())
    view->setMesh(mesh);
  options_.mesh = name;
}

void StudioWindow::loadFile(const QString &path) {
  QString error;
  QString text = readText(path, error);
  if (!error.isEmpty()) {
    startupErrors_ << error;
    statusBar()->showMessage(error, 8000);
    return;
  }
  if (!file_.isEmpty())
    watcher_.removePath(file_);
  file_ = path;
  diskText_ = text;
  watcher_.addPath(path);
  setWindowTitle(QString("%1 \u2014 brdf-studio").arg(QFileInfo(path).fileName()));
  {
    QSignalBlocker block(editor_);
    editor_->setPlainText(text);
  }
  recompileNow();
}

void StudioWindow::fileChangedOnDisk(const QString &path) {
  // An editor that saves by renaming replaces the file: watch the new one.
  if (!watcher_.files().contains(path) && QFileInfo::exists(path))
    watcher_.addPath(path);
  QString error;
  QString text = readText(path, error);
  if (!error.isEmpty() || text == diskText_)
    return;
  if (editor_->toPlainText() != diskText_) {
    statusBar()->showMessage(tr("%1 changed on disk; you have unsaved edits, so it was not reloaded").arg(path), 8000);
    return;
  }
  diskText_ = text;
  {
    QSignalBlocker block(editor_);
    editor_->setPlainText(text);
  }
  recompileNow();
  statusBar()->showMessage(tr("reloaded %1 (changed on disk)").arg(QFileInfo(path).fileName()), 4000);
}

void StudioWindow::textEdited() {
  // Rehighlighting signals a change too; only an edit of the text counts.
  if (editor_->toPlainText() == compiledText_)
    return;
  debouncer_.poke(Debouncer::Clock::now());
  debounceTimer_.start(debouncer_.delay());
}

void StudioWindow::recompileNow() {
  std::string name = file_.isEmpty() ? "<editor>" : file_.toStdString();
  compiledText_ = editor_->toPlainText();
  applyAttempt(session_.compile(editor_->toPlainText().toStdString(), name));
}

void StudioWindow::applyAttempt(const StudioAttempt &attempt) {
  editor_->setDiagnostics(attempt.diagnostics.all());
  diagnosticList_->clear();
  for (const Diagnostic &d : attempt.diagnostics) {
    QString where = d.range.begin.valid() ? QString("%1:%2: ").arg(d.range.begin.line).arg(d.range.begin.column) : "";
    QString text = where + (d.severity == Severity::Error ? "error: " : "warning: ") + QString::fromStdString(d.message);
    if (!d.fixIts.empty())
      text += tr("  [fix-it]");
    auto *item = new QListWidgetItem(text, diagnosticList_);
    item->setForeground(d.severity == Severity::Error ? QColor("#cb2431") : QColor("#b08800"));
  }
  showFixIt();
  if (attempt.ok) {
    const Function &f = session_.function();
    std::vector<std::string> names;
    for (const Parameter &p : f.params)
      names.push_back(p.name);
    editor_->setParameterNames(names);
    viewport_->setProgram(session_.glsl());
    auto *intensity = findChild<QDoubleSpinBox *>("light-intensity");
    if (viewport_->settings().lightIntensity < 0 || session_.buildNumber() == 1)
      intensity->setValue(f.cosineIncluded ? 1.0 : 3.14159265);
    viewport_->settings().lightIntensity = float(intensity->value());
    compileLabel_->setText(QString("compiled %1 at %2 in %3 ms: %4 instructions")
                               .arg(QString::fromStdString(f.name), session_.level().c_str())
                               .arg(attempt.milliseconds, 0, 'f', 1)
                               .arg(session_.module().instructionCount()));
    compileLabel_->setStyleSheet("");
    pushValues();
    refreshCode();
  } else {
    compileLabel_->setText(QString("%1 error(s) in %2 ms%3")
                               .arg(attempt.diagnostics.errorCount())
                               .arg(attempt.milliseconds, 0, 'f', 1)
                               .arg(session_.hasBuild() ? tr(": showing the last good shader") : QString()));
    compileLabel_->setStyleSheet("color: #cb2431;");
  }
  Q_EMIT compiled(attempt.ok);
}

// The diagnostic a fix-it applies to: the selected one, or else the first
// that has one.
const Diagnostic *StudioWindow::fixItTarget() const {
  const auto &d = editor_->diagnostics();
  int row = diagnosticList_->currentRow();
  if (row >= 0 && size_t(row) < d.size())
    return d[size_t(row)].fixIts.empty() ? nullptr : &d[size_t(row)];
  for (const Diagnostic &x : d)
    if (!x.fixIts.empty())
      return &x;
  return nullptr;
}

void StudioWindow::showFixIt() {
  const Diagnostic *d = fixItTarget();
  fixButton_->setVisible(d != nullptr);
  if (d)
    fixButton_->setText(tr("Apply fix-it: %1").arg(QString::fromStdString(d->fixIts.front().replacement)));
}

void StudioWindow::applyFixIt() {
  const Diagnostic *d = fixItTarget();
  if (!d)
    return;
  std::vector<FixIt> fixes = d->fixIts; // the edit recompiles and replaces the list
  for (auto it = fixes.rbegin(); it != fixes.rend(); ++it) // from the end, so earlier ranges stay put
    editor_->applyFixIt(*it);
}

void StudioWindow::pushValues() {
  if (!session_.hasBuild())
    return;
  parameters_->show(session_.function(), session_.values());
  viewport_->setParameterValues(session_.values());
  plotTimer_.start(); // the plots, then the check
}

void StudioWindow::pushCompareValues(size_t k) {
  Compared &c = compared_.at(k);
  c.parameters->show(c.session->function(), c.session->values());
  c.view->setParameterValues(c.session->values());
  plotTimer_.start();
}

std::vector<Viewport *> StudioWindow::allViewports() const {
  std::vector<Viewport *> views = {viewport_};
  for (const Compared &c : compared_)
    views.push_back(c.view);
  return views;
}

void StudioWindow::setVisible(size_t k, bool visible) {
  (k == 0 ? mainVisible_ : compared_.at(k - 1).visible) = visible;
  allViewports().at(k)->setVisible(visible);
  static_cast<ViewportRow *>(viewRow_)->relayout();
  for (QCheckBox *box : findChildren<QCheckBox *>(QString("show-%1").arg(k)))
    box->setChecked(visible);
  plotTimer_.start();
}

void StudioWindow::solo(size_t k) {
  for (size_t i = 0; i <= compared_.size(); ++i)
    setVisible(i, i == k);
}

void StudioWindow::rebuildVisibilityRows() {
  if (!visibilityForm_)
    return;
  if (visibilityFirstRow_ == 0) {
    visibilityForm_->addRow(new QLabel(tr("BRDFs: shown in the viewports and the plots")));
    visibilityFirstRow_ = visibilityForm_->rowCount();
  }
  while (visibilityForm_->rowCount() > visibilityFirstRow_)
    visibilityForm_->removeRow(visibilityForm_->rowCount() - 1);
  for (size_t k = 0; k <= compared_.size(); ++k) {
    auto *row = new QWidget;
    auto *layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 0, 0, 0);
    auto *show = new QCheckBox(k == 0 ? QFileInfo(file_).fileName() : compared_[k - 1].label);
    show->setObjectName(QString("show-%1").arg(k));
    show->setChecked(isShown(k));
    connect(show, &QCheckBox::toggled, this, [this, k](bool on) {
      if (on != isShown(k))
        setVisible(k, on);
    });
    auto *soloButton = new QPushButton(tr("Solo"));
    soloButton->setObjectName(QString("solo-%1").arg(k));
    connect(soloButton, &QPushButton::clicked, this, [this, k] { solo(k); });
    layout->addWidget(show, 1);
    layout->addWidget(soloButton);
    visibilityForm_->addRow(row);
  }
}

void StudioWindow::refreshCode() {
  for (auto [choice, text] : codePanes_) {
    Expected<std::string> code = session_.code(choice->currentData().toString().toStdString());
    text->setPlainText(QString::fromStdString(code ? *code : code.error()));
  }
}

PlotSettings StudioWindow::plotSettings(PlotKind kind) const {
  PlotSettings settings;
  settings.kind = kind;
  settings.samples = 32;
  settings.width = 480;
  settings.height = 360;
  settings.viewAzimuthDegrees = lobeView_[0];
  settings.viewElevationDegrees = lobeView_[1];
  return settings;
}

QString StudioWindow::sliceReadout(QPointF at) const {
  PlotSettings settings = plotSettings(PlotKind::Slice);
  std::optional<SliceCell> cell = sliceCellAt(settings, slices_.size(), at.x(), at.y());
  if (!cell)
    return {};
  double value = slices_[cell->panel].at(cell->thetaH, cell->thetaD);
  return QString("%1: theta_h %2\u00b0, theta_d %3\u00b0: f_r %4")
      .arg(QString::fromStdString(slices_[cell->panel].label))
      .arg(cell->thetaH + 0.5)
      .arg(cell->thetaD + 0.5)
      .arg(std::isfinite(value) ? QString::number(value, 'g', 6) : QString("undefined (below the horizon)"));
}

std::vector<PlotInput> StudioWindow::plotInputs() const {
  std::vector<PlotInput> inputs;
  if (mainVisible_ && session_.hasBuild())
    inputs.push_back({&session_.function(), session_.values(), session_.function().name});
  for (const Compared &c : compared_)
    if (c.visible && c.session->hasBuild())
      inputs.push_back({&c.session->function(), c.session->values(), c.session->function().name});
  return inputs;
}

Status StudioWindow::savePlot(const QString &path) const {
  std::vector<PlotInput> inputs = plotInputs();
  if (inputs.empty())
    return failure("no BRDF is shown to plot");
  PlotSettings settings = plotSettings(kPlots[size_t(std::max(0, plotTabs_->currentIndex()))].kind);
  settings.width = 960; // twice the tab's size, for a page
  settings.height = 720;
  settings.samples = 64;
  return plotToFile(inputs, settings, path.toStdString());
}

void StudioWindow::refreshPlots(std::optional<PlotKind> only) {
  if (!session_.hasBuild())
    return;
  std::vector<PlotInput> inputs = plotInputs();
  if (inputs.empty()) { // nothing shown: no plots
    for (QLabel *label : plotLabels_)
      label->setText(tr("No BRDF is shown (View: BRDFs)"));
    return;
  }
  QTemporaryDir dir;
  for (size_t i = 0; i < plotLabels_.size(); ++i) {
    if (only && kPlots[i].kind != *only)
      continue;
    PlotSettings settings = plotSettings(kPlots[i].kind);
    std::string path = dir.filePath(QString("plot%1.png").arg(i)).toStdString();
    std::string error;
    if (settings.kind == PlotKind::Slice) { // kept for the readout
      slices_ = sampleSlices(inputs, settings);
      error = drawSlices(slices_, settings, path).error();
    } else {
      error = plotToFile(inputs, settings, path).error();
    }
    if (error.empty())
      plotLabels_[i]->setPixmap(QPixmap(QString::fromStdString(path)));
    else
      plotLabels_[i]->setText(QString::fromStdString(error));
  }
  if (!only)
    startCheck();
}

void StudioWindow::startCheck() {
  if (!session_.hasBuild())
    return;
  if (checkWatcher_.isRunning()) { // one at a time: the newest state runs next
    checkPending_ = true;
    return;
  }
  checkPending_ = false;
  // The check compiles its own copy off the GUI thread; a result for an
  // older build is dropped when it arrives.
  std::string text = session_.buildText(), name = session_.buildName(), level = session_.level();
  std::vector<Vec3d> values = session_.values();
  unsigned build = session_.buildNumber();
  checkLabel_->setText(tr("check: running\u2026"));
  checkWatcher_.setFuture(QtConcurrent::run([text, name, level, values, build] {
    return std::pair<unsigned, CheckReport>(build, quickCheck(text, name, level, values));
  }));
}

bool StudioWindow::checkRunning() const { return checkWatcher_.isRunning() || checkPending_; }
QString StudioWindow::checkText() const { return checkText_; }
QString StudioWindow::statusText() const { return compileLabel_->text(); }

QString StudioWindow::renderCommand(const QString &output, size_t k) const {
  bool other = k > 0 && k <= compared_.size();
  const StudioSession &session = other ? *compared_[k - 1].session : session_;
  const Viewport *view = other ? compared_[k - 1].view : viewport_;
  return QString::fromStdString(
      session.renderCommand(view->settings(), (other ? compared_[k - 1].file : file_).toStdString(),
                            output.toStdString()) +
      (options_.mesh == "sphere" ? "" : " --mesh=" + options_.mesh.toStdString()));
}

void StudioWindow::loadCompareScene(const QString &path) {
  QString error;
  QString text = readText(path, error);
  QJsonParseError parse;
  QJsonDocument scene = error.isEmpty() ? QJsonDocument::fromJson(text.toUtf8(), &parse) : QJsonDocument();
  if (error.isEmpty() && (scene.isNull() || !scene.object().value("materials").isArray()))
    error = QString("%1: not a scene file with a \"materials\" array (docs/scenes.md)").arg(path);
  if (!error.isEmpty()) {
    startupErrors_ << error;
    return;
  }
  QJsonArray materials = scene.object().value("materials").toArray();
  for (qsizetype i = 0; i < materials.size(); ++i) {
    QJsonObject m = materials[i].toObject();
    QString where = QString("%1: materials[%2]").arg(QFileInfo(path).fileName()).arg(i);
    QString name = m.value("name").toString(), brdf = m.value("brdf").toString();
    if (name.isEmpty() || brdf.isEmpty()) {
      startupErrors_ << where + ": a material needs \"name\" and \"brdf\"";
      continue;
    }
    size_t before = compared_.size();
    loadCompare(QFileInfo(path).dir().filePath(brdf)); // relative to the scene, as brdf-emit --scene reads it
    if (compared_.size() == before)
      continue;
    Compared &c = compared_.back();
    if (m.contains("bind"))
      if (Status bound = applyPreset(c.session->function(), QJsonDocument(m).toJson().toStdString(), c.session->values());
          !bound)
        startupErrors_ << where + ": " + QString::fromStdString(bound.error());
    c.label = name;
    c.view->setCaption(name);
    parameterTabs_->setTabText(int(compared_.size()), name);
    pushCompareValues(compared_.size() - 1);
  }
  rebuildVisibilityRows();
}

void StudioWindow::loadCompare(const QString &path) {
  if (path.endsWith(".json", Qt::CaseInsensitive))
    return loadCompareScene(path);
  QString error;
  QString text = readText(path, error);
  if (!error.isEmpty()) {
    startupErrors_ << error;
    return;
  }
  auto session = std::make_unique<StudioSession>(session_.level());
  session->setWarnings(options_.warnings);
  StudioAttempt attempt = session->compile(text.toStdString(), path.toStdString());
  if (!attempt.ok) {
    startupErrors_ << QString::fromStdString(attempt.diagnostics.format());
    return;
  }
  size_t k = compared_.size();
  Compared &c = compared_.emplace_back();
  c.file = path;
  c.label = QFileInfo(path).fileName();
  c.session = std::move(session);
  c.view = new Viewport;
  static_cast<ViewportRow *>(viewRow_)->add(c.view);
  RenderSettings &s = c.view->settings();
  s = viewport_->settings();
  s.lightIntensity = c.session->function().cosineIncluded ? 1.0f : 3.14159265f;
  c.view->setProgram(c.session->glsl());
  c.view->setParameterValues(c.session->values());
  c.view->setCaption(QFileInfo(path).fileName());
  c.view->setShowLight(viewport_->showsLight());
  setMesh(options_.mesh);
  viewport_->setCaption(QFileInfo(file_).fileName());
  c.parameters = new ParameterPanel;
  c.parameters->setObjectName(QString("parameters-%1").arg(k + 1));
  parameterTabs_->addTab(c.parameters, QFileInfo(path).fileName());
  connect(c.parameters, &ParameterPanel::valueChanged, this, [this, k](unsigned i, Vec3d v) {
    if (i < compared_[k].session->values().size()) {
      compared_[k].session->values()[i] = v;
      pushCompareValues(k);
    }
  });
  connect(c.parameters, &ParameterPanel::resetAll, this, [this, k] {
    compared_[k].session->resetValues();
    pushCompareValues(k);
  });
  c.parameters->show(c.session->function(), c.session->values());
  rebuildVisibilityRows();
  plotTimer_.start();
}

} // namespace brdf::studio
