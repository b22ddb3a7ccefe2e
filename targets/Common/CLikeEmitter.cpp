#include "CLikeEmitter.h"
#include <map>
#include <cstdint>
#include <fmt/compile.h>
#include <fmt/format.h>
#include "brdf/Expansions.h"
#include "brdf/IRBuilder.h"
#include "brdf/FrameDependence.h"
#include "brdf/Identifier.h"
#include "brdf/NumberFormat.h"
#include "brdf/RangeAnalysis.h"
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

// glslang rejects an identifier over 1024 characters ("name too long"),
// and a 1000-character name helps nobody: a longer one keeps its first 55
// characters and a hash of the whole (FNV-1a), so distinct names stay
// distinct and the same name gives the same identifier.
constexpr size_t kMaxIdentifierLength = 64;
std::string bounded(std::string s) {
  if (s.size() <= kMaxIdentifierLength)
    return s;
  std::uint32_t hash = 2166136261u;
  for (unsigned char c : s)
    hash = (hash ^ c) * 16777619u;
  return fmt::format(FMT_COMPILE("{}_{:08x}"), s.substr(0, kMaxIdentifierLength - 9), hash);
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
  return bounded(out);
}

std::string CLikeEmitter::legalIdentifier(const std::string &hint) const {
  std::string s = asciiIdentifier(hint);
  if (s.empty() || std::isdigit((unsigned char)s[0]))
    s = "v" + s;
  while (s.find("__") != std::string::npos)
    s.replace(s.find("__"), 2, "_");
  if (s == "_") // WGSL's placeholder, not a name
    s = "u_";
  // gl_ is the shading languages' own prefix, GL_ their extension macros'
  // (glslang defines GL_ARB_gpu_shader5 and the rest in HLSL too) and brdf_
  // the renderer interface's: a user name there moves aside.
  if (s.rfind("gl_", 0) == 0 || s.rfind("GL_", 0) == 0 || s.rfind("brdf_", 0) == 0)
    s = "u_" + s;
  s = bounded(s);
  if (isReserved(s) || operations_.callsUnqualified(s))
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
  return fmt::format(FMT_COMPILE("{}({}, {}, {})"), typeName(Type::Vec3), x, y, z);
}

std::string CLikeEmitter::splat(const std::string &scalar) const {
  return fmt::format(FMT_COMPILE("{}({})"), typeName(Type::Vec3), scalar);
}

std::string CLikeEmitter::component(const std::string &vector, unsigned k) const {
  return fmt::format(FMT_COMPILE("{}.{}"), vector, "xyz"[k]);
}

std::string CLikeEmitter::boolToFloat(const std::string &condition) const {
  return fmt::format(FMT_COMPILE("{}({})"), typeName(Type::Float), condition);
}

std::string CLikeEmitter::builtinReference(Builtin b) const { return std::string(1, builtinName(b)); }

std::string CLikeEmitter::lineComment(SourceLocation loc) const {
  return loc.valid() ? fmt::format(FMT_COMPILE("  // line {}"), loc.line) : std::string();
}

void CLikeEmitter::configure(const TargetOptions &options) {
  prefix_ = options.prefix;
  parameterStruct_ = options.parameters == ParameterPassing::Struct ? prefix_ + "BrdfParameters" : "";
  if (!parameterStruct_.empty())
    reserveName(parameterStruct_);
}

std::string CLikeEmitter::entryName(const Function &f) const {
  // The names the targets' helpers and glue take after "brdf_": a BRDF
  // named like one (@name "fresnel", "pow", "vertex") would define it
  // twice, which WGSL, with no overloading, rejects (issue #30).
  static const std::set<std::string> helpers = {"fresnel", "fresnel_vec3", "pow",        "pow_vec3",
                                                "fragment", "vertex",      "parameters", "scene"};
  std::string name = snakeCaseIdentifier(f.name);
  if (helpers.count(name))
    name += "_brdf";
  return prefix_ + "brdf_" + name;
}

std::string CLikeEmitter::parameterName(const std::string &sourceName) const {
  bool global = parameterStruct_.empty() && !parameterArguments_;
  return (global ? prefix_ : "") + legalIdentifier(sourceName);
}

