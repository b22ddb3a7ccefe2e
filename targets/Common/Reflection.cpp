#include "Reflection.h"
#include "CLikeEmitter.h"
#include "brdf/IRPrinter.h"
#include "brdf/ParameterHints.h"

namespace brdf {

// A kind's `type`, and the control a material UI gives it (`widget`): a
// bool is a checkbox (the shader reads it as a float 1 or 0), a colour a
// colour picker.
struct KindNames {
  const char *type, *widget;
};
static KindNames kindNames(ParamKind k) {
  switch (k) {
  case ParamKind::Float: return {"float", "slider"};
  case ParamKind::Color: return {"color", "color"};
  case ParamKind::Bool: return {"bool", "checkbox"};
  }
  return {"float", "slider"};
}

nlohmann::ordered_json reflect(const Function &f, const std::string &targetName, const std::string &entryPoint,
                               const std::vector<std::string> &uniformNames, const std::string &parameterStruct,
                               const ParameterBuffer *buffer) {
  nlohmann::ordered_json j;
  j["name"] = f.name;
  j["target"] = targetName;
  j["function"] = entryPoint;
  j["cosine_included"] = f.cosineIncluded;
  if (!parameterStruct.empty())
    j["parameter_struct"] = parameterStruct;
  if (buffer) {
    nlohmann::ordered_json b;
    b["name"] = buffer->name;
    b["layout"] = bufferLayoutName(buffer->layout);
    b["binding"] = buffer->binding.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(buffer->binding);
    b["size"] = buffer->placement.size;
    j["parameter_buffer"] = b;
  }
  nlohmann::ordered_json params = nlohmann::ordered_json::array();
  for (size_t i = 0; i < f.params.size(); ++i) {
    const Parameter &p = f.params[i];
    nlohmann::ordered_json q;
    q["name"] = p.name;
    q["uniform"] = uniformNames.at(i);
    q["type"] = kindNames(p.kind).type;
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
    q["widget"] = kindNames(p.kind).widget;
    // The same rule as brdf-studio's sliders (brdf/ParameterHints.h).
    if (p.kind == ParamKind::Float)
      q["scale"] = p.range && spansTwoDecades(p.range->first, p.range->second) ? "log" : "linear";
    if (buffer)
      q["offset"] = buffer->placement.offsets.at(i);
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
