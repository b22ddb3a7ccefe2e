#include "brdf/Specialization.h"
#include "brdf/CommandLine.h"
#include "brdf/NumberFormat.h"
#include "brdf/Spelling.h"
#include <charconv>

namespace brdf {

// A parameter's value: true, false, or what every option's number is
// (brdf/CommandLine.h: finite, the whole text). One parser for --param,
// --bind, scene bindings and the API, so NaN and Inf are refused everywhere.
static bool parseParameterValue(std::string_view text, double &out) {
  if (text == "true") {
    out = 1;
    return true;
  }
  if (text == "false") {
    out = 0;
    return true;
  }
  return parseNumber(text, out);
}

Status parseParameterAssignment(const Function &f, const std::string &text, ParameterBinding &binding) {
  size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    return failure("expected NAME=VALUE (or NAME=r,g,b for a colour), got '" + text + "'");
  std::string name = text.substr(0, eq);
  int index = f.findParam(name);
  if (index < 0) {
    std::vector<std::string> known;
    std::string list;
    for (const Parameter &p : f.params) {
      known.push_back(p.name);
      list += (list.empty() ? "" : ", ") + p.name;
    }
    std::string near = closestMatch(name, known);
    return failure("unknown parameter '" + name + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                   (list.empty() ? "; this BRDF has no parameters" : "; the parameters are: " + list));
  }
  const Parameter &p = f.params[size_t(index)];
  std::vector<double> numbers;
  std::string_view rest = std::string_view(text).substr(eq + 1);
  while (true) {
    size_t comma = rest.find(',');
    double v;
    std::string_view piece = rest.substr(0, comma);
    if (!parseParameterValue(piece, v))
      return failure("the value of parameter '" + name + "' is not a finite number: '" + std::string(piece) + "'");
    numbers.push_back(v);
    if (comma == std::string_view::npos)
      break;
    rest = rest.substr(comma + 1);
  }
  if (p.kind == ParamKind::Color && numbers.size() == 1)
    numbers = {numbers[0], numbers[0], numbers[0]};
  if (p.kind == ParamKind::Color ? numbers.size() != 3 : numbers.size() != 1)
    return failure("parameter '" + name + "' is a " + (p.kind == ParamKind::Color ? "colour: give r,g,b" : "float: give one number"));
  binding.index = unsigned(index);
  binding.value = {numbers[0], numbers[numbers.size() > 1 ? 1 : 0], numbers[numbers.size() > 2 ? 2 : 0]};
  return {};
}

Status checkParameterRange(const Function &f, const ParameterBinding &binding) {
  const Parameter &p = f.params.at(binding.index);
  unsigned components = p.kind == ParamKind::Color ? 3 : 1;
  for (unsigned k = 0; k < components; ++k) {
    double v = binding.value[k];
    if (p.kind == ParamKind::Bool && v != 0 && v != 1)
      return failure("bool parameter '" + p.name + "' takes true or false (1 or 0), not " + formatShortest(v));
    if (p.range && !(v >= p.range->first && v <= p.range->second))
      return failure(formatShortest(v) + " is outside the range [" + formatShortest(p.range->first) + ", " +
                     formatShortest(p.range->second) + "] of parameter '" + p.name + "'");
  }
  return {};
}

void bindParameters(Function &f, const std::vector<ParameterBinding> &bindings) {
  std::vector<bool> bound(f.params.size(), false);
  std::vector<std::array<double, 3>> values(f.params.size());
  for (const ParameterBinding &b : bindings) {
    bound.at(b.index) = true;
    values[b.index] = b.value;
  }
  // A bound parameter's instructions become its constant, before the
  // parameters are renumbered.
  for (auto &inst : f.body)
    if (inst->op == Opcode::Param && bound[inst->index]) {
      const auto &v = values[inst->index];
      inst->op = Opcode::Const;
      inst->constant = inst->type == Type::Vec3 ? v : std::array<double, 3>{v[0], v[0], v[0]};
      inst->index = 0;
    }
  std::vector<bool> keep(f.params.size());
  for (size_t i = 0; i < keep.size(); ++i)
    keep[i] = !bound[i];
  f.removeParameters(keep);
}

} // namespace brdf