std::vector<std::string> CLikeEmitter::assignParamNames(const Function &f) {
  std::vector<std::string> names;
  std::set<std::string> used;
  for (const Parameter &p : f.params) {
    std::string name = parameterName(p.name);
    while (used.count(name) || (parameterStruct_.empty() && taken_.count(name)))
      name += "_";
    used.insert(name);
    names.push_back(name);
  }
  paramNames_.clear();
  for (const std::string &n : names) {
    if (parameterStruct_.empty())
      reserveName(n);
    paramNames_.push_back(parameterStruct_.empty() ? n : "params." + n);
  }
  if (!parameterStruct_.empty())
    reserveName("params");
  return names;
}

std::string CLikeEmitter::functionHeader(Type result, const std::string &name, const std::vector<Argument> &args) const {
  std::string out = fmt::format(FMT_COMPILE("{} {}("), typeName(result), name);
  for (size_t i = 0; i < args.size(); ++i)
    fmt::format_to(std::back_inserter(out), FMT_COMPILE("{}{} {}"), i ? ", " : "",
                   args[i].typeSpelling.empty() ? typeName(args[i].type) : args[i].typeSpelling, args[i].name);
  return out + ")";
}

std::string CLikeEmitter::selectText(const std::string &condition, const std::string &ifTrue,
                                     const std::string &ifFalse) const {
  if (operators_)
    return operators_->spell(Opcode::Select, {condition, ifTrue, ifFalse});
  if (!hasConditionalOperator())
    return fmt::format(FMT_COMPILE("select({}, {}, {})"), ifFalse, ifTrue, condition);
  return fmt::format(FMT_COMPILE("{} ? {} : {}"), condition, ifTrue, ifFalse);
}

std::string CLikeEmitter::parameterStructDeclaration(const Function &f, const std::vector<std::string> &names) const {
  std::string out = fmt::format(FMT_COMPILE("struct {} {{\n"), parameterStruct_);
  for (size_t i = 0; i < f.params.size(); ++i)
    fmt::format_to(std::back_inserter(out), FMT_COMPILE("  {} {};\n"), typeName(f.params[i].type()), names.at(i));
  if (f.params.empty()) // an empty struct is an error in GLSL and HLSL
    fmt::format_to(std::back_inserter(out), FMT_COMPILE("  {} unused;\n"), typeName(Type::Float));
  return out + "};\n";
}

std::vector<Builtin> CLikeEmitter::interfaceBuiltins(const Function &f) {
  if (f.tangentFrame)
    return {Builtin::I, Builtin::O, Builtin::N, Builtin::T, Builtin::B};
  return {Builtin::I, Builtin::O, Builtin::N};
}

std::vector<CLikeEmitter::Argument> CLikeEmitter::functionArguments(const Function &f,
                                                                   const std::vector<std::string> &names) const {
  std::vector<Argument> out;
  for (Builtin b : interfaceBuiltins(f))
    out.push_back({std::string(1, builtinName(b)), Type::Vec3});
  if (parameterArguments_)
    for (size_t i = 0; i < f.params.size(); ++i)
      out.push_back({names.at(i), f.params[i].type()});
  return out;
}

std::string CLikeEmitter::builtinArguments(const Function &f, const std::vector<std::string> &names) {
  std::string out;
  for (Builtin b : interfaceBuiltins(f))
    out += (out.empty() ? "" : ", ") + (names.empty() ? std::string(1, builtinName(b)) : names.at(unsigned(b)));
  return out;
}

namespace {
// A sign-correct pow whose exponent is a constant whole number prints
// inline (|x|^y, with x's sign for an odd y); any other needs the helper.
// One predicate for both, so a helper is defined wherever one is called
// (an exponent of inf or 2^60 is constant but not printed inline).
std::optional<double> inlineWholeExponent(const Instruction *pow) {
  auto y = uniformConstantValue(pow->operands[1]);
  if (y && std::floor(*y) == *y && std::abs(*y) < 0x1p52)
    return y;
  return std::nullopt;
}
} // namespace

