#include "brdf/WarningPolicy.h"
#include "StudioLaunch.h"
#include "Viewport.h"
#include "brdf/Version.h"
#include <QCommandLineParser>
#include <QTimer>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <sys/stat.h>
#include <unistd.h>

namespace brdf::studio {

namespace {

static const char *kUsage =
    "usage: brdf-studio [FILE.brdf] [--mesh=sphere|torus|PATH.obj] [--param NAME=VALUE]... [-O0..3]\n"
    "                   [--compare=OTHER.brdf] [--tab=parameters|code|plots[:PLOT]|view]\n"
    "                   [--screenshot=OUT.png [--size=WxH]]\n"
    "\n"
    "Edit a BRDF and see it live: the formula with its diagnostics, the generated GLSL on a\n"
    "mesh under a point light, a control per parameter, the code of every target, the plots\n"
    "and brdf-check's verdict. Drag turns the mesh, Shift-drag or right-drag moves the light,\n"
    "the wheel zooms.\n"
    "\n"
    "options:\n"
    "  --mesh=MESH           sphere (default), torus, or an OBJ file\n"
    "  --param NAME=VALUE    set a parameter (a colour: NAME=r,g,b); repeatable\n"
    "  -O0 -O1 -O2 -O3       the level of the viewport and the code view (default -O2)\n"
    "  --compare=FILE        a BRDF to compare with, in its own view on the same mesh and\n"
    "                        light; repeatable, for any number\n"
    "  --tab=TAB             the panel to show first; plots:PLOT for one plot (polar,\n"
    "                        theta-h, albedo, slice, lobe3d)\n"
    "  --screenshot=OUT.png  draw the whole window once, write it, and exit (needs a display:\n"
    "                        run under xvfb-run on a machine without one)\n"
    "  --size=WxH            the window's size (default 1600x900)\n"
    "  --help, --version\n";

} // namespace

bool answerInfoOptions(int argc, char **argv, int &status) {
  status = 0;
  for (int i = 1; i < argc; ++i) {
    std::string_view a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return true;
    }
    if (a == "--version") {
      std::printf("brdf-studio %s\n", brdf::kVersion);
      return true;
    }
  }
  return false;
}

bool prepareDisplayEnvironment() {
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY") && !std::getenv("QT_QPA_PLATFORM")) {
    std::fputs("brdf-studio: error: no display to open a window on (DISPLAY is not set); on a machine "
               "without one, run it under xvfb-run\n",
               stderr);
    return false;
  }
  // Qt warns on every start where XDG_RUNTIME_DIR is unset (a container, a
  // CI shell); give it the private folder it would fall back to.
  if (!std::getenv("XDG_RUNTIME_DIR")) {
    std::string runtime = "/tmp/runtime-" + std::to_string(getuid());
    if (mkdir(runtime.c_str(), 0700) == 0 || errno == EEXIST)
      setenv("XDG_RUNTIME_DIR", runtime.c_str(), 0);
  }
  return true;
}

std::optional<StudioLaunch> parseStudioCommandLine(const QApplication &app) {
  QCommandLineParser cl;
  cl.addPositionalArgument("file", "the BRDF (.brdf or .bir) to open");
  QCommandLineOption mesh("mesh", "sphere (default), torus or an OBJ file", "MESH", "sphere");
  QCommandLineOption param("param", "set a parameter, as brdf-render (repeatable)", "NAME=VALUE");
  QCommandLineOption level("O", "optimisation level of the viewport and the code view (default 2)", "LEVEL", "2");
  QCommandLineOption compare("compare", "a BRDF to compare with, in its own view on the same mesh and light (repeatable)", "FILE");
  QCommandLineOption tab("tab", "the panel to show: parameters, code, plots or view", "TAB");
  QCommandLineOption screenshot("screenshot", "render the whole window once to a PNG and exit", "OUT.png");
  QCommandLineOption size("size", "the window's size for --screenshot (default 1600x900)", "WxH");
  QCommandLineOption warning("W", "a warning option, as every tool's: -Wno-NAME, -Werror, -Werror=NAME", "NAME");
  cl.addOptions({mesh, param, level, compare, tab, screenshot, size, warning});
  auto error = [](const QString &message) {
    std::fprintf(stderr, "brdf-studio: error: %s\n", qPrintable(message));
    return std::nullopt;
  };
  if (!cl.parse(app.arguments()))
    return error(cl.errorText() + " (see --help)");
  if (cl.positionalArguments().size() > 1)
    return error("more than one input file");
  StudioLaunch launch;
  StudioOptions &options = launch.options;
  options.file = cl.positionalArguments().value(0);
  options.mesh = cl.value(mesh);
  options.params = cl.values(param);
  options.level = "-O" + cl.value(level);
  options.compare = cl.values(compare);
  options.tab = cl.value(tab);
  brdf::WarningPolicy policy;
  for (const QString &w : cl.values(warning))
    options.warnings.push_back(w.toStdString());
  if (brdf::Status known = policy.applyAll(options.warnings); !known)
    return error(QString::fromStdString(known.error()));
  if (!QStringList{"-O0", "-O1", "-O2", "-O3"}.contains(options.level))
    return error("unknown optimisation level '" + options.level + "'; use -O0 to -O3");
  launch.screenshot = cl.value(screenshot);
  if (cl.isSet(size)) {
    QStringList wh = cl.value(size).split('x');
    bool okW = false, okH = false;
    int w = wh.value(0).toInt(&okW), h = wh.size() == 2 ? wh[1].toInt(&okH) : 0;
    if (!okW || !okH || w < 320 || h < 240 || w > 8192 || h > 8192)
      return error("--size is WxH, from 320x240 to 8192x8192");
    launch.size = QSize(w, h);
  }
  return launch;
}

int takeScreenshotWhenReady(QApplication &app, StudioWindow &window, const QString &path) {
  int status = 1;
  QTimer poll;
  int waited = 0;
  QObject::connect(&poll, &QTimer::timeout, [&] {
    waited += 50;
    bool drawn = true;
    for (Viewport *view : window.allViewports())
      drawn &= view->isHidden() || view->framesDrawn() > 0;
    if ((!drawn || window.plotsPending() || window.checkRunning()) && waited < 60000)
      return;
    poll.stop();
    window.viewport()->update();
    QApplication::processEvents();
    if (Status saved = saveImageAtomically(window.grab().toImage(), path); !saved)
      std::fprintf(stderr, "brdf-studio: error: %s\n", saved.error().c_str());
    else if (!window.viewport()->glError().isEmpty())
      std::fprintf(stderr, "brdf-studio: error: %s\n", qPrintable(window.viewport()->glError()));
    else if (window.buildFailed())
      std::fprintf(stderr, "brdf-studio: error: the BRDF does not compile (the screenshot shows its diagnostics)\n");
    else
      status = waited < 60000 ? 0 : 1;
    app.quit();
  });
  poll.start(50);
  app.exec();
  return status;
}

} // namespace brdf::studio
