// brdf-render's scene options (--size, --light, --camera, --rotation, ...)
// as a command line spells them: in the library so that the tool, and
// brdf-studio's "copy the brdf-render command", agree on one syntax.
#pragma once
#include "brdf/Expected.h"
#include "brdf/CommandLine.h"
#include "brdf/Render.h"
#include <string>
#include <vector>

namespace brdf {

// The options renderSettingsFromCommandLine reads, to add to a tool's own.
std::vector<OptionSpec> renderOptionSpecs();

// Fills the scene settings from --size, --light, --light-intensity,
// --camera, --exposure, --gamma, --rotation and --background, or fails
// with the error.
Status renderSettingsFromCommandLine(const CommandLine &cl, RenderSettings &settings);

// "sphere", "torus" or the path of an OBJ file. Fails with the error.
Status meshNamed(const std::string &name, Mesh &mesh);

} // namespace brdf
