// brdf-eval: the reference interpreter on the command line. Reads lines of
// six numbers (wi, wo in the local frame; unit vectors) or, with --angles,
// four angles, and prints "r g b" for each, with 17 significant digits. See
// docs/tools/brdf-eval.md.
#include "brdf/Interpreter.h"
#include "brdf/BrdfExplorerImport.h"
#include "brdf/ModuleLoader.h"
#include "brdf/NumberFormat.h"
#include "brdf/OutputFile.h"
#include "brdf/StressSet.h"
#include "brdf/ToolSupport.h"
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

using namespace brdf;

static const char *kUsage =
    "usage: brdf-eval [-O...|-passes=LIST] [--param NAME=VALUE]... [--dirs FILE] [--normalize|--angles] INPUT\n"
    "\n"
    "Evaluates a BRDF (.brdf or .bir) in double precision. Each input line holds six\n"
    "numbers, wi.x wi.y wi.z wo.x wo.y wo.z, two unit vectors in the local frame\n"
    "(N = +z, T = +x, B = +y); blank lines and lines starting with '#' are skipped.\n"
    "Prints one line 'r g b' per input line, each with 17 significant digits.\n"
    "\n"
    "options:\n"
    "  --dirs FILE           read the directions from FILE (default: standard input)\n"
    "  --normalize           normalise the vectors (default: a vector whose length is\n"
    "                        not 1 within 1e-6 is an error)\n"
    "  --angles              read four angles in degrees per line instead,\n"
    "                        theta_i phi_i theta_o phi_o: theta from N, phi from T toward B\n"
    "  --param NAME=VALUE    set a parameter (a colour: NAME=r,g,b); repeatable\n";

// How far from 1 a direction's length may be: a unit vector typed with
// 16 digits or computed in double is within 1e-15; 0.866 for cos 30 is not.
constexpr double kUnitTolerance = 1e-6;

// The numbers of one line, separated by blanks or commas: exactly `want`,
// `what` naming them in the messages.
static bool parseLine(std::string_view line, unsigned want, const char *what, double *out, std::string &why) {
  static const char *const kCountWords[] = {"zero", "one", "two", "three", "four", "five", "six"};
  unsigned count = 0;
  size_t i = 0;
  while (true) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r' || line[i] == ','))
      ++i;
    if (i >= line.size())
      break;
    if (count == want) {
      why = std::string("more than ") + kCountWords[want] + " numbers";
      return false;
    }
    size_t start = i;
    if (line[i] == '+')
      ++i; // from_chars does not take a leading '+'
    auto result = std::from_chars(line.data() + i, line.data() + line.size(), out[count]);
    if (result.ec != std::errc() || !std::isfinite(out[count]) ||
        (result.ptr != line.data() + line.size() && *result.ptr != ' ' && *result.ptr != '\t' &&
         *result.ptr != '\r' && *result.ptr != ',')) {
      size_t end = line.find_first_of(" \t,", start);
      why = "'" + std::string(line.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start)) +
            "' is not a " + (result.ec == std::errc() ? "finite number" : "number");
      return false;
    }
    i = size_t(result.ptr - line.data());
    ++count;
  }
  if (count != want) {
    why = std::string("expected ") + kCountWords[want] + " numbers (" + what + "), found " + std::to_string(count);
    return false;
  }
  return true;
}

static std::string nineDigits(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", x);
  return buffer;
}

// A direction as the line gives it: unit length within kUnitTolerance, or
// normalised under --normalize.
static bool checkDirection(const char *name, Vec3d &v, bool normalizeIt, std::string &why) {
  double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (std::fabs(length - 1) <= kUnitTolerance)
    return true;
  std::string shown = std::string(name) + " = (" + formatShortest(v[0]) + ", " + formatShortest(v[1]) + ", " +
                      formatShortest(v[2]) + ")";
  if (!normalizeIt) {
    why = shown + " is not a unit vector (length " + nineDigits(length) +
          "); give unit vectors, or use --normalize or --angles";
    return false;
  }
  if (!(length > 0) || !std::isfinite(length)) {
    why = shown + " has no direction to normalise";
    return false;
  }
  for (double &x : v)
    x /= length;
  return true;
}

static int toolMain(int argc, char **argv) {
  enableBrdfExplorerImport(); // reads BRDF Explorer files too (docs/tools/brdf-import.md)
  std::vector<OptionSpec> specs = pipelineOptionSpecs();
  specs.push_back({"--dirs", true});
  specs.push_back({"--normalize", false});
  specs.push_back({"--angles", false});
  specs.push_back({"--param", true, true});
  addInfoOptionSpecs(specs);
  CommandLine cl(specs);
  if (std::string error = cl.parse(argc, argv); !error.empty())
    return fail("brdf-eval", error);
  if (handleInfoOptions(cl, "brdf-eval", std::string(kUsage) + pipelineOptionHelp()))
    return 0;
  if (cl.positional().size() != 1)
    return fail("brdf-eval", cl.positional().empty() ? "no input file (see --help)" : "more than one input file");
  if (cl.has("--angles") && cl.has("--normalize"))
    return fail("brdf-eval", "--angles gives unit vectors already: use --angles or --normalize, not both");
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
  bool angles = cl.has("--angles"), normalizeThem = cl.has("--normalize");
  std::string out;
  std::istringstream lines(dirs);
  std::string line;
  for (unsigned number = 1; std::getline(lines, line); ++number) {
    size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#')
      continue;
    double v[6] = {};
    std::string why;
    Vec3d wi, wo;
    bool ok;
    if (angles) {
      ok = parseLine(line, 4, "theta_i phi_i theta_o phi_o, in degrees", v, why);
      wi = directionAt(v[0], v[1]);
      wo = directionAt(v[2], v[3]);
    } else {
      ok = parseLine(line, 6, "wi.x wi.y wi.z wo.x wo.y wo.z", v, why);
      wi = {v[0], v[1], v[2]};
      wo = {v[3], v[4], v[5]};
      ok = ok && checkDirection("wi", wi, normalizeThem, why) && checkDirection("wo", wo, normalizeThem, why);
    }
    if (!ok)
      return fail("brdf-eval", dirsName + ":" + std::to_string(number) + ": " + why);
    Vec3d rgb = interpreter.evaluate(wi, wo, params);
    out += formatFull(rgb[0]) + " " + formatFull(rgb[1]) + " " + formatFull(rgb[2]) + "\n";
  }
  if (std::string e = writeFileAtomically("-", out); !e.empty())
    return fail("brdf-eval", e);
  return 0;
}

int main(int argc, char **argv) { return runTool("brdf-eval", argc, argv, toolMain); }
