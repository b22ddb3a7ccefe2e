// The small option parser the tools share: -o FILE, -O2, --flag,
// --key=value or --key value, repeated options, and one input.
#pragma once
#include "brdf/Expected.h"
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace brdf {

struct OptionSpec {
  std::string name;      // "--target", "-o", "-passes", "-O"
  bool takesValue;       // "--target=glsl" or "--target glsl"
  bool repeatable = false;
  // A prefix option such as -O takes its value glued on: -O2.
  bool glued = false;
};

class CommandLine {
public:
  explicit CommandLine(std::vector<OptionSpec> specs) : specs_(std::move(specs)) {}

  // Fails with an error message (unknown option, missing value, ...).
  Status parse(int argc, char **argv);

  bool has(const std::string &name) const { return values_.count(name) != 0; }
  std::optional<std::string> value(const std::string &name) const;
  std::vector<std::string> values(const std::string &name) const;
  const std::vector<std::string> &positional() const { return positional_; }

private:
  std::vector<OptionSpec> specs_;
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
};

// A finite number that is the whole of `text` ("0.5", "1e-3").
bool parseNumber(std::string_view text, double &out);
// A whole number from `min` to `max` that is the whole of `text`.
bool parseWholeNumber(std::string_view text, unsigned min, unsigned max, unsigned &out);
// Finite numbers separated by commas ("2.5,3,4"); false on any other text.
bool parseNumberList(std::string_view text, std::vector<double> &out);

} // namespace brdf
