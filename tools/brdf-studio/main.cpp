// brdf-studio: the seed paper's interactive renderer. Edit a formula and
// see it live on a mesh you turn, under a light you move, with a control
// for every parameter. See docs/studio.md.
#include "StudioLaunch.h"
#include "Viewport.h"
#include "brdf/BrdfExplorerImport.h"
#include "brdf/Version.h"
#include <cstdio>

using namespace brdf::studio;

int main(int argc, char **argv) {
  int status;
  if (answerInfoOptions(argc, argv, status))
    return status;
  if (!prepareDisplayEnvironment())
    return 1;
  brdf::enableBrdfExplorerImport(); // opens BRDF Explorer files too (docs/tools/brdf-import.md)
  useStudioSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setApplicationName("brdf-studio");
  QApplication::setOrganizationName("brdfc"); // QSettings: ~/.config/brdfc/brdf-studio.conf
  QApplication::setApplicationVersion(brdf::kVersion);
  std::optional<StudioLaunch> launch = parseStudioCommandLine(app);
  if (!launch)
    return 1;
  launch->options.rememberLayout = launch->screenshot.isEmpty();
  StudioWindow window(launch->options);
  for (const QString &error : window.startupErrors())
    std::fprintf(stderr, "brdf-studio: error: %s\n", qPrintable(error));
  if (!launch->screenshot.isEmpty() && !window.startupErrors().isEmpty())
    return 1;
  if (launch->size.isValid())
    window.resize(launch->size);
  window.show();
  return launch->screenshot.isEmpty() ? app.exec() : takeScreenshotWhenReady(app, window, launch->screenshot);
}
