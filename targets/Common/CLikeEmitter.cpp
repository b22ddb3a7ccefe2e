#include "CLikeEmitter.h"
#include "brdf/NumberFormat.h"
#include <cctype>
#include <cmath>

namespace brdf {

namespace {
// Deeper single-use chains are split into locals: the printer recurses
// only this far, and lines stay readable.
constexpr unsigned kMaxInlineDepth = 8;

bool isCheap(const Instruction &inst) {
  return opcodeKind(inst.op) == OpcodeKind::Leaf || inst.op == Opcode::Splat || inst.op == Opcode::Extract;
}

bool isBoolean(Opcode op) { return opcodeKind(op) == OpcodeKind::Logic; }

int binaryPrecedence(Opcode op, const char *&spelling) {
  switch (op) {
  case Opcode::Add: spelling = "+"; return 12;
  case Opcode::Sub: spelling = "-"; return 12;
  case Opcode::Mul: spelling = "*"; return 13;
  case Opcode::Div: spelling = "/"; return 13;
  case Opcode::Lt: spelling = "<"; return 10;
  case Opcode::Le: spelling = "<="; return 10;
  case Opcode::Gt: spelling = ">"; return 10;
  case Opcode::Ge: spelling = ">="; return 10;
  case Opcode::Eq: spelling = "=="; return 9;
  case Opcode::Ne: spelling = "!="; return 9;
  case Opcode::And: spelling = "&&"; return 5;
  case Opcode::Or: spelling = "||"; return 4;
  default: return 0;
  }
}
} // namespace

std::string snakeCaseIdentifier(const std::string &name) {
  std::string out;
  bool pendingSeparator = false;
  for (size_t i = 0; i < name.size(); ++i) {
    unsigned char c = (unsigned char)name[i];
    if (std::isalnum(c)) {
      bool lowerToUpper = std::isupper(c) && i > 0 && std::islower((unsigned char)name[i - 1]);
      if ((pendingSeparator || lowerToUpper) && !out.empty())
        out += '_';
      pendingSeparator = false;
      out += char(std::tolower(c));
    } else {
      pendingSeparator = true;
    }
  }
  if (out.empty() || std::isdigit((unsigned char)out[0]))
    out = "brdf_" + out;
  return out;
}

std::string CLikeEmitter::legalIdentifier(const std::string &hint) const {
  std::string s;
  for (char c : hint)
    s += (std::isalnum((unsigned char)c) || c == '_') ? c : '_';
  if (s.empty() || std::isdigit((unsigned char)s[0]))
    s = "v" + s;
  while (s.find("__") != std::string::npos)
    s.replace(s.find("__"), 2, "_");
  // gl_ is the shading languages' own prefix and brdf_ the renderer
  // interface's: a user name there moves aside.
  if (s.rfind("gl_", 0) == 0 || s.rfind("brdf_", 0) == 0)
    s = "u_" + s;
  if (isReserved(s))
    s += "_";
  return s;
}

std::string CLikeEmitter::floatLiteral(double value) const { return formatFloatLiteral(value); }

std::string CLikeEmitter::vectorLiteral(double x, double y, double z) const {
  if (x == y && y == z)
    return splat(floatLiteral(x));
  return makeVector(floatLiteral(x), floatLiteral(y), floatLiteral(z));
}

std::string CLikeEmitter::makeVector(const std::string &x, const std::string &y, const std::string &z) const {
  return typeName(Type::Vec3) + "(" + x + ", " + y + ", " + z + ")";
}

std::string CLikeEmitter::splat(const std::string &scalar) const { return typeName(Type::Vec3) + "(" + scalar + ")"; }

std::string CLikeEmitter::component(const std::string &vector, unsigned k) const {
  return vector + "." + "xyz"[k];
}

std::string CLikeEmitter::boolToFloat(const std::string &condition) const {
  return typeName(Type::Float) + "(" + condition + ")";
}

std::string CLikeEmitter::builtinReference(Builtin b) const { return std::string(1, builtinName(b)); }

std::string CLikeEmitter::lineComment(SourceLocation loc) const {
  return loc.valid() ? "  // line " + std::to_string(loc.line) : "";
}

std::vector<std::string> CLikeEmitter::assignParamNames(const Function &f) {
  std::vector<std::string> names;
  std::set<std::string> used;
  for (const Parameter &p : f.params) {
    std::string name = legalIdentifier(p.name);
    while (used.count(name) || taken_.count(name))
      name += "_";
    used.insert(name);
    names.push_back(name);
  }
  for (const std::string &n : names)
    reserveName(n);
  paramNames_ = names;
  return names;
}

std::string CLikeEmitter::builtinArguments(const Function &f) {
  std::string out;
  for (Builtin b : f.usedBuiltins())
    out += (out.empty() ? "" : ", ") + std::string(1, builtinName(b));
  return out;
}

std::string CLikeEmitter::emitFunction(const Function &f, const std::string &entry) {
  reserveName(entry);
  std::string body = emitBody(f, "  ");
  std::string out;
  bool fresnel[2] = {false, false};
  for (const auto &inst : f.body)
    if (inst->op == Opcode::Fresnel)
      fresnel[inst->type == Type::Vec3] = true;
  for (int t = 0; t < 2; ++t)
    if (fresnel[t])
      out += fresnelHelper(t ? Type::Vec3 : Type::Float) + "\n";
  std::string params;
  for (Builtin b : f.usedBuiltins())
    params += (params.empty() ? "" : ", ") + typeName(Type::Vec3) + " " + builtinName(b);
  return out + typeName(Type::Vec3) + " " + entry + "(" + params + ") {\n" + body + "}\n";
}

std::string CLikeEmitter::declareLocal(Type t, const std::string &name, const std::string &value) const {
  return typeName(t) + " " + name + " = " + value + ";";
}

std::string CLikeEmitter::fresnelHelper(Type t) const {
  std::string T = typeName(t), F = typeName(Type::Float), one = floatLiteral(1);
  // Schlick 1994: F = f0 + (1 - f0)(1 - c)^5, the fifth power as three products.
  return T + " brdf_fresnel(" + T + " f0, " + F + " c) {\n" +
         "  " + F + " m = " + one + " - c;\n" +
         "  " + F + " m2 = m * m;\n" +
         "  return f0 + (" + one + " - f0) * (m2 * m2 * m);\n}\n";
}

std::string CLikeEmitter::operand(const Instruction *inst, int minimumPrecedence) const {
  Expr e = print(inst);
  return e.precedence >= minimumPrecedence ? e.text : "(" + e.text + ")";
}

CLikeEmitter::Expr CLikeEmitter::condition(const Instruction *inst) const {
  // A comparison feeding a condition prints as the comparison itself.
  if (!locals_.count(inst) && isBoolean(inst->op))
    return printInline(inst);
  return {operand(inst, Relational) + " != " + floatLiteral(0), Equality};
}

std::string CLikeEmitter::conditionOperand(const Instruction *inst, int minimumPrecedence) const {
  Expr e = condition(inst);
  return e.precedence >= minimumPrecedence ? e.text : "(" + e.text + ")";
}

CLikeEmitter::Expr CLikeEmitter::print(const Instruction *inst) const {
  if (auto it = locals_.find(inst); it != locals_.end())
    return {it->second, Primary};
  Expr e = printInline(inst);
  if (isBoolean(inst->op))
    return {boolToFloat(e.text), Primary};
  return e;
}

// The instruction as an expression; a logic instruction prints as a
// boolean (print() converts it where a float is needed).
CLikeEmitter::Expr CLikeEmitter::printInline(const Instruction *inst) const {
  auto arg = [&](unsigned k) { return print(inst->operands[k]).text; };
  switch (inst->op) {
  case Opcode::Const: {
    if (inst->type == Type::Vec3)
      return {vectorLiteral(inst->constant[0], inst->constant[1], inst->constant[2]), Primary};
    std::string text = floatLiteral(inst->constant[0]);
    return {text, text[0] == '-' ? int(Unary) : int(Primary)};
  }
  case Opcode::Param:
    return {paramNames_.at(inst->index), Primary};
  case Opcode::Input:
    return {builtinReference(inst->builtin()), Primary};
  case Opcode::Neg:
    return {"-" + operand(inst->operands[0], Primary), Unary};
  case Opcode::Not:
    return {"!" + conditionOperand(inst->operands[0], Primary), Unary};
  case Opcode::Splat:
    return {splat(arg(0)), Primary};
  case Opcode::Extract:
    return {component(operand(inst->operands[0], Primary), inst->index), Primary};
  case Opcode::MakeVec3:
    return {makeVector(arg(0), arg(1), arg(2)), Primary};
  case Opcode::Select:
    return {conditionOperand(inst->operands[0], LogicalOr) + " ? " + operand(inst->operands[1], Conditional + 1) + " : " +
                operand(inst->operands[2], Conditional),
            Conditional};
  default:
    break;
  }
  const char *spelling = nullptr;
  int precedence = binaryPrecedence(inst->op, spelling);
  if (precedence) {
    const Instruction *a = inst->operands[0], *b = inst->operands[1];
    if (inst->op == Opcode::And || inst->op == Opcode::Or)
      return {conditionOperand(a, precedence) + " " + spelling + " " + conditionOperand(b, precedence + 1),
              precedence};
    // float op vec3 broadcasts in C-like shading languages: a splat, or a
    // vector constant with equal lanes, may print as its scalar, as long as
    // the other operand stays a vec3 so the result is still one.
    auto scalarForm = [&](const Instruction *x) -> const Instruction * {
      if (!scalarsBroadcastInArithmetic() || precedence < Additive || locals_.count(x))
        return nullptr;
      if (x->op == Opcode::Splat)
        return x->operands[0];
      bool uniform = x->op == Opcode::Const && x->type == Type::Vec3 && x->constant[0] == x->constant[1] &&
                     x->constant[1] == x->constant[2];
      return uniform ? x : nullptr;
    };
    const Instruction *scalarA = scalarForm(a), *scalarB = scalarForm(b);
    if (inst->type == Type::Vec3 && scalarA && scalarB)
      scalarA = nullptr; // keep the left operand a vec3
    auto side = [&](const Instruction *x, const Instruction *scalar, int minimum) {
      if (!scalar)
        return operand(x, minimum);
      if (scalar->op == Opcode::Const && scalar->type == Type::Vec3) {
        std::string text = floatLiteral(scalar->constant[0]);
        return text[0] == '-' && minimum > Unary ? "(" + text + ")" : text;
      }
      return operand(scalar, minimum);
    };
    // Left-associative: a right operand of equal precedence keeps its
    // parentheses, so evaluation order (and rounding) is the IR's.
    return {side(a, scalarA, precedence) + " " + spelling + " " + side(b, scalarB, precedence + 1), precedence};
  }
  std::vector<std::string> args;
  for (unsigned k = 0; k < inst->numOperands; ++k)
    args.push_back(arg(k));
  return {spellOperation(inst->op, syntax_, args, inst->index), Primary};
}

std::string CLikeEmitter::emitBody(const Function &f, const std::string &indent) {
  std::unordered_map<const Instruction *, unsigned> uses, depth;
  for (const auto &inst : f.body)
    for (unsigned k = 0; k < inst->numOperands; ++k)
      ++uses[inst->operands[k]];
  if (f.result)
    ++uses[f.result];
  // Generated names (v0, v1, ...) keep clear of every name the source used.
  std::set<std::string> sourceNames, localNames;
  for (const auto &inst : f.body)
    if (!inst->name.empty())
      sourceNames.insert(legalIdentifier(inst->name));

  std::string out;
  unsigned counter = 0;
  locals_.clear();
  for (const auto &instPtr : f.body) {
    const Instruction *inst = instPtr.get();
    unsigned n = uses[inst];
    if (n == 0 || isCheap(*inst)) {
      depth[inst] = 0;
      continue;
    }
    unsigned d = 1;
    for (unsigned k = 0; k < inst->numOperands; ++k)
      if (!locals_.count(inst->operands[k]))
        d = std::max(d, depth[inst->operands[k]] + 1);
    depth[inst] = d;
    bool named = !inst->name.empty();
    if (n == 1 && !named && d <= kMaxInlineDepth)
      continue;
    // Print before naming it, so the value's own text does not refer to it.
    std::string value = print(inst).text;
    std::string name;
    if (named) {
      std::string base = legalIdentifier(inst->name);
      name = base;
      for (unsigned k = 1; taken_.count(name) || localNames.count(name); ++k)
        name = base + "_" + std::to_string(k);
    } else {
      do
        name = "v" + std::to_string(counter++);
      while (taken_.count(name) || localNames.count(name) || sourceNames.count(name));
    }
    localNames.insert(name);
    locals_[inst] = name;
    out += indent + declareLocal(inst->type, name, value) + lineComment(inst->loc) + "\n";
  }
  if (f.result) {
    std::string value = print(f.result).text;
    if (f.result->type == Type::Float)
      value = splat(value);
    out += indent + "return " + value + ";\n";
  }
  return out;
}

} // namespace brdf
