#include "brdf/WarningPolicy.h"
#include "brdf/Spelling.h"

namespace brdf {

const std::vector<WarningInfo> &allWarnings() {
  static const std::vector<WarningInfo> table = {
#define BRDF_WARNING(Id, name, summary) {Warning::Id, name, summary},
#include "brdf/Warnings.def"
  };
  return table;
}

const char *warningName(Warning w) { return allWarnings()[size_t(w)].name; }

std::optional<Warning> findWarning(std::string_view name) {
  for (const WarningInfo &info : allWarnings())
    if (name == info.name)
      return info.id;
  return std::nullopt;
}

static Failure unknownWarning(std::string_view option, std::string_view name) {
  std::vector<std::string> names;
  for (const WarningInfo &info : allWarnings())
    names.push_back(info.name);
  std::string message = "unknown warning option '-W" + std::string(option) + "'";
  if (std::string near = closestMatch(name, names); !near.empty())
    message += "; did you mean '-W" + std::string(option.substr(0, option.size() - name.size())) + near + "'?";
  else
    message += " (the warnings: 'brdf-opt --help' lists them)";
  return failure(message);
}

Status WarningPolicy::apply(std::string_view option) {
  auto each = [&](std::string_view name, auto &&action) -> Status {
    if (name == "everything") {
      for (const WarningInfo &info : allWarnings())
        action(info.id);
      return {};
    }
    std::optional<Warning> w = findWarning(name);
    if (!w)
      return unknownWarning(option, name);
    action(*w);
    return {};
  };
  if (option == "error") {
    allErrors_ = true;
    return {};
  }
  if (option == "no-error") {
    allErrors_ = false;
    return {};
  }
  if (option.rfind("error=", 0) == 0)
    return each(option.substr(6), [&](Warning w) {
      errors_.set(index(w));
      noError_.reset(index(w));
      disabled_.reset(index(w));
    });
  if (option.rfind("no-error=", 0) == 0)
    return each(option.substr(9), [&](Warning w) {
      errors_.reset(index(w));
      noError_.set(index(w));
    });
  if (option.rfind("no-", 0) == 0)
    return each(option.substr(3), [&](Warning w) { disabled_.set(index(w)); });
  return each(option, [&](Warning w) { disabled_.reset(index(w)); });
}

Status WarningPolicy::applyAll(const std::vector<std::string> &options) {
  for (const std::string &option : options)
    if (Status s = apply(option); !s)
      return s;
  return {};
}

const char *warningOptionHelp() {
  static const std::string help = [] {
    std::string text = "Warnings (each shown with its name, as '[-Wshadow-builtin]'):\n"
                       "  -Wno-NAME         do not report warning NAME (-Wno-everything: none)\n"
                       "  -WNAME            report it again after a -Wno-NAME\n"
                       "  -Werror           make every warning an error (exit status 1)\n"
                       "  -Werror=NAME      make warning NAME an error; -Wno-error=NAME undoes it\n"
                       "  A file silences one for itself with '@allow NAME' before its first statement.\n"
                       "  The names:\n";
    for (const WarningInfo &info : allWarnings()) {
      std::string name = info.name;
      text += "    " + name + std::string(name.size() < 20 ? 20 - name.size() : 1, ' ') + info.summary + "\n";
    }
    return text;
  }();
  return help.c_str();
}

} // namespace brdf