Expected<std::string> CLikeEmitter::emitFunction(const Function &f, const std::string &entry) {
  reserveName(entry);
  bool localFrame = dependsOnFrame(f);
  if (!f.tangentFrame && (localFrame || needsTangentFrame(f)))
    return failure("internal error: the optimised BRDF reads T or B or depends on the shading frame, but its "
                   "interface has no tangent frame");
  // A language whose arguments are constants takes the directions under
  // other names when the prologue below rewrites them.
  bool renamed = localFrame && !argumentsAreMutable();
  auto argumentName = [&](const char *v) { return renamed ? std::string(v) + "_world" : std::string(v); };
  if (renamed)
    for (Builtin b : interfaceBuiltins(f))
      reserveName(argumentName(std::string(1, builtinName(b)).c_str()));
  // A function with partials (--emit=gradient: Target::emit leaves them
  // only there) also writes each into its gradient argument.
  if (!f.partials.empty())
    reserveName("grad");
  std::string body =
      f.partials.empty() ? emitBody(f, "  ")
                         : emitBodyWithPartials(f, "  ", [&](size_t k, const std::string &value) {
                             return gradientAssignment(k, value);
                           });
  std::string out;
  // The helpers the body calls: each operation the table prints as a
  // helper ($h), once per result type, and the sign-correct pow.
  std::map<std::pair<bool, Opcode>, const Instruction *> helpers; // (vec3?, opcode): a use
  bool pow[2] = {false, false};
  for (const auto &inst : f.body) {
    if (operations_.callsHelper(inst->op))
      helpers.try_emplace({inst->type == Type::Vec3, inst->op}, inst);
    if (signCorrectPow_.contains(inst) && !inlineWholeExponent(inst))
      pow[inst->type == Type::Vec3] = pow[0] = true; // the vec3 form calls the float one
  }
  for (int t = 0; t < 2; ++t) {
    Type type = t ? Type::Vec3 : Type::Float;
    for (const auto &[key, use] : helpers)
      if (key.first == bool(t))
        out += helperDefinition(operationHelperName(use->op, type), type, operationHelper(*use) + "\n");
    if (pow[t])
      out += helperDefinition(helperName("brdf_pow", type), type, powHelper(type) + "\n");
  }
  std::vector<Argument> args = functionArguments(f, paramNames_);
  for (size_t k = 0; k < interfaceBuiltins(f).size(); ++k)
    args[k].name = argumentName(args[k].name.c_str());
  if (!parameterStruct_.empty())
    args.push_back({"params", Type::Float, parameterStruct_});
  if (!f.partials.empty())
    args.push_back(gradientArgument(f.partials.size()));

  std::string prologue;
  auto call = [&](Opcode op, std::vector<std::string> a) { return operations_.spell(op, a); };
  auto assign = [&](const char *v, const std::string &value) {
    return "  " + (renamed ? declareLocal(Type::Vec3, v, value) : std::string(v) + " = " + value + ";") + "\n";
  };
  if (localFrame) {
    prologue += "  // Components are local-frame coordinates (v[0] = dot(v, T)): express the\n"
                "  // directions in the frame T, B, N, where N = +z.\n";
    std::string T = argumentName("T"), B = argumentName("B"), N = argumentName("N");
    for (const char *v : {"I", "O"}) {
      std::string w = argumentName(v);
      prologue += assign(v, makeVector(call(Opcode::Dot, {w, T}), call(Opcode::Dot, {w, B}), call(Opcode::Dot, {w, N})));
    }
    prologue += assign("N", vectorLiteral(0, 0, 1)) + assign("T", vectorLiteral(1, 0, 0)) +
                assign("B", vectorLiteral(0, 1, 0));
  }
  std::vector<Builtin> used = f.usedBuiltins();
  auto uses = [&](Builtin b) { return std::find(used.begin(), used.end(), b) != used.end(); };
  if (uses(Builtin::H))
    prologue += "  " + declareLocal(Type::Vec3, "H", call(Opcode::Normalize, {operatorText(Opcode::Add, "I", "O")})) + "\n";
  if (uses(Builtin::R))
    prologue += "  " + declareLocal(Type::Vec3, "R", call(Opcode::Reflect, {operatorText(Opcode::Neg, "I"), "N"})) +
                "  // 2 dot(N, I) N - I\n";
  return out + functionHeader(Type::Vec3, entry, args) + " {\n" + prologue + body + "}\n";
}
std::string CLikeEmitter::declareLocal(Type t, const std::string &name, const std::string &value) const {
  return fmt::format(FMT_COMPILE("{} {} = {};"), typeName(t), name, value);
}

