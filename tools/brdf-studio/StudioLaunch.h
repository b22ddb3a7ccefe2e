// What brdf-studio's command line asks for, and the steps of its start that
// come before and after the window: kept out of main() so that it stays a
// list of steps, as every tool's main is.
#pragma once
#include "StudioWindow.h"
#include <QApplication>
#include <QSize>
#include <QString>
#include <optional>

namespace brdf::studio {

struct StudioLaunch {
  StudioOptions options;
  QString screenshot; // --screenshot=OUT.png: draw once, write, exit
  QSize size;         // --size; invalid when not given
};

// --help and --version, answered before Qt starts (Qt needs a display even
// to print help). Returns true when main should exit with `status`.
bool answerInfoOptions(int argc, char **argv, int &status);

// Checks there is a display and gives Qt the XDG_RUNTIME_DIR it warns
// about when unset; false (after printing why) when no window can open.
bool prepareDisplayEnvironment();

// Parses the application's arguments; nullopt after printing the error.
std::optional<StudioLaunch> parseStudioCommandLine(const QApplication &app);

// Waits for the viewports' first frames, the plots and the check, grabs the
// whole window into `path` and returns the exit status.
int takeScreenshotWhenReady(QApplication &app, StudioWindow &window, const QString &path);

} // namespace brdf::studio
