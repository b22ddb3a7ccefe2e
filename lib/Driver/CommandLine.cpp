#include "brdf/CommandLine.h"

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

std::string CommandLine::parse(int argc, char **argv) {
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
      return "unknown option '" + arg + "' (see --help)";
    if (match->takesValue && !hasValue) {
      if (i + 1 >= argc)
        return "option '" + arg + "' needs a value";
      value = argv[++i];
    }
    auto &slot = values_[match->name];
    if (!match->repeatable && !slot.empty() && match->takesValue && slot.back() != value)
      return "option '" + match->name + "' is given twice";
    slot.push_back(value);
  }
  return "";
}

} // namespace brdf
