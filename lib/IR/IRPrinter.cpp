#include "brdf/IRPrinter.h"
#include "brdf/NumberFormat.h"
#include "brdf/InstructionMap.h"
#include <utility>
#include <unordered_set>

namespace brdf {

std::vector<std::string> assignValueNames(const Function &f) {
  std::vector<std::string> names(f.body.size());
  std::unordered_set<std::string> taken;
  unsigned counter = 0;
  for (size_t i = 0; i < f.body.size(); ++i) {
    const std::string &hint = f.body[i]->name;
    if (hint.empty())
      continue;
    std::string candidate = hint;
    for (unsigned k = 1; taken.count(candidate); ++k)
      candidate = hint + "." + std::to_string(k);
    taken.insert(candidate);
    names[i] = candidate;
  }
  for (size_t i = 0; i < f.body.size(); ++i)
    if (names[i].empty())
      names[i] = std::to_string(counter++);
  return names;
}

static std::string quoted(const std::string &s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\')
      out += '\\';
    out += c;
  }
  return out + "\"";
}

static const char *paramKindName(ParamKind k) {
  switch (k) {
  case ParamKind::Float: return "float";
  case ParamKind::Color: return "color";
  case ParamKind::Bool: return "bool";
  }
  return "float";
}

static std::string locSuffix(SourceLocation loc) {
  if (!loc.valid())
    return "";
  return "  !" + std::to_string(loc.line) + ":" + std::to_string(loc.column);
}

std::string printFunction(const Function &f) {
  std::vector<std::string> names = assignValueNames(f);
  // Position in the body plus one; 0 for an operand outside it.
  InstructionMap<size_t> position(f, 0);
  for (size_t i = 0; i < f.body.size(); ++i)
    position[f.body[i]] = i + 1;
  auto ref = [&](const Instruction *inst) {
    size_t at = std::as_const(position)[inst];
    return at == 0 ? std::string("%<undefined>") : "%" + names[at - 1];
  };

  std::string out = "brdf " + quoted(f.name) + (f.sourceFile.empty() ? "" : " source " + quoted(f.sourceFile)) +
                    (f.cosineIncluded ? " cosine" : "") +
                    (f.tangentFrame ? " tangents" : "") + " {\n";
  for (const Parameter &p : f.params) {
    out += "  param @" + p.name + ": " + paramKindName(p.kind) + " = ";
    if (p.kind == ParamKind::Color)
      out += "(" + formatShortest(p.defaultValue[0]) + ", " + formatShortest(p.defaultValue[1]) +
             ", " + formatShortest(p.defaultValue[2]) + ")";
    else
      out += formatShortest(p.defaultValue[0]);
    if (p.range)
      out += " in [" + formatShortest(p.range->first) + ", " + formatShortest(p.range->second) + "]";
    if (p.implicit)
      out += " implicit";
    if (!p.doc.empty())
      out += " doc " + quoted(p.doc);
    out += locSuffix(p.loc) + "\n";
  }
  for (size_t i = 0; i < f.body.size(); ++i) {
    const Instruction &inst = *f.body[i];
    out += "  %" + names[i] + " = " + std::string(opcodeName(inst.op)) + " " + typeName(inst.type);
    switch (inst.op) {
    case Opcode::Const:
      if (inst.type == Type::Float)
        out += " " + formatShortest(inst.constant[0]);
      else
        out += " (" + formatShortest(inst.constant[0]) + ", " + formatShortest(inst.constant[1]) +
               ", " + formatShortest(inst.constant[2]) + ")";
      break;
    case Opcode::Param:
      out += " @" + (inst.index < f.params.size() ? f.params[inst.index].name : "<undefined>");
      break;
    case Opcode::Input:
      out += std::string(" ") + builtinName(inst.builtin());
      break;
#define BRDF_Elementwise_OPCODE(Enum, ...) case Opcode::Enum:
#define BRDF_Logic_OPCODE(Enum, ...) case Opcode::Enum:
#define BRDF_Special_OPCODE(Enum, ...) case Opcode::Enum:
#include "brdf/Opcodes.def"
      for (unsigned k = 0; k < inst.numOperands; ++k)
        out += (k ? ", " : " ") + ref(inst.operands[k]);
      if (hasIndexImmediate(inst.op))
        out += ", " + std::to_string(inst.index);
      break;
    }
    out += locSuffix(inst.loc) + "\n";
  }
  out += "  ret " + (f.result ? ref(f.result) : std::string("%<none>")) + locSuffix(f.resultLoc) + "\n";
  // d result / d parameter (component): after the derivative transform.
  for (const Partial &d : f.partials) {
    out += "  partial " + ref(d.value) + ", @" + (d.param < f.params.size() ? f.params[d.param].name : "<undefined>");
    if (d.param < f.params.size() && f.params[d.param].kind == ParamKind::Color)
      out += ", " + std::to_string(d.component);
    out += "\n";
  }
  out += "}\n";
  return out;
}

} // namespace brdf