std::string CLikeEmitter::operatorText(Opcode op, const std::string &a, const std::string &b) const {
  if (operators_)
    return operators_->spell(op, {a, b});
  if (op == Opcode::Neg)
    return "-" + a;
  const char *spelling = nullptr;
  binaryPrecedence(op, spelling);
  return a + " " + spelling + " " + b;
}

std::string CLikeEmitter::operationHelperName(Opcode op, Type t) const {
  return helperName("brdf_" + std::string(opcodeName(op)), t);
}

namespace {
// A helper's argument, as a parameter of the function it is printed from.
Parameter helperArgument(const std::string &name, Type t) {
  Parameter p;
  p.name = name;
  p.kind = t == Type::Vec3 ? ParamKind::Color : ParamKind::Float;
  return p;
}

// The argument names of the language's usage: "atan2(y, x)" -> y, x.
std::vector<std::string> usageArguments(std::string_view usage, unsigned count) {
  std::vector<std::string> names;
  size_t open = usage.find('('), close = usage.rfind(')');
  if (open != std::string_view::npos && close != std::string_view::npos && close > open + 1) {
    std::string_view list = usage.substr(open + 1, close - open - 1);
    for (size_t at = 0; at <= list.size();) {
      size_t comma = std::min(list.find(',', at), list.size());
      std::string_view name = list.substr(at, comma - at);
      while (!name.empty() && name.front() == ' ')
        name.remove_prefix(1);
      names.emplace_back(name);
      at = comma + 1;
    }
  }
  for (unsigned k = unsigned(names.size()); k < count; ++k)
    names.push_back(std::string(1, char('a' + k)));
  names.resize(count);
  return names;
}
} // namespace

std::string CLikeEmitter::operationHelper(const Instruction &use) {
  Type t = use.type;
  if (use.op == Opcode::Fresnel) // its IR definition takes names for its locals
    return fresnelHelper(t);
  // Any other operation: its expansion (brdf/Expansions.h) as the body,
  // the operands as arguments named as the language's usage names them.
  std::vector<std::string> args = usageArguments(opcodeCallUsage(use.op), use.numOperands);
  Function h;
  h.name = std::string(opcodeName(use.op));
  for (unsigned k = 0; k < use.numOperands; ++k)
    h.params.push_back(helperArgument(args[k], use.operand(k)->type));
  IRBuilder b(h);
  Instruction *p[3] = {};
  for (unsigned k = 0; k < use.numOperands; ++k)
    p[k] = b.param(k);
  h.result = use.numOperands == 1   ? b.create(use.op, t, {p[0]}, use.index)
             : use.numOperands == 2 ? b.create(use.op, t, {p[0], p[1]}, use.index)
                                    : b.create(use.op, t, {p[0], p[1], p[2]}, use.index);
  expandOperations(h, [](Opcode) { return true; });
  for (std::string &a : args)
    a = helperVariable(a);
  return helperFromIR(h, operationHelperName(use.op, t), args, t);
}

// The language's fresnel, printed from its one IR definition
// (brdf/Expansions.h) by this target's printer.
std::string CLikeEmitter::fresnelHelper(Type t) {
  Function h;
  h.name = "fresnel";
  h.params.push_back(helperArgument("f0", t));
  h.params.push_back(helperArgument("c", Type::Float));
  IRBuilder b(h);
  h.result = schlickFresnel(b, b.param(0), b.param(1), t, {helperVariable("m"), helperVariable("m2"), "", ""});
  return helperFromIR(h, operationHelperName(Opcode::Fresnel, t), {helperVariable("f0"), helperVariable("c")}, t);
}

