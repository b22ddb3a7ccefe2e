// What every tool's main shares: the version line, the pass pipeline
// options (-O, -passes, --print-after-all, --verify-each), --param parsing.
#pragma once
#include "brdf/Expected.h"
#include "brdf/CommandLine.h"
#include "brdf/Function.h"
#include "brdf/Interpreter.h"
#include "brdf/Pass.h"
#include "brdf/Pipeline.h"
#include "brdf/Version.h"
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace brdf {

// The option specs of the pipeline options, to add to a tool's own.
std::vector<OptionSpec> pipelineOptionSpecs();
// Text for --help describing them.
const char *pipelineOptionHelp();

// -O's level, when given; fails with the error.
Status optimizationLevelFromCommandLine(const CommandLine &cl, std::optional<unsigned> &level);

// Reads the pipeline options of a command line into `pipeline`. Returns
// Fails with an error.
Status pipelineFromCommandLine(const CommandLine &cl, Pipeline &pipeline);

// The pass options the pipeline options give (--remarks aside). Returns ""
// or an error.
Status passOptionsFromCommandLine(const CommandLine &cl, PassOptions &options);

// The program as written with the changes of meaning the command line
// asks for explicitly: --bind, and --fresnel=exact|sg (fresnel-inline with
// that choice). What brdf-check compares the compiled program with.
Status applyChosenMeaning(const CommandLine &cl, Function &f);

// "a,b,c" as the names a, b, c; an empty name is an error naming `option`.
Expected<std::vector<std::string>> parameterNameList(const std::string &option, const std::string &text);

// Applies --bind, then runs the pipeline the command line asks for on `f`;
// `defaultLevel` when it names neither -O nor -passes (the tools that show
// a picture default to -O2, as brdf-studio does). `gradientByDefault`
// differentiates with respect to every parameter when the command line does
// not name --gradient (brdf-emit --emit=gradient). Fails with an error.
Status runPipelineFromCommandLine(const CommandLine &cl, Function &f,
                                  std::optional<unsigned> defaultLevel = std::nullopt, bool gradientByDefault = false);

// Applies "NAME=VALUE" and "NAME=r,g,b" to `values`; fails with an error.
Status applyParamOverrides(const Function &f, const std::vector<std::string> &assignments,
                                std::vector<Vec3d> &values);

// --help, -h, --version and the warning options (-Wno-NAME, -Werror, ...),
// which every tool accepts.
void addInfoOptionSpecs(std::vector<OptionSpec> &specs);
// Makes the -W options of `cl` the tool's warning policy (toolWarningPolicy);
// fails on an unknown warning name.
Status applyWarningOptions(const CommandLine &cl);
// Prints the help or the version line when the command line asks for one:
// returns true when the tool should then exit 0.
bool handleInfoOptions(const CommandLine &cl, const char *tool, const std::string &help);

// The start of every tool's main: parses argv against `specs` (the info
// options added) and answers --help and --version. Returns nullopt when
// the tool should exit with `status`: 0 after the help, 1 after an error
// it printed.
std::optional<CommandLine> parseToolCommandLine(const char *tool, int argc, char **argv, std::vector<OptionSpec> specs,
                                                const std::string &help, int &status);

// The one INPUT of a tool that takes exactly one; fails with the error.
Status singleInput(const CommandLine &cl, std::string &input);

// A progress bar on stderr, "TOOL: [=====     ] 40% STAGE", redrawn in place.
std::function<void(double, const char *)> progressBar(const char *tool);

// Prints "TOOL: error: MESSAGE" to stderr and returns 1, for `return fail(...)`.
int fail(const char *tool, const std::string &message);

// Runs a tool's body and turns any exception that escapes it (out of
// memory, a library defect) into "TOOL: error: ..." and exit status 1, so
// that no input makes a tool abort. Every tool's main is
// `return runTool("brdf-x", argc, argv, toolMain);`.
int runTool(const char *tool, int argc, char **argv, int (*body)(int, char **));

// Fails for `-o OUTPUT` that names the input file itself (the
// run would destroy what it reads).
Status refuseOutputOverInput(const std::string &output, const std::string &input);

} // namespace brdf
