// Which warnings a compilation reports, and which it turns into errors:
// clang's -Wno-NAME, -Werror and -Werror=NAME over the names of
// Warnings.def, and a file's own `@allow NAME` (language.md v1.2).
#pragma once
#include "brdf/Expected.h"
#include <bitset>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace brdf {

enum class Warning : unsigned char {
#define BRDF_WARNING(Id, name, summary) Id,
#include "brdf/Warnings.def"
};

struct WarningInfo {
  Warning id;
  const char *name;    // "shadow-builtin"
  const char *summary; // one line, for --help and docs/language.md
};

// Every warning, in Warnings.def order.
const std::vector<WarningInfo> &allWarnings();
const char *warningName(Warning w);
std::optional<Warning> findWarning(std::string_view name);

class WarningPolicy {
public:
  // One option without its leading "-W": "no-shadow-builtin", "error",
  // "error=direction-power", "no-error=NAME", "NAME", or "everything"/
  // "no-everything"... as clang spells them. Fails on an unknown name,
  // with a suggestion.
  Status apply(std::string_view option);
  // Applies each, in order: a later option wins over an earlier one.
  Status applyAll(const std::vector<std::string> &options);

  void disable(Warning w) { disabled_.set(index(w)); }
  bool enabled(Warning w) const { return !disabled_.test(index(w)); }
  bool isError(Warning w) const {
    return !noError_.test(index(w)) && (allErrors_ || errors_.test(index(w)));
  }

private:
  static constexpr size_t kCount = 64;
  static size_t index(Warning w) { return size_t(w); }
  std::bitset<kCount> disabled_, errors_, noError_;
  bool allErrors_ = false;
};

// The -W options every tool takes, for its --help.
const char *warningOptionHelp();

} // namespace brdf