std::string CLikeEmitter::helperFromIR(const Function &body, const std::string &name,
                                       const std::vector<std::string> &args, Type result) {
  std::vector<Argument> arguments;
  for (size_t i = 0; i < args.size(); ++i)
    arguments.push_back({args[i], body.params.at(i).type()});
  // The printer's state belongs to the function being printed: set aside.
  auto savedParams = std::move(paramNames_);
  auto savedLocals = std::move(locals_);
  auto savedPow = std::move(signCorrectPow_);
  auto savedPrinted = printedBuiltins_;
  std::set<std::string> savedTaken = taken_;
  paramNames_ = args;
  for (const std::string &a : args)
    reserveName(a);
  printingHelper_ = true;
  std::string text = functionHeader(result, name, arguments) + " {\n" + emitStatements(body, "  ", false) + "}\n";
  printingHelper_ = false;
  paramNames_ = std::move(savedParams);
  locals_ = std::move(savedLocals);
  signCorrectPow_ = std::move(savedPow);
  printedBuiltins_ = savedPrinted;
  taken_ = std::move(savedTaken);
  return text;
}

std::string CLikeEmitter::powHelper(Type t) {
  std::string name = helperName("brdf_pow", Type::Float), x = helperVariable("x"), y = helperVariable("y");
  if (t == Type::Vec3)
    return functionHeader(t, helperName("brdf_pow", t), {{x, t}, {y, t}}) + " {\n  return " +
           makeVector(name + "(" + component(x, 0) + ", " + component(y, 0) + ")",
                      name + "(" + component(x, 1) + ", " + component(y, 1) + ")",
                      name + "(" + component(x, 2) + ", " + component(y, 2) + ")") +
           ";\n}\n";
  // The float form, from its one IR definition (brdf/Expansions.h), by
  // this target's printer: a front end that branches on `c ? t : f` with
  // a call on a side (glslang) gets names on the sides, as every select.
  Function h;
  h.name = "pow";
  h.params.push_back(helperArgument("x", Type::Float));
  h.params.push_back(helperArgument("y", Type::Float));
  IRBuilder b(h);
  h.result = signCorrectPow(b, b.param(0), b.param(1),
                            {helperVariable("p"), helperVariable("m"), helperVariable("n"), helperVariable("s")});
  return helperFromIR(h, name, {x, y}, Type::Float);
}

std::string CLikeEmitter::operand(const Instruction *inst, int minimumPrecedence) const {
  Expr e = print(inst);
  return e.precedence >= minimumPrecedence ? e.text : fmt::format(FMT_COMPILE("({})"), e.text);
}

CLikeEmitter::Expr CLikeEmitter::condition(const Instruction *inst) const {
  // A comparison feeding a condition prints as the comparison itself.
  if (!isLocal(inst) && isBoolean(inst->op))
    return printInline(inst);
  if (operators_)
    return {operatorText(Opcode::Ne, print(inst).text, floatLiteral(0)), Primary};
  return {operand(inst, Relational) + " != " + floatLiteral(0), Equality};
}

std::string CLikeEmitter::conditionOperand(const Instruction *inst, int minimumPrecedence) const {
  Expr e = condition(inst);
  return e.precedence >= minimumPrecedence ? e.text : fmt::format(FMT_COMPILE("({})"), e.text);
}

CLikeEmitter::Expr CLikeEmitter::print(const Instruction *inst) const {
  if (isLocal(inst))
    return {locals_[inst], Primary};
  Expr e = printInline(inst);
  if (isBoolean(inst->op))
    return {boolToFloat(e.text), Primary};
  return e;
}

