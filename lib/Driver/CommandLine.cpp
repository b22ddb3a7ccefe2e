#include "brdf/CommandLine.h"
#include <charconv>
#include <cmath>

namespace brdf {

std::optional<std::string> CommandLine::value(const std::string &name) const {
  auto it = values_.find(name);
  if (it == values_.end() || it->second.empty())
    return std::nullopt;
  return it->second.back();
}

std::vector<std::string> CommandLine::values(const std::string &name) const {
  auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

Status CommandLine::parse(int argc, char **argv) {
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "-" || arg.empty() || arg[0] != '-') {
      positional_.push_back(arg);
      continue;
    }
    const OptionSpec *match = nullptr;
    std::string value;
    bool hasValue = false;
    for (const OptionSpec &spec : specs_) {
      if (spec.glued && arg.rfind(spec.name, 0) == 0) {
        match = &spec;
        value = arg.substr(spec.name.size());
        hasValue = true;
        break;
      }
      if (arg == spec.name) {
        match = &spec;
        break;
      }
      if (spec.takesValue && arg.rfind(spec.name + "=", 0) == 0) {
        match = &spec;
        value = arg.substr(spec.name.size() + 1);
        hasValue = true;
        break;
      }
    }
    if (!match)
      return failure("unknown option '" + arg + "' (see --help)");
    if (match->takesValue && !hasValue) {
      if (i + 1 >= argc)
        return failure("option '" + arg + "' needs a value");
      value = argv[++i];
    }
    auto &slot = values_[match->name];
    if (!match->repeatable && !slot.empty() && match->takesValue && slot.back() != value)
      return failure("option '" + match->name + "' is given twice");
    slot.push_back(value);
  }
  return {};
}

bool parseNumber(std::string_view text, double &out) {
  if (!text.empty() && text[0] == '+')
    text.remove_prefix(1); // from_chars does not take a leading '+'
  auto r = std::from_chars(text.data(), text.data() + text.size(), out);
  return r.ec == std::errc() && r.ptr == text.data() + text.size() && std::isfinite(out);
}

bool parseWholeNumber(std::string_view text, unsigned min, unsigned max, unsigned &out) {
  unsigned n = 0;
  auto r = std::from_chars(text.data(), text.data() + text.size(), n);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || n < min || n > max)
    return false;
  out = n;
  return true;
}

bool parseNumberList(std::string_view text, std::vector<double> &out) {
  out.clear();
  while (true) {
    size_t comma = text.find(',');
    double v;
    if (!parseNumber(text.substr(0, comma), v))
      return false;
    out.push_back(v);
    if (comma == std::string_view::npos)
      return true;
    text.remove_prefix(comma + 1);
  }
}

} // namespace brdf
