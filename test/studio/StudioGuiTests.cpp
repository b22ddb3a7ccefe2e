// brdf-studio's window under QTest, as a user drives it: set a parameter
// through its widget, move the light with the mouse, compare the viewport
// with brdf-render for the same state; type an error, fix it; rewrite the
// file on disk. Run under a virtual X server (run-gui-tests.sh).
#include "FormulaEditor.h"
#include "brdf/Plot.h"
#include <QLabel>
#include "StudioWindow.h"
#include "Viewport.h"
#include <QApplication>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QListWidget>
#include <QMouseEvent>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSplitter>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTabWidget>
#include <QTest>
#include <cmath>

using namespace brdf::studio;

namespace {

double psnr(const QImage &a, const QImage &b) {
  QImage x = a.convertToFormat(QImage::Format_RGB888), y = b.convertToFormat(QImage::Format_RGB888);
  if (x.size() != y.size())
    return 0;
  double sum = 0;
  for (int row = 0; row < x.height(); ++row) {
    const uchar *p = x.constScanLine(row), *q = y.constScanLine(row);
    for (int i = 0; i < x.width() * 3; ++i)
      sum += double(p[i] - q[i]) * double(p[i] - q[i]);
  }
  double mse = sum / (double(x.width()) * x.height() * 3);
  return mse == 0 ? 99 : 10 * std::log10(255.0 * 255.0 / mse);
}

void writeFile(const QString &path, const QByteArray &text) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
  f.write(text);
}

QByteArray readFile(const QString &path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void sendMouse(QWidget *w, QEvent::Type type, QPointF at, Qt::MouseButton button, Qt::MouseButtons buttons,
               Qt::KeyboardModifiers modifiers) {
  QMouseEvent event(type, at, w->mapToGlobal(at), button, buttons, modifiers);
  QApplication::sendEvent(w, &event);
}

// What `brdf-render` draws of BRDF k of the window (0: the edited one),
// by the command the studio gives for it; a null image, with the reason
// printed, where it fails.
QImage brdfRenderOf(const StudioWindow &window, size_t k, const QString &output) {
  QStringList arguments = QProcess::splitCommand(window.renderCommand(output, k));
  if (arguments.value(0) != "brdf-render") {
    qWarning("not a brdf-render command: %s", qPrintable(arguments.join(' ')));
    return {};
  }
  arguments.removeFirst();
  QProcess render;
  render.start(BRDF_TOOLS_DIR "/brdf-render", arguments);
  if (!render.waitForFinished(60000) || render.exitCode() != 0) {
    qWarning("brdf-render failed: %s", render.readAllStandardError().constData());
    return {};
  }
  return QImage(output);
}

} // namespace

class StudioGuiTests : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString file_;

  StudioOptions options() {
    StudioOptions o;
    o.file = file_;
    o.debounce = std::chrono::milliseconds(100);
    return o;
  }

  // Opens the window at a size where every panel fits and waits for the
  // viewport's first frame. QVERIFY returns from here, so the caller
  // checks QTest::currentTestFailed().
  static void showAndDraw(StudioWindow &window) {
    window.resize(1200, 700);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QTRY_VERIFY(window.viewport()->framesDrawn() > 0);
  }