// The instruction as an expression; a logic instruction prints as a
// boolean (print() converts it where a float is needed).
CLikeEmitter::Expr CLikeEmitter::printInline(const Instruction *inst) const {
  auto arg = [&](unsigned k) { return print(inst->operands[k]).text; };
  if (operators_ && !operators_->form(inst->op).empty()) {
    // Calls: no precedence; the logic operations and a select's first
    // operand take conditions.
    bool logic = inst->op == Opcode::And || inst->op == Opcode::Or || inst->op == Opcode::Not;
    std::vector<std::string> args;
    for (unsigned k = 0; k < inst->numOperands; ++k)
      args.push_back(logic || (inst->op == Opcode::Select && k == 0) ? condition(inst->operands[k]).text : arg(k));
    return {operators_->spell(inst->op, args), Primary};
  }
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
    printedBuiltins_[unsigned(inst->builtin())] = true;
    return {builtinReference(inst->builtin()), Primary};
  case Opcode::Dot:
    for (unsigned k = 0; k < 2; ++k) {
      const Instruction *axis = inst->operands[k], *v = inst->operands[1 - k];
      if (axis->op == Opcode::Input && !isLocal(axis))
        if (std::optional<unsigned> c = frameAxis(axis->builtin()))
          return {component(operand(v, Primary), *c), Primary};
    }
    break;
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
    if (!hasConditionalOperator()) // a call: its arguments need no parentheses
      return {selectText(condition(inst->operands[0]).text, arg(1), arg(2)), Primary};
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
    if (inst->op == Opcode::And || inst->op == Opcode::Or) {
      // Where && and || may not mix, an operand is a comparison or tighter,
      // or (on the left) the same operator.
      auto logicOperand = [&](const Instruction *x, bool left) {
        if (!logicalOperatorsNeedParentheses())
          return conditionOperand(x, left ? precedence : precedence + 1);
        Expr e = condition(x);
        bool fits = e.precedence >= Relational || (left && e.precedence == precedence);
        return fits ? e.text : "(" + e.text + ")";
      };
      return {logicOperand(a, true) + " " + spelling + " " + logicOperand(b, false), precedence};
    }
    // float op vec3 broadcasts in C-like shading languages: a splat, or a
    // vector constant with equal lanes, may print as its scalar, as long as
    // the other operand stays a vec3 so the result is still one.
    auto scalarForm = [&](const Instruction *x) -> const Instruction * {
      if (!scalarsBroadcastInArithmetic() || precedence < Additive || isLocal(x))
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
        return text[0] == '-' && minimum > Unary ? fmt::format(FMT_COMPILE("({})"), text) : text;
      }
      return operand(scalar, minimum);
    };
    // Left-associative: a right operand of equal precedence keeps its
    // parentheses, so evaluation order (and rounding) is the IR's.
    return {fmt::format(FMT_COMPILE("{} {} {}"), side(a, scalarA, precedence), spelling, side(b, scalarB, precedence + 1)),
            precedence};
  }
  std::vector<std::string> args;
  for (unsigned k = 0; k < inst->numOperands; ++k)
    args.push_back(arg(k));
  if (signCorrectPow_.contains(inst)) {
    // A constant whole exponent needs no helper: |x|^y, with x's sign for
    // an odd y; y = 0 is 1.
    if (auto y = inlineWholeExponent(inst)) {
      if (*y == 0)
        return {inst->type == Type::Float ? floatLiteral(1) : splat(floatLiteral(1)), Primary};
      std::string magnitude = operations_.spell(Opcode::Pow, {operations_.spell(Opcode::Abs, {args[0]}), args[1]});
      if (std::fmod(*y, 2) == 0)
        return {magnitude, Primary};
      return {operatorText(Opcode::Mul, operations_.spell(Opcode::Sign, {args[0]}), magnitude),
              operators_ ? int(Primary) : int(Multiplicative)};
    }
    return {helperName("brdf_pow", inst->type) + "(" + args[0] + ", " + args[1] + ")", Primary};
  }
  std::string helper = operations_.callsHelper(inst->op) ? operationHelperName(inst->op, inst->type) : "";
  return {operations_.spell(inst->op, args, inst->index, helper), Primary};
}

std::string CLikeEmitter::emitBody(const Function &f, const std::string &indent) {
  return emitStatements(f, indent, true);
}

std::string CLikeEmitter::emitBodyWithPartials(const Function &f, const std::string &indent,
                                               const std::function<std::string(size_t, const std::string &)> &assign) {
  assignPartial_ = &assign;
  std::string body = emitStatements(f, indent, true);
  assignPartial_ = nullptr;
  return body;
}

