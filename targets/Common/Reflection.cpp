#include "Reflection.h"
#include "CLikeEmitter.h"
#include "brdf/IRPrinter.h"

namespace brdf {

static const char *kindName(ParamKind k) {
  switch (k) {
  case ParamKind::Float: return "float";
  case ParamKind::Color: return "color";
  case ParamKind::Bool: return "bool";
  }
  return "float";
}

nlohmann::ordered_json reflect(const Function &f, const std::string &targetName, const std::string &entryPoint,
                               const std::vector<std::string> &uniformNames, const std::string &parameterStruct) {
  nlohmann::ordered_json j;
  j["name"] = f.name;
  j["target"] = targetName;
  j["function"] = entryPoint;
  j["cosine_included"] = f.cosineIncluded;
  if (!parameterStruct.empty())
    j["parameter_struct"] = parameterStruct;
  nlohmann::ordered_json params = nlohmann::ordered_json::array();
  for (size_t i = 0; i < f.params.size(); ++i) {
    const Parameter &p = f.params[i];
    nlohmann::ordered_json q;
    q["name"] = p.name;
    q["uniform"] = uniformNames.at(i);
    q["type"] = kindName(p.kind);
    if (p.kind == ParamKind::Color)
      q["default"] = {p.defaultValue[0], p.defaultValue[1], p.defaultValue[2]};
    else if (p.kind == ParamKind::Bool)
      q["default"] = p.defaultValue[0] != 0;
    else
      q["default"] = p.defaultValue[0];
    if (p.range)
      q["range"] = {p.range->first, p.range->second};
    else
      q["range"] = nullptr;
    q["implicit"] = p.implicit;
    if (!p.doc.empty())
      q["doc"] = p.doc;
    params.push_back(q);
  }
  j["parameters"] = params;
  // The function's direction arguments, in order: the interface, the same
  // at every -O level (docs/targets.md).
  nlohmann::ordered_json builtins = nlohmann::ordered_json::array();
  for (Builtin b : CLikeEmitter::interfaceBuiltins(f))
    builtins.push_back(std::string(1, builtinName(b)));
  j["builtins"] = builtins;
  return j;
}

} // namespace brdf