private Q_SLOTS:
  void init() {
    file_ = dir_.filePath("blinn-phong-params.brdf");
    QFile::remove(file_);
    writeFile(file_, readFile(BRDF_SOURCE_DIR "/examples/paper/blinn-phong-params.brdf"));
  }

  void parameterAndLightMatchBrdfRender() {
    StudioWindow window(options());
    Viewport *view = window.viewport();
    showAndDraw(window);
    QVERIFY(!QTest::currentTestFailed());
    QVERIFY2(view->glError().isEmpty(), qPrintable(view->glError()));
    window.findChild<QPushButton *>("hide-light")->click();

    // A parameter, through its widget.
    auto *ks = window.findChild<QDoubleSpinBox *>("param-ks");
    QVERIFY(ks);
    ks->setValue(0.9);
    QCOMPARE(window.session().values()[1][0], 0.9);
    // The light, by a Shift-drag across the viewport.
    std::array<float, 3> before = view->settings().light;
    QPointF a(view->width() * 0.5, view->height() * 0.5), b(view->width() * 0.3, view->height() * 0.6);
    sendMouse(view, QEvent::MouseButtonPress, a, Qt::LeftButton, Qt::LeftButton, Qt::ShiftModifier);
    sendMouse(view, QEvent::MouseMove, b, Qt::NoButton, Qt::LeftButton, Qt::ShiftModifier);
    sendMouse(view, QEvent::MouseButtonRelease, b, Qt::LeftButton, Qt::NoButton, Qt::ShiftModifier);
    QVERIFY(view->settings().light != before);
    // And the mesh, by a plain drag (the sphere's tangents turn with it).
    sendMouse(view, QEvent::MouseButtonPress, a, Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
    sendMouse(view, QEvent::MouseMove, b, Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    sendMouse(view, QEvent::MouseButtonRelease, b, Qt::LeftButton, Qt::NoButton, Qt::NoModifier);
    QVERIFY(view->settings().rotation[0] < 1);

    unsigned frames = view->framesDrawn();
    view->update();
    QTRY_VERIFY(view->framesDrawn() > frames);
    QImage shown = view->grabFramebuffer();
    QVERIFY(!shown.isNull());

    QImage expected = brdfRenderOf(window, 0, dir_.filePath("reference.png"));
    QVERIFY(!expected.isNull());
    QCOMPARE(expected.size(), shown.size() * shown.devicePixelRatio());
    double db = psnr(shown, expected);
    qInfo("viewport against brdf-render --backend=gl: PSNR %.1f dB (%dx%d)", db, shown.width(), shown.height());
    QVERIFY2(db >= 40, qPrintable(QString("PSNR %1 dB").arg(db)));
    // Save image writes the frame as drawn, which is brdf-render's too.
    QVERIFY(psnr(view->frame(), expected) >= 40);
  }

  // Compare mode at every window shape (issue #37): each view is square,
  // whole and on screen, its sphere whole and round, and each matches
  // brdf-render of its BRDF at that size.
  void compareViewsFitAtEverySize() {
    StudioOptions o = options();
    o.compare = QStringList{BRDF_SOURCE_DIR "/examples/cook-torrance.brdf"};
    StudioWindow window(o);
    showAndDraw(window);
    QVERIFY(!QTest::currentTestFailed());
    window.findChild<QPushButton *>("hide-light")->click();
    Viewport *views[2] = {window.viewport(), window.compareViewport()};
    QVERIFY(views[1]);
    QWidget *area = views[0]->parentWidget();
    for (QSize size : {QSize(1600, 700), QSize(900, 1000), QSize(1000, 1000), QSize(1000, 900)}) {
      window.resize(size);
      QTRY_COMPARE(window.size(), size);
      QTest::qWait(100);
      for (int k = 0; k < 2; ++k) {
        Viewport *view = views[k];
        QString what = QString("%1x%2, view %3").arg(size.width()).arg(size.height()).arg(k);
        QRect box = view->geometry();
        QVERIFY2(box.width() == box.height() && box.width() >= 100, qPrintable(what + ": not square or too small"));
        QVERIFY2(area->rect().contains(box), qPrintable(what + ": not inside the viewport area"));
        QVERIFY2(!box.intersects(views[1 - k]->geometry()), qPrintable(what + ": overlaps the other view"));
        unsigned frames = view->framesDrawn();
        view->update();
        QTRY_VERIFY(view->framesDrawn() > frames);
        // The frame as rendered, without the caption drawn over it.
        QImage shown = view->frame().convertToFormat(QImage::Format_RGB888);
        QCOMPARE(shown.size(), box.size() * view->devicePixelRatio());
        // The silhouette: every pixel that is not the grey background.
        QColor grey = shown.pixelColor(0, 0);
        int left = shown.width(), right = -1, top = shown.height(), bottom = -1;
        for (int y = 0; y < shown.height(); ++y)
          for (int x = 0; x < shown.width(); ++x) {
            QColor c = shown.pixelColor(x, y);
            if (std::abs(c.red() - grey.red()) + std::abs(c.green() - grey.green()) + std::abs(c.blue() - grey.blue()) > 6) {
              left = std::min(left, x), right = std::max(right, x);
              top = std::min(top, y), bottom = std::max(bottom, y);
            }
          }
        QVERIFY2(right >= 0, qPrintable(what + ": no sphere"));
        QVERIFY2(left > 0 && top > 0 && right < shown.width() - 1 && bottom < shown.height() - 1,
                 qPrintable(what + ": the sphere touches the border"));
        double w = right - left + 1, h = bottom - top + 1;
        QVERIFY2(std::abs(w / h - 1) <= 0.01, qPrintable(what + QString(": silhouette %1 x %2").arg(w).arg(h)));
        QImage expected = brdfRenderOf(window, size_t(k), dir_.filePath(QString("compare-%1.png").arg(k)));
        QVERIFY(!expected.isNull());
        double db = psnr(shown, expected);
        qInfo("%s: %dx%d, silhouette %.0f x %.0f, PSNR %.1f dB against brdf-render", qPrintable(what),
              shown.width(), shown.height(), w, h, db);
        QVERIFY2(db >= 40, qPrintable(what + QString(": PSNR %1 dB").arg(db)));
      }
    }
  }

  // At the default size the editor shows 80 columns and the diagnostics
  // wrap (issue #37); the layout is remembered between runs.
  void defaultLayoutShowsTheFormula() {
    StudioWindow window(options());
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QCOMPARE(window.size(), QSize(1600, 900));
    FormulaEditor *editor = window.editor();
    QTRY_VERIFY(editor->viewport()->width() > 0);
    int columns = (editor->viewport()->width() - int(editor->document()->documentMargin() * 2)) /
                  QFontMetrics(editor->font()).horizontalAdvance('x');
    qInfo("the editor shows %d columns at 1600x900", columns);
    QVERIFY2(columns >= 80, qPrintable(QString("%1 columns").arg(columns)));
    QVERIFY(window.diagnosticList()->wordWrap());
    QVERIFY(window.viewport()->width() >= 300);
  }

  void layoutPersistsBetweenRuns() {
    QTemporaryDir settingsDir;
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir.path());
    StudioOptions o = options();
    o.rememberLayout = true;
    QList<int> chosen;
    {
      StudioWindow first(o);
      first.show();
      QVERIFY(QTest::qWaitForWindowExposed(&first));
      auto *split = first.findChild<QSplitter *>("main-split");
      QVERIFY(split);
      chosen = split->sizes();
      chosen[0] -= 150, chosen[1] += 150; // the user drags the editor's edge
      split->setSizes(chosen);
      chosen = split->sizes();
    }
    StudioWindow second(o);
    second.show();
    QVERIFY(QTest::qWaitForWindowExposed(&second));
    QCOMPARE(second.findChild<QSplitter *>("main-split")->sizes(), chosen);
  }

  // With two BRDFs, each has its own tab of parameters: the compared one's
  // controls change the compared view only, which then matches brdf-render
  // at the new value (issue #37).
  void compareHasItsOwnParameters() {
    StudioOptions o = options();
    o.compare = QStringList{BRDF_SOURCE_DIR "/examples/cook-torrance.brdf"};
    StudioWindow window(o);
    showAndDraw(window);
    QVERIFY(!QTest::currentTestFailed());
    window.findChild<QPushButton *>("hide-light")->click();
    QWidget *mine = window.findChild<QWidget *>("parameters-0"), *other = window.findChild<QWidget *>("parameters-1");
    QVERIFY(mine && other);
    QVERIFY(!mine->findChild<QDoubleSpinBox *>("param-m")); // Cook-Torrance's roughness is not Blinn-Phong's
    auto *ks = other->findChild<QDoubleSpinBox *>("param-ks");
    auto *m = other->findChild<QDoubleSpinBox *>("param-m");
    QVERIFY(ks && m);
    Viewport *view = window.compareViewport();
    QImage before = view->frame().copy();
    ks->setValue(0.9);
    m->setValue(0.6);
    QCOMPARE(window.session().values()[1][0], 0.5); // Blinn-Phong's ks is untouched
    QString command = window.renderCommand(dir_.filePath("other.png"), 1);
    QVERIFY2(command.contains("ks=0.90000000000000002") && command.contains("m=0.59999999999999998"), qPrintable(command));
    unsigned frames = view->framesDrawn();
    view->update();
    QTRY_VERIFY(view->framesDrawn() > frames);
    QImage expected = brdfRenderOf(window, 1, dir_.filePath("other.png"));
    QVERIFY(!expected.isNull());
    double db = psnr(view->frame(), expected), moved = psnr(view->frame(), before);
    qInfo("the compared view at ks = 0.9, m = 0.6: PSNR %.1f dB against brdf-render; %.1f dB against before", db, moved);
    QVERIFY(db >= 40 && moved < 40);
  }

  // Any number of BRDFs: three views in a grid, a tab of parameters each,
  // Show toggles a view, Solo shows one alone, which then fills the area
  // and still matches brdf-render (issue #37).
  void threeBrdfsWithShowAndSolo() {
    StudioOptions o = options();
    o.compare = QStringList{BRDF_SOURCE_DIR "/examples/cook-torrance.brdf", BRDF_SOURCE_DIR "/examples/ggx.brdf"};
    StudioWindow window(o);
    showAndDraw(window);
    QVERIFY(!QTest::currentTestFailed());
    window.findChild<QPushButton *>("hide-light")->click();
    QCOMPARE(window.comparedCount(), size_t(2));
    std::vector<Viewport *> views = window.allViewports();
    QCOMPARE(views.size(), size_t(3));
    for (size_t i = 0; i < 3; ++i) {
      QVERIFY(window.findChild<QWidget *>(QString("parameters-%1").arg(i)));
      QRect box = views[i]->geometry();
      QVERIFY(box.width() == box.height() && box.width() >= 100);
      for (size_t j = 0; j < i; ++j)
        QVERIFY(!box.intersects(views[j]->geometry()));
    }
    int sideOfThree = views[2]->width();
    auto *show1 = window.findChild<QCheckBox *>("show-1");
    QVERIFY(show1 && show1->isChecked());
    show1->click();
    QVERIFY(views[1]->isHidden() && !window.isShown(1) && !views[0]->isHidden());
    window.findChild<QPushButton *>("solo-2")->click();
    QVERIFY(views[0]->isHidden() && views[1]->isHidden() && !views[2]->isHidden());
    QVERIFY(window.isShown(2) && !window.isShown(0));
    QTRY_VERIFY(views[2]->width() > sideOfThree);
    unsigned frames = views[2]->framesDrawn();
    views[2]->update();
    QTRY_VERIFY(views[2]->framesDrawn() > frames);
    QVERIFY(window.renderCommand("solo.png", 2).contains(BRDF_SOURCE_DIR "/examples/ggx.brdf"));
    QImage expected = brdfRenderOf(window, 2, dir_.filePath("solo.png"));
    QVERIFY(!expected.isNull());
    double db = psnr(views[2]->frame(), expected);
    qInfo("solo GGX: a %dx%d view (%d with three), PSNR %.1f dB against brdf-render", views[2]->width(),
          views[2]->height(), sideOfThree, db);
    QVERIFY(db >= 40);
  }

  // A scene file's materials (docs/scenes.md), each its BRDF with the
  // material's values, named by the material (issue #37).
  void sceneMaterialsCompare() {
    StudioOptions o = options();
    o.compare = QStringList{BRDF_SOURCE_DIR "/examples/scenes/showroom.json"};
    StudioWindow window(o);
    showAndDraw(window);
    QVERIFY(!QTest::currentTestFailed());
    QVERIFY2(window.startupErrors().isEmpty(), qPrintable(window.startupErrors().join('\n')));
    QCOMPARE(window.comparedCount(), size_t(13));
    QCOMPARE(window.comparedLabel(0), QString("red-plastic"));
    // red-plastic: kd [0.7, 0.05, 0.05], ks 0.3, c 64 on the paper's Blinn-Phong.
    const std::vector<brdf::Vec3d> &red = window.comparedValues(0);
    QCOMPARE(red[0][1], 0.05);
    QCOMPARE(red[1][0], 0.3);
    QCOMPARE(red[2][0], 64.0);
    QCOMPARE(window.comparedLabel(12), QString("unused-prototype"));
    QCOMPARE(window.comparedValues(12)[0][0], 0.1); // GGX's alpha
    QVERIFY(window.findChild<QWidget *>("parameters-13"));
    for (Viewport *view : window.allViewports())
      QTRY_VERIFY(view->framesDrawn() > 0);
    QImage expected = brdfRenderOf(window, 1, dir_.filePath("red-plastic.png"));
    QVERIFY(!expected.isNull());
    double db = psnr(window.allViewports()[1]->frame(), expected);
    qInfo("red-plastic from the scene: PSNR %.1f dB against brdf-render", db);
    QVERIFY(db >= 40);
  }

  // The Plots tab's 3D lobe turns with a drag, and the slice reads out the
  // cell under the cursor (issue #37).
  void lobeTurnsAndSliceReadsOut() {
    StudioWindow window(options());
    showAndDraw(window);
    QVERIFY(!QTest::currentTestFailed());
    auto *slice = window.findChild<QLabel *>("plot-3"), *lobe = window.findChild<QLabel *>("plot-4");
    QVERIFY(slice && lobe);
    QTRY_VERIFY(!lobe->pixmap().isNull() && !slice->pixmap().isNull());
    QImage before = lobe->pixmap().toImage();
    QPointF a(lobe->width() / 2.0, lobe->height() / 2.0), b = a + QPointF(60, 20);
    sendMouse(lobe, QEvent::MouseButtonPress, a, Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
    sendMouse(lobe, QEvent::MouseMove, b, Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    sendMouse(lobe, QEvent::MouseButtonRelease, b, Qt::LeftButton, Qt::NoButton, Qt::NoModifier);
    QImage after = lobe->pixmap().toImage();
    QVERIFY(after.size() == before.size() && psnr(after, before) < 30);
    // The point of the slice's first panel at theta_h = 10.5, theta_d = 40.5.
    brdf::PlotSettings settings;
    settings.width = 480, settings.height = 360;
    brdf::SlicePanel panel = brdf::slicePanel(settings, 1, 0);
    QSize picture = slice->pixmap().size();
    QPointF at(panel.left + panel.side * 10.5 / 90 + (slice->width() - picture.width()) / 2.0,
               panel.top + panel.side * (1 - 40.5 / 90) + (slice->height() - picture.height()) / 2.0);
    sendMouse(slice, QEvent::MouseMove, at, Qt::NoButton, Qt::NoButton, Qt::NoModifier);
    QString text = slice->toolTip();
    qInfo("the slice under the cursor: %s", qPrintable(text));
    QVERIFY2(text.startsWith(QString::fromUtf8("Blinn-Phong: theta_h 10.5\u00b0, theta_d 40.5\u00b0: f_r ")),
             qPrintable(text));
    // File > Save plot: the current plot, as PNG and as SVG.
    window.findChild<QTabWidget *>("plot-tabs")->setCurrentIndex(3);
    QString png = dir_.filePath("slice.png"), svg = dir_.filePath("slice.svg");
    QVERIFY(window.savePlot(png) && window.savePlot(svg));
    QCOMPARE(QImage(png).size(), QSize(960, 720));
    QVERIFY(readFile(svg).startsWith("<?xml"));
    QVERIFY(!window.savePlot(dir_.filePath("slice.jpg")));
  }

  // The light marker is in the default view (the light itself is behind
  // the camera there), drawn where lightMarkerAt() says, follows the
  // light, and goes with View > Hide the light marker (issue #37).
  void lightMarkerIsInTheDefaultView() {
    StudioWindow window(options());
    Viewport *view = window.viewport();
    showAndDraw(window);
    QVERIFY(!QTest::currentTestFailed());
    auto yellowAt = [&](QPointF at) {
      unsigned frames = view->framesDrawn();
      view->update();
      if (!QTest::qWaitFor([&] { return view->framesDrawn() > frames; }))
        return false;
      QImage shown = view->grabFramebuffer();
      QColor c = shown.pixelColor((at * shown.devicePixelRatio()).toPoint());
      return std::abs(c.red() - 255) <= 8 && std::abs(c.green() - 220) <= 8 && std::abs(c.blue() - 90) <= 8;
    };
    std::optional<QPointF> marker = view->lightMarkerAt();
    QVERIFY(marker && QRectF(view->rect()).contains(*marker));
    qInfo("the light marker at (%.0f, %.0f) in a %dx%d view", marker->x(), marker->y(), view->width(), view->height());
    QVERIFY(yellowAt(*marker));
    // Move the light: the marker moves with it.
    QPointF a(view->width() * 0.5, view->height() * 0.5), b(view->width() * 0.2, view->height() * 0.7);
    sendMouse(view, QEvent::MouseButtonPress, a, Qt::RightButton, Qt::RightButton, Qt::NoModifier);
    sendMouse(view, QEvent::MouseMove, b, Qt::NoButton, Qt::RightButton, Qt::NoModifier);
    sendMouse(view, QEvent::MouseButtonRelease, b, Qt::RightButton, Qt::NoButton, Qt::NoModifier);
    std::optional<QPointF> moved = view->lightMarkerAt();
    QVERIFY(moved && QLineF(*marker, *moved).length() > 20);
    QVERIFY(yellowAt(*moved));
    // The marker is a handle: a plain left drag from it moves the light,
    // not the mesh.
    std::array<float, 4> rotation = view->settings().rotation;
    sendMouse(view, QEvent::MouseButtonPress, *moved, Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
    QPointF toward = *moved + (QPointF(view->width() / 2.0, view->height() / 2.0) - *moved) * 0.25;
    sendMouse(view, QEvent::MouseMove, toward, Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    sendMouse(view, QEvent::MouseButtonRelease, toward, Qt::LeftButton, Qt::NoButton, Qt::NoModifier);
    QVERIFY(view->settings().rotation == rotation);
    std::optional<QPointF> dragged = view->lightMarkerAt();
    QVERIFY(dragged && QLineF(*moved, *dragged).length() > 10 && QRectF(view->rect()).contains(*dragged));
    qInfo("dragged from the marker: (%.0f, %.0f) to (%.0f, %.0f)", moved->x(), moved->y(), dragged->x(), dragged->y());
    moved = dragged;
    QVERIFY(yellowAt(*moved));
    window.findChild<QPushButton *>("hide-light")->click();
    QVERIFY(!yellowAt(*moved));
  }

  void errorKeepsLastGoodShaderThenFixUpdates() {
    StudioWindow window(options());
    Viewport *view = window.viewport();
    showAndDraw(window);
    QVERIFY(!QTest::currentTestFailed());
    QImage good = view->frame().copy();
    QSignalSpy compiled(&window, &StudioWindow::compiled);

    // Type at the end of the last line: "kd * d + ks * s" becomes an error.
    FormulaEditor *editor = window.editor();
    QTextCursor cursor = editor->cursorAt(10, 1);
    cursor.movePosition(QTextCursor::EndOfBlock);
    editor->setTextCursor(cursor);
    editor->setFocus();
    QTest::keyClicks(editor, " * 0.1 + ");
    QTRY_COMPARE(compiled.size(), 1);
    QCOMPARE(compiled.takeFirst().at(0).toBool(), false);
    QVERIFY(window.session().stale());
    QVERIFY(window.diagnosticList()->count() >= 1);
    QVERIFY(!editor->diagnostics().empty());
    QCOMPARE(editor->diagnostics().front().line(), 10u);
    QVERIFY2(window.diagnosticList()->item(0)->text().startsWith("10:"),
             qPrintable(window.diagnosticList()->item(0)->text()));
    QVERIFY(window.statusText().contains("showing the last good shader"));
    unsigned frames = view->framesDrawn();
    view->update();
    QTRY_VERIFY(view->framesDrawn() > frames);
    QCOMPARE(psnr(view->frame(), good), 99.0); // the same image, pixel for pixel

    // Fix it: delete the trailing "+ " and the image shows the new formula.
    QTest::keyClick(editor, Qt::Key_Backspace);
    QTest::keyClick(editor, Qt::Key_Backspace);
    QTRY_COMPARE(compiled.size(), 1);
    QCOMPARE(compiled.takeFirst().at(0).toBool(), true);
    QVERIFY(!window.session().stale());
    QCOMPARE(window.diagnosticList()->count(), 0);
    QTRY_VERIFY(psnr(view->frame(), good) < 60);
  }

  void reloadsWhenTheFileChangesOnDisk() {
    StudioWindow window(options());
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QTRY_VERIFY(window.viewport()->framesDrawn() > 0);
    QByteArray text = readFile(file_);
    // As an editor that writes in place.
    writeFile(file_, text.replace("param c = 32", "param c = 8"));
    QTRY_VERIFY_WITH_TIMEOUT(window.editor()->toPlainText().contains("param c = 8"), 2000);
    QTRY_COMPARE_WITH_TIMEOUT(window.session().values()[2][0], 32.0, 2000); // the value the user had persists
    // As an editor that saves by renaming a new file over the old one.
    QString temporary = dir_.filePath("next.brdf");
    writeFile(temporary, text.replace("param ks = 0.5", "param ks = 0.25"));
    QVERIFY(std::rename(temporary.toLocal8Bit().constData(), file_.toLocal8Bit().constData()) == 0);
    QTRY_VERIFY_WITH_TIMEOUT(window.editor()->toPlainText().contains("param ks = 0.25"), 2000);
  }

  void fixItAppliesWithOneActivation() {
    writeFile(file_, "param ks = 0.5\nks * powr(max(dot(N, H), 0), 8)\n");
    StudioWindow window(options());
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QCOMPARE(window.session().hasBuild(), false);
    QListWidget *list = window.diagnosticList();
    QCOMPARE(list->count(), 1);
    QVERIFY2(list->item(0)->text().contains("unknown function 'powr'") && list->item(0)->text().contains("fix"),
             qPrintable(list->item(0)->text()));
    QSignalSpy compiled(&window, &StudioWindow::compiled);
    auto *fix = window.findChild<QPushButton *>("apply-fix");
    QVERIFY(fix && fix->isVisible());
    QCOMPARE(fix->text(), QString("Apply fix-it: pow"));
    QTest::mouseClick(fix, Qt::LeftButton); // one click
    QCOMPARE(window.editor()->toPlainText(), QString("param ks = 0.5\nks * pow(max(dot(N, H), 0), 8)\n"));
    QTRY_COMPARE(compiled.size(), 1);
    QCOMPARE(compiled.takeFirst().at(0).toBool(), true);
    QTRY_VERIFY(window.viewport()->framesDrawn() > 0);
    QTest::qWait(300); // past the debounce: no second compile
    QCOMPARE(compiled.size(), 0);
  }
};

int main(int argc, char **argv) {
  useStudioSurfaceFormat();
  QApplication app(argc, argv);
  StudioGuiTests tests;
  return QTest::qExec(&tests, argc, argv);
}

#include "StudioGuiTests.moc"
