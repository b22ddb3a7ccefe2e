// brdf-studio: the seed paper's interactive renderer. Edit a formula and
// see it live on a mesh you turn, under a light you move, with a control
// for every parameter. See docs/studio.md.
#include "StudioWindow.h"
#include "Viewport.h"
#include "brdf/BrdfExplorerImport.h"
#include "brdf/Version.h"
#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>
#include <QTimer>
#include <cstdio>
#include <cerrno>
#include <cstdlib>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <string_view>

using brdf::studio::StudioOptions;
using brdf::studio::StudioWindow;

static const char *kUsage =
    "usage: brdf-studio [FILE.brdf] [--mesh=sphere|torus|PATH.obj] [--param NAME=VALUE]... [-O0..3]\n"
    "                   [--compare=OTHER.brdf] [--tab=parameters|code|plots|view]\n"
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
    "  --compare=FILE        a second BRDF beside the first, on the same mesh and light\n"
    "  --tab=TAB             the panel to show first\n"
    "  --screenshot=OUT.png  draw the whole window once, write it, and exit (needs a display:\n"
    "                        run under xvfb-run on a machine without one)\n"
    "  --size=WxH            the window's size (default 1400x820)\n"
    "  --help, --version\n";

int main(int argc, char **argv) {
  // Before Qt, which needs a display even to print help.
  for (int i = 1; i < argc; ++i) {
    std::string_view a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (a == "--version") {
      std::printf("brdf-studio %s\n", brdf::kVersion);
      return 0;
    }
  }
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY") && !std::getenv("QT_QPA_PLATFORM")) {
    std::fputs("brdf-studio: error: no display to open a window on (DISPLAY is not set); on a machine "
               "without one, run it under xvfb-run\n",
               stderr);
    return 1;
  }
  // Qt warns on every start where XDG_RUNTIME_DIR is unset (a container, a
  // CI shell); give it the private folder it would fall back to.
  if (!std::getenv("XDG_RUNTIME_DIR")) {
    std::string runtime = "/tmp/runtime-" + std::to_string(getuid());
    if (mkdir(runtime.c_str(), 0700) == 0 || errno == EEXIST)
      setenv("XDG_RUNTIME_DIR", runtime.c_str(), 0);
  }
  brdf::enableBrdfExplorerImport(); // opens BRDF Explorer files too (docs/tools/brdf-import.md)
  brdf::studio::useStudioSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setApplicationName("brdf-studio");
  QApplication::setApplicationVersion(brdf::kVersion);

  QCommandLineParser cl;
  cl.addPositionalArgument("file", "the BRDF (.brdf or .bir) to open");
  QCommandLineOption mesh("mesh", "sphere (default), torus or an OBJ file", "MESH", "sphere");
  QCommandLineOption param("param", "set a parameter, as brdf-render (repeatable)", "NAME=VALUE");
  QCommandLineOption level("O", "optimisation level of the viewport and the code view (default 2)", "LEVEL", "2");
  QCommandLineOption compare("compare", "a second BRDF, side by side on the same mesh and light", "FILE");
  QCommandLineOption tab("tab", "the panel to show: parameters, code, plots or view", "TAB");
  QCommandLineOption screenshot("screenshot", "render the whole window once to a PNG and exit", "OUT.png");
  QCommandLineOption size("size", "the window's size for --screenshot (default 1400x820)", "WxH");
  cl.addOptions({mesh, param, level, compare, tab, screenshot, size});
  if (!cl.parse(QApplication::arguments())) {
    std::fprintf(stderr, "brdf-studio: error: %s (see --help)\n", qPrintable(cl.errorText()));
    return 1;
  }
  if (cl.positionalArguments().size() > 1) {
    std::fprintf(stderr, "brdf-studio: error: more than one input file\n");
    return 1;
  }
  StudioOptions options;
  options.file = cl.positionalArguments().value(0);
  options.mesh = cl.value(mesh);
  options.params = cl.values(param);
  options.level = "-O" + cl.value(level);
  options.compare = cl.value(compare);
  options.tab = cl.value(tab);
  if (!QStringList{"-O0", "-O1", "-O2", "-O3"}.contains(options.level)) {
    std::fprintf(stderr, "brdf-studio: error: unknown optimisation level '%s'; use -O0 to -O3\n",
                 qPrintable(options.level));
    return 1;
  }
  StudioWindow window(options);
  for (const QString &error : window.startupErrors())
    std::fprintf(stderr, "brdf-studio: error: %s\n", qPrintable(error));
  if (cl.isSet(screenshot) && !window.startupErrors().isEmpty())
    return 1;
  if (cl.isSet(size)) {
    QStringList wh = cl.value(size).split('x');
    bool okW = false, okH = false;
    int w = wh.value(0).toInt(&okW), h = wh.size() == 2 ? wh[1].toInt(&okH) : 0;
    if (!okW || !okH || w < 320 || h < 240 || w > 8192 || h > 8192) {
      std::fprintf(stderr, "brdf-studio: error: --size is WxH, from 320x240 to 8192x8192\n");
      return 1;
    }
    window.resize(w, h);
  }
  window.show();
  if (!cl.isSet(screenshot))
    return app.exec();

  // Wait for the viewports' first frames, the plots and the check, then
  // grab the whole window.
  const QString out = cl.value(screenshot);
  int status = 1;
  QTimer poll;
  int waited = 0;
  QObject::connect(&poll, &QTimer::timeout, [&] {
    waited += 50;
    bool drawn = window.viewport()->framesDrawn() > 0 &&
                 (!window.compareViewport() || window.compareViewport()->framesDrawn() > 0);
    if ((!drawn || window.plotsPending() || window.checkRunning()) && waited < 60000)
      return;
    poll.stop();
    window.viewport()->update();
    QApplication::processEvents();
    if (!window.grab().save(out))
      std::fprintf(stderr, "brdf-studio: error: cannot write %s\n", qPrintable(out));
    else if (!window.viewport()->glError().isEmpty())
      std::fprintf(stderr, "brdf-studio: error: %s\n", qPrintable(window.viewport()->glError()));
    else
      status = waited < 60000 ? 0 : 1;
    app.quit();
  });
  poll.start(50);
  app.exec();
  return status;
}
