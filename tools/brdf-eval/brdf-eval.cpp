// brdf-eval: the reference interpreter on the command line. Reads lines of
// six numbers (wi, wo in the local frame) and prints "r g b" for each, with
// 17 significant digits. See docs/tools/brdf-eval.md.
#include "brdf/Interpreter.h"
#include "brdf/ModuleLoader.h"
#include "brdf/NumberFormat.h"
#include "brdf/OutputFile.h"
#include "brdf/ToolSupport.h"
#include <charconv>
#include <iostream>
#include <sstream>

using namespace brdf;

static const char *kUsage =
    "usage: brdf-eval [-O...|-passes=LIST] [--param NAME=VALUE]... [--dirs FILE] INPUT\n"
    "\n"
    "Evaluates a BRDF (.brdf or .bir) in double precision. Each input line holds six\n"
    "numbers, wi.x wi.y wi.z wo.x wo.y wo.z, in the local frame (N = +z, T = +x,\n"
    "B = +y); blank lines and lines starting with '#' are skipped. Prints one line\n"
    "'r g b' per input line, each with 17 significant digits.\n"
    "\n"
    "options:\n"
    "  --dirs FILE           read the directions from FILE (default: standard input)\n"
    "  --param NAME=VALUE    set a parameter (a colour: NAME=r,g,b); repeatable\n";

static bool parseLine(std::string_view line, double out[6], std::string &why) {
  unsigned count = 0;
  size_t i = 0;
  while (true) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r' || line[i] == ','))
      ++i;
    if (i >= line.size())
      break;
    if (count == 6) {
      why = "more than six numbers";
      return false;
    }
    size_t start = i;
    if (line[i] == '+')
      ++i; // from_chars does not take a leading '+'
    auto result = std::from_chars(line.data() + i, line.data() + line.size(), out[count]);
    if (result.ec != std::errc() ||
        (result.ptr != line.data() + line.size() && *result.ptr != ' ' && *result.ptr != '\t' &&
         *result.ptr != '\r' && *result.ptr != ',')) {
      size_t end = line.find_first_of(" \t,", start);
      why = "'" + std::string(line.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start)) +
            "' is not a number";
      return false;
    }
    i = size_t(result.ptr - line.data());
    ++count;
  }
  if (count != 6) {
    why = "expected six numbers (wi.x wi.y wi.z wo.x wo.y wo.z), found " + std::to_string(count);
    return false;
  }
  return true;
}

static int toolMain(int argc, char **argv) {
  std::vector<OptionSpec> specs = pipelineOptionSpecs();
  specs.push_back({"--dirs", true});
  specs.push_back({"--param", true, true});
  addInfoOptionSpecs(specs);
  CommandLine cl(specs);
  if (std::string error = cl.parse(argc, argv); !error.empty())
    return fail("brdf-eval", error);
  if (handleInfoOptions(cl, "brdf-eval", std::string(kUsage) + pipelineOptionHelp()))
    return 0;
  if (cl.positional().size() != 1)
    return fail("brdf-eval", cl.positional().empty() ? "no input file (see --help)" : "more than one input file");
  std::string input = cl.positional()[0];
  auto dirsPath = cl.value("--dirs");
  if (input == "-" && (!dirsPath || *dirsPath == "-"))
    return fail("brdf-eval", "standard input cannot hold both the BRDF and the directions: give --dirs FILE");

  LoadedModule m = loadModule(input, std::cerr);
  if (!m.function)
    return 1;
  if (std::string error = runPipelineFromCommandLine(cl, *m.function); !error.empty())
    return fail("brdf-eval", error);
  std::vector<Vec3d> params = defaultParamValues(*m.function);
  if (std::string error = applyParamOverrides(*m.function, cl.values("--param"), params); !error.empty())
    return fail("brdf-eval", error);

  std::string dirs, error;
  if (!readWholeFile(dirsPath.value_or("-"), dirs, error))
    return fail("brdf-eval", error);
  std::string dirsName = dirsPath.value_or("<stdin>");
  Interpreter<double> interpreter(*m.function);
  std::string out;
  std::istringstream lines(dirs);
  std::string line;
  for (unsigned number = 1; std::getline(lines, line); ++number) {
    size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#')
      continue;
    double v[6];
    std::string why;
    if (!parseLine(line, v, why))
      return fail("brdf-eval", dirsName + ":" + std::to_string(number) + ": " + why);
    Vec3d rgb = interpreter.evaluate({v[0], v[1], v[2]}, {v[3], v[4], v[5]}, params);
    out += formatFull(rgb[0]) + " " + formatFull(rgb[1]) + " " + formatFull(rgb[2]) + "\n";
  }
  if (std::string e = writeFileAtomically("-", out); !e.empty())
    return fail("brdf-eval", e);
  return 0;
}

int main(int argc, char **argv) { return runTool("brdf-eval", argc, argv, toolMain); }