std::string CLikeEmitter::emitStatements(const Function &f, const std::string &indent, bool resultAsVec3) {
  // Uses by live instructions only: a dead value must not be printed (it
  // may read T or B, which a function whose result does not need the
  // frame does not take as arguments).
  InstructionMap<unsigned> uses = liveUseCounts(f), depth(f, 0);
  // Generated names (v0, v1, ...) keep clear of every name the source used.
  std::set<std::string> sourceNames, localNames;
  for (const auto &inst : f.body)
    if (!inst->name.empty())
      sourceNames.insert(legalIdentifier(inst->name));

  // A pow whose base the range analysis cannot keep >= 0, at an exponent
  // that may be whole (or 0 at a zero base), needs the language's
  // definition spelled out where the target's pow leaves it undefined.
  signCorrectPow_ = InstructionSet(f);
  if (powNeedsNonNegativeBase() && !printingHelper_) {
    InstructionMap<ValueRange> ranges = computeRanges(f);
    for (const Instruction *inst : f.body) {
      if (inst->op != Opcode::Pow || !uses[inst])
        continue;
      Interval base = ranges.at(inst->operands[0]).value, exponent = ranges.at(inst->operands[1]).value;
      bool fractionalExponent = exponent.isPoint() && std::floor(exponent.lo) != exponent.lo;
      bool negativeBase = base.lo < 0 && !fractionalExponent;
      bool zeroToZero = base.contains(0) && exponent.contains(0);
      if (negativeBase || zeroToZero)
        signCorrectPow_.insert(inst);
    }
  }
  InstructionSet selectSides(f);
  if (hasConditionalOperator() && conditionalEvaluatesOneSide())
    for (const Instruction *inst : f.body)
      if (inst->op == Opcode::Select && uses[inst])
        for (unsigned k : {1u, 2u})
          if (!isCheap(*inst->operands[k]))
            selectSides.insert(inst->operands[k]);
  std::string out;
  unsigned counter = 0;
  locals_ = InstructionMap<std::string>(f);
  for (const Instruction *inst : f.body) {
    unsigned n = uses[inst];
    if (n == 0 || isCheap(*inst)) {
      depth[inst] = 0;
      continue;
    }
    unsigned d = 1;
    for (unsigned k = 0; k < inst->numOperands; ++k)
      if (!isLocal(inst->operands[k]))
        d = std::max(d, depth[inst->operands[k]] + 1);
    depth[inst] = d;
    bool named = !inst->name.empty();
    if (n == 1 && !named && d <= kMaxInlineDepth && !selectSides.contains(inst))
      continue;
    // Print before naming it, so the value's own text does not refer to it.
    std::string value = print(inst).text;
    std::string name;
    if (named) {
      // A helper's names come from the target itself (helperVariable).
      std::string base = printingHelper_ ? inst->name : legalIdentifier(inst->name);
      name = base;
      for (unsigned k = 1; taken_.count(name) || localNames.count(name); ++k)
        name = fmt::format(FMT_COMPILE("{}_{}"), base, k);
    } else {
      do
        name = fmt::format(FMT_COMPILE("v{}"), counter++);
      while (taken_.count(name) || localNames.count(name) || sourceNames.count(name));
    }
    localNames.insert(name);
    locals_[inst] = name;
    fmt::format_to(std::back_inserter(out), FMT_COMPILE("{}{}{}\n"), indent, declareLocal(inst->type, name, value),
                   lineComment(inst->loc));
  }
  if (assignPartial_)
    for (size_t k = 0; k < f.partials.size(); ++k) {
      std::string value = print(f.partials[k].value).text;
      if (f.partials[k].value->type == Type::Float)
        value = splat(value);
      fmt::format_to(std::back_inserter(out), FMT_COMPILE("{}{}\n"), indent, (*assignPartial_)(k, value));
    }
  if (f.result) {
    std::string value = print(f.result).text;
    if (f.result->type == Type::Float && resultAsVec3)
      value = splat(value);
    fmt::format_to(std::back_inserter(out), FMT_COMPILE("{}return {};\n"), indent, value);
  }
  return out;
}

} // namespace brdf
