#include "brdf/DirectionList.h"
#include "brdf/NumberFormat.h"
#include "brdf/StressSet.h"
#include "brdf/TextLines.h"
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>

namespace brdf {

namespace {

// How far from 1 a direction's length may be: a unit vector typed with
// 16 digits or computed in double is within 1e-15; 0.866 for cos 30 is not.
constexpr double kUnitTolerance = 1e-6;

// The numbers of one line, separated by blanks or commas: exactly `want`,
// `what` naming them in the messages.
bool parseLine(std::string_view line, unsigned want, const char *what, double *out, std::string &why) {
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

std::string nineDigits(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", x);
  return buffer;
}

// A direction as the line gives it: unit length within kUnitTolerance, or
// normalised under --normalize.
bool checkDirection(const char *name, Vec3d &v, bool normalizeIt, std::string &why) {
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

} // namespace

Status parseDirectionList(std::string_view text, std::string_view name, const DirectionListOptions &options,
                          std::vector<DirectionPair> &out) {
  std::string error;
  forEachContentLine(text, [&](unsigned number, std::string_view line) {
    double v[6] = {};
    std::string why;
    DirectionPair pair;
    bool ok;
    if (options.outgoingOnly && options.angles) {
      ok = parseLine(line, 2, "theta_o phi_o, in degrees", v, why);
      pair.wo = directionAt(v[0], v[1]);
    } else if (options.outgoingOnly) {
      ok = parseLine(line, 3, "wo.x wo.y wo.z", v, why);
      pair.wo = {v[0], v[1], v[2]};
      ok = ok && checkDirection("wo", pair.wo, options.normalize, why);
    } else if (options.angles) {
      ok = parseLine(line, 4, "theta_i phi_i theta_o phi_o, in degrees", v, why);
      pair.wi = directionAt(v[0], v[1]);
      pair.wo = directionAt(v[2], v[3]);
    } else {
      ok = parseLine(line, 6, "wi.x wi.y wi.z wo.x wo.y wo.z", v, why);
      pair.wi = {v[0], v[1], v[2]};
      pair.wo = {v[3], v[4], v[5]};
      ok = ok && checkDirection("wi", pair.wi, options.normalize, why) &&
           checkDirection("wo", pair.wo, options.normalize, why);
    }
    if (!ok)
      error = fmt::format("{}:{}: {}", name, number, why);
    else
      out.push_back(pair);
    return ok;
  });
  if (!error.empty())
    return failure(error);
  return {};
}

} // namespace brdf
