// Semantic analysis: names, types and the result rule of language.md,
// lowering the syntax tree to IR as it goes. Expressions are walked with an
// explicit stack, so a 120 000-term sum cannot overflow the native stack.
#include "Sema.h"
#include "brdf/IRBuilder.h"
#include "brdf/NumberFormat.h"
#include "brdf/Spelling.h"
#include <algorithm>
#include <cmath>
#include <numbers>
#include <cctype>
#include <unordered_map>
#include <unordered_set>

namespace brdf {

using ast::Node;
using ast::NodeKind;
using ast::Op;
using ast::Stmt;
using ast::StmtKind;

namespace {

// How a built-in function checks and lowers its arguments.
enum class Signature {
  Elementwise, // any mix of float and vec3, broadcast
  VecToFloat,  // dot, length
  VecToVec,    // normalize, cross, reflect
  Fresnel,     // (float or vec3, float)
  Rgb,         // three floats
  Luminance,   // vec3 -> float
  Square,      // sqr(x) = x * x
};

struct BuiltinFunction {
  std::string_view name;
  unsigned arity;
  Opcode op;
  Signature signature;
  std::string_view usage;
};

// How a callable opcode's arguments are checked: an elementwise row
// broadcasts; a special row has its own type rule (IRVerifier.cpp).
Signature signatureOf(Opcode op) {
  switch (op) {
  case Opcode::Dot: case Opcode::Length: return Signature::VecToFloat;
  case Opcode::Cross: case Opcode::Normalize: case Opcode::Reflect: return Signature::VecToVec;
  case Opcode::Fresnel: return Signature::Fresnel;
#define BRDF_Leaf_OPCODE(Enum, ...) case Opcode::Enum:
#define BRDF_Elementwise_OPCODE(Enum, ...) case Opcode::Enum:
#define BRDF_Logic_OPCODE(Enum, ...) case Opcode::Enum:
#include "brdf/Opcodes.def"
  case Opcode::Select: case Opcode::Splat: case Opcode::Extract: case Opcode::MakeVec3: case Opcode::Hemisphere:
    break;
  }
  return Signature::Elementwise;
}

// The language's functions: every opcode with a call in its row of
// Opcodes.def, and the few that are sugar over other operations.
const std::vector<BuiltinFunction> &builtinFunctions() {
  static const std::vector<BuiltinFunction> functions = [] {
    std::vector<BuiltinFunction> v;
    for (unsigned i = 0; i < kOpcodeCount; ++i)
      if (Opcode op = Opcode(i); !opcodeCallName(op).empty())
        v.push_back({opcodeCallName(op), opcodeOperandCount(op), op, signatureOf(op), opcodeCallUsage(op)});
    v.push_back({"sqr", 1, Opcode::Mul, Signature::Square, "sqr(x)"});
    v.push_back({"rgb", 3, Opcode::MakeVec3, Signature::Rgb, "rgb(r, g, b) with three floats"});
    v.push_back({"luminance", 1, Opcode::Dot, Signature::Luminance, "luminance(color) with a vec3"});
    return v;
  }();
  return functions;
}

const BuiltinFunction *findFunction(std::string_view name) {
  for (const BuiltinFunction &f : builtinFunctions())
    if (name == f.name)
      return &f;
  return nullptr;
}

// I O N H R in either case (the paper's grammar), T and B uppercase only.
std::optional<Builtin> builtinVector(std::string_view name) {
  if (name.size() != 1)
    return std::nullopt;
  char c = name[0];
  if (c == 'T' || c == 'B')
    return parseBuiltinName(name);
  if (c >= 'a' && c <= 'z')
    c = char(c - 'a' + 'A');
  if (c == 'T' || c == 'B')
    return std::nullopt;
  return parseBuiltinName(std::string_view(&c, 1));
}

// L and V, the light and view vectors of many papers, are ordinary names
// here (the seed paper's L is the light's intensity): the builtin each means
// when it is used as a vector, or null.
const char *lightOrViewVector(std::string_view name) {
  if (name == "L")
    return "I";
  if (name == "V")
    return "O";
  return nullptr;
}

// pi and e (language.md v1.2: e is Euler's number); nullopt for any other name.
std::optional<double> builtinConstant(std::string_view name) {
  if (name == "pi")
    return std::numbers::pi;
  if (name == "e")
    return std::numbers::e;
  return std::nullopt;
}

// Every builtin but N, I and O may be taken by a parameter or a variable
// (language.md v1.2): papers name parameters A, B, C, R, n, h.
bool isShadowableBuiltin(std::string_view name) {
  if (builtinConstant(name))
    return true;
  return builtinVector(name) && name != "N" && name != "I" && name != "O";
}

// What a taken builtin name still means, for the shadowing warning's note.
std::string stillAvailableAs(std::string_view name) {
  if (name == "pi")
    return "'\xCF\x80' is the same name; the constant is still acos(-1)";
  if (name == "e")
    return "Euler's number is still exp(1)";
  char upper = name[0] >= 'a' && name[0] <= 'z' ? char(name[0] - 'a' + 'A') : name[0];
  if (upper != name[0])
    return std::string("the vector is still '") + upper + "'";
  switch (upper) {
  case 'H': return "the half vector is still normalize(I + O)";
  case 'R': return "the mirror direction is still reflect(-I, N)";
  case 'T': return "the tangent has no other name; v[0] is still a direction's tangent component";
  case 'B': return "the bitangent has no other name; v[1] is still a direction's bitangent component";
  default: return "";
  }
}

// theta_i, θh, cos_theta_o, phi_d...: the angles papers name, written
// with the builtins; "" for any other name.
std::string angleSpelling(const std::string &name) {
  std::string s;
  for (size_t i = 0; i < name.size(); ++i) {
    if (name.compare(i, 2, "\xCE\xB8") == 0) { // θ
      s += "theta";
      ++i;
    } else if (name.compare(i, 2, "\xCF\x86") == 0 || name.compare(i, 2, "\xCF\x95") == 0) { // φ ϕ
      s += "phi";
      ++i;
    } else if (name[i] != '_') {
      s += char(std::tolower((unsigned char)name[i]));
    }
  }
  bool cosine = s.rfind("cos", 0) == 0;
  if (cosine)
    s = s.substr(3);
  struct Angle {
    const char *suffix, *theta, *phi;
  };
  static const Angle kAngles[] = {
      {"i", "acos(dot(N, I))", "atan2(dot(I, B), dot(I, T))"}, {"l", "acos(dot(N, I))", "atan2(dot(I, B), dot(I, T))"},
      {"o", "acos(dot(N, O))", "atan2(dot(O, B), dot(O, T))"}, {"v", "acos(dot(N, O))", "atan2(dot(O, B), dot(O, T))"},
      {"r", "acos(dot(N, O))", "atan2(dot(O, B), dot(O, T))"}, {"h", "acos(dot(N, H))", "atan2(dot(H, B), dot(H, T))"},
      {"d", "acos(dot(I, H))", ""},
  };
  for (const Angle &a : kAngles) {
    if (s == std::string("theta") + a.suffix)
      return cosine ? std::string(a.theta).substr(5, std::string(a.theta).size() - 6) : a.theta;
    if (!cosine && *a.phi && s == std::string("phi") + a.suffix)
      return a.phi;
  }
  return "";
}

// The text of a `#` or `//` comment on a declaration's line (language.md
// v1.1: a parameter's documentation), trimmed; "" when there is none.
std::string trailingComment(std::string_view line) {
  size_t hash = line.find('#'), slashes = line.find("//");
  size_t at = std::min(hash, slashes);
  if (at == std::string_view::npos)
    return "";
  std::string_view text = line.substr(at + (at == hash ? 1 : 2));
  while (!text.empty() && std::isspace((unsigned char)text.front()))
    text.remove_prefix(1);
  while (!text.empty() && std::isspace((unsigned char)text.back()))
    text.remove_suffix(1);
  return std::string(text);
}

std::string plural(unsigned n, const char *word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

} // namespace

const std::vector<std::string> &builtinFunctionNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const BuiltinFunction &f : builtinFunctions())
      v.push_back(std::string(f.name));
    return v;
  }();
  return names;
}

Sema::Sema(const ast::Program &program, const SourceBuffer &source, DiagnosticEngine &diags,
           Function &function)
    : program_(program), source_(source), diags_(diags), f_(function), builder_(function),
      nodeValues_(program.nodes.size(), nullptr) {}

std::string_view Sema::sourceText(const Node &n) const {
  if (n.range.begin.line != n.range.end.line || n.range.end.column <= n.range.begin.column)
    return {};
  std::string_view line = source_.lineText(n.range.begin.line);
  size_t begin = n.range.begin.column - 1, length = n.range.end.column - n.range.begin.column;
  return begin + length <= line.size() ? line.substr(begin, length) : std::string_view();
}

std::string Sema::describe(int node) const {
  std::string_view text = sourceText(program_.nodes[node]);
  if (!text.empty() && text.size() <= 32)
    return "'" + std::string(text) + "'";
  return "this operand";
}

bool Sema::checkNewName(const std::string &name, SourceRange where, const char *what) {
  bool mayShadow = std::string_view(what) == "parameter name" || std::string_view(what) == "variable";
  if (mayShadow && isShadowableBuiltin(name)) {
    // Phong's exponent n, Hapke's h, Löw's A B C: the declaration wins from
    // here on, with a word (language.md v1.2).
    if (shadowedAliases_.insert(name).second) {
      bool constant = builtinConstant(name).has_value();
      auto &d = diags_.warning(Warning::ShadowBuiltin, where,
                               "'" + name + "' names this " + (what[0] == 'p' ? "parameter" : "variable") +
                                   " from here on, not the builtin " + (constant ? "constant" : "vector"));
      DiagnosticEngine::addNote(d, where, stillAvailableAs(name));
    }
    return true;
  }
  if (shadowedAliases_.count(name))
    return true;
  if (builtinVector(name) || builtinConstant(name)) {
    auto &d = diags_.error(where, "cannot use the builtin " + std::string(builtinConstant(name) ? "constant" : "vector") +
                                      " '" + name + "' as a " + what);
    DiagnosticEngine::addNote(d, where, mayShadow ? "N, I and O are the shading frame's vectors and cannot be rebound; choose another name"
                                                  : "a function's parameter cannot take a builtin's name; "
                                                    "choose another name");
    return false;
  }
  if (findFunction(name)) {
    diags_.error(where, "'" + name + "' is a built-in function and cannot be used as a " + what);
    return false;
  }
  return true;
}

void Sema::run(const FrontendOptions &options) {
  f_.name = options.defaultName;
  maxExpandedOperations_ = options.maxExpandedOperations;
  const Stmt *firstStatement = nullptr;
  const Stmt *last = nullptr;
  Instruction *lastValue = nullptr;
  bool seenName = false;
  for (const Stmt &s : program_.stmts) {
    if (diags_.tooManyErrors())
      break;
    if (linesToSkip_ && linesToSkip_->count(s.range.begin.line))
      continue;
    if (s.kind == StmtKind::Directive) {
      if (firstStatement) {
        auto &d = diags_.error(s.nameRange, "the directive '@" + s.name +
                                                "' must come before the first statement");
        DiagnosticEngine::addNote(d, firstStatement->range, "the first statement is here");
        continue;
      }
      if (s.name == "name") {
        if (!s.hasText)
          diags_.error(s.nameRange, "'@name' needs the BRDF's name as a string, as in '@name \"Blinn-Phong\"'");
        else if (seenName)
          diags_.error(s.nameRange, "the BRDF is named twice");
        else
          f_.name = s.text;
        seenName = true;
      } else if (s.name == "cosine") {
        if (s.hasText)
          diags_.error(s.range, "'@cosine' takes no argument");
        f_.cosineIncluded = true;
      } else if (s.name == "allow") {
        allowWarnings(s);
      } else if (s.name == "hemisphere") {
        if (s.hasText || !s.functionParams.empty())
          diags_.error(s.range, "'@hemisphere' takes no argument");
        hemisphere_ = true;
      } else {
        auto &d = diags_.error(s.nameRange, "unknown directive '@" + s.name + "'");
        std::string near = closestMatch(s.name, {"name", "cosine", "allow", "hemisphere"});
        DiagnosticEngine::addNote(d, s.nameRange, near.empty() ? "the directives are @name, @cosine, @hemisphere and @allow"
                                                               : "did you mean '@" + near + "'?");
      }
      continue;
    }
    if (!firstStatement)
      firstStatement = &s;
    last = &s;
    lastValue = nullptr;
    switch (s.kind) {
    case StmtKind::Param: declareParam(s); break;
    case StmtKind::FunctionDef: defineFunction(s); break;
    case StmtKind::Assign: lastValue = assign(s); break;
    case StmtKind::Expression:
      builder_.setLocation(program_.nodes[s.expr].range.begin);
      lastValue = lower(s.expr, nullptr);
      break;
    case StmtKind::Directive: break;
    }
  }
  if (diags_.tooManyErrors()) {
    diags_.error(SourceRange(), "too many errors; stopping");
    return;
  }
  if (linesToSkip_ && !linesToSkip_->empty())
    return; // the program's last statement may be among the skipped ones
  if (!last) {
    if (!diags_.hasErrors())
      diags_.error(SourceLocation{1, 1}, "the program has no formula: write the BRDF as an "
                                         "expression, such as 'max(0, dot(N, I))'");
    return;
  }
  if (last->kind == StmtKind::Param || last->kind == StmtKind::FunctionDef) {
    diags_.error(last->range, "the program must end with an expression or an assignment: its "
                              "value is the BRDF");
    return;
  }
  if (lastValue) {
    if (hemisphere_) {
      // @hemisphere (language.md v1.2): 0 wherever N.I <= 0 or N.O <= 0,
      // part of the formula, so every target and the interpreter agree.
      // One operation, which every target expands to a select, so that the
      // range analysis can take both cosines positive under it.
      builder_.setLocation(last->range.begin);
      Instruction *n = builder_.input(Builtin::N);
      Instruction *cosI = builder_.create(Opcode::Dot, Type::Float, {n, builder_.input(Builtin::I)});
      Instruction *cosO = builder_.create(Opcode::Dot, Type::Float, {n, builder_.input(Builtin::O)});
      lastValue = builder_.create(Opcode::Hemisphere, lastValue->type, {lastValue, cosI, cosO});
    }
    f_.result = lastValue;
    f_.resultLoc = last->range.begin;
  }
}

void Sema::allowWarnings(const Stmt &s) {
  if (s.functionParams.empty()) {
    diags_.error(s.nameRange, "'@allow' needs the names of the warnings the file means, as in "
                              "'@allow shadow-builtin'");
    return;
  }
  std::vector<std::string> names;
  for (const WarningInfo &info : allWarnings())
    names.push_back(info.name);
  for (size_t i = 0; i < s.functionParams.size(); ++i) {
    const std::string &name = s.functionParams[i];
    SourceRange where = i < s.functionParamRanges.size() ? s.functionParamRanges[i] : s.nameRange;
    std::string bare = name.rfind("-W", 0) == 0 ? name.substr(2) : name;
    if (std::optional<Warning> w = findWarning(bare)) {
      diags_.allow(*w);
      continue;
    }
    auto &d = diags_.error(where, "unknown warning '" + name + "' in '@allow'");
    if (std::string near = closestMatch(bare, names); !near.empty()) {
      DiagnosticEngine::addNote(d, where, "did you mean '" + near + "'?");
      DiagnosticEngine::addFixIt(d, where, near);
    }
  }
}

std::optional<Sema::Constant> Sema::evaluateConstant(int node, unsigned depth) {
  const Node &n = program_.nodes[node];
  if (depth > 64) {
    diags_.error(n.range, "this constant expression is nested too deeply");
    return std::nullopt;
  }
  auto fail = [&]() -> std::optional<Constant> {
    diags_.error(n.range, "a parameter's default and range must be constants (numbers, pi, "
                          "true, false, rgb(r, g, b) and arithmetic on them)");
    return std::nullopt;
  };
  switch (n.kind) {
  case NodeKind::Number:
  case NodeKind::Bool:
    return Constant{Type::Float, {n.number, n.number, n.number}};
  case NodeKind::Name: {
    std::optional<double> c = builtinConstant(n.name);
    if (!c || shadowedAliases_.count(n.name))
      return fail();
    return Constant{Type::Float, {*c, *c, *c}};
  }
  case NodeKind::Unary: {
    if (n.op != Op::Neg)
      return fail();
    auto v = evaluateConstant(n.children[0], depth + 1);
    if (!v)
      return v;
    for (double &x : v->value)
      x = -x;
    return v;
  }
  case NodeKind::Binary: {
    if (n.op != Op::Add && n.op != Op::Sub && n.op != Op::Mul && n.op != Op::Div)
      return fail();
    auto a = evaluateConstant(n.children[0], depth + 1);
    auto b = a ? evaluateConstant(n.children[1], depth + 1) : std::nullopt;
    if (!b)
      return b;
    Constant r{a->type == Type::Vec3 || b->type == Type::Vec3 ? Type::Vec3 : Type::Float, {}};
    for (int k = 0; k < 3; ++k) {
      double x = a->value[k], y = b->value[k];
      r.value[k] = n.op == Op::Add ? x + y : n.op == Op::Sub ? x - y : n.op == Op::Mul ? x * y : x / y;
    }
    return r;
  }
  case NodeKind::Call: {
    if (n.name != "rgb")
      return fail();
    if (n.children.size() != 3) {
      diags_.error(n.range, "'rgb' takes 3 arguments (red, green, blue), but " +
                                std::to_string(n.children.size()) + (n.children.size() == 1 ? " was" : " were") +
                                " given");
      return std::nullopt;
    }
    Constant r{Type::Vec3, {}};
    for (int k = 0; k < 3; ++k) {
      auto c = evaluateConstant(n.children[k], depth + 1);
      if (!c)
        return c;
      if (c->type != Type::Float) {
        diags_.error(program_.nodes[n.children[k]].range, "each argument of 'rgb' is a float");
        return std::nullopt;
      }
      r.value[k] = c->value[0];
    }
    return r;
  }
  default:
    return fail();
  }
}

void Sema::declareParam(const Stmt &s) {
  // A declaration that fails still claims its name, so later uses do not
  // cascade into "not defined" warnings.
  struct ClaimOnFailure {
    Sema &sema;
    const Stmt &s;
    size_t paramsBefore;
    ~ClaimOnFailure() {
      if (sema.f_.params.size() == paramsBefore)
        sema.failedNames_.insert(s.name);
    }
  } claim{*this, s, f_.params.size()};
  if (!checkNewName(s.name, s.nameRange, "parameter name"))
    return;
  int existing = paramIndexOf(s.name);
  if (existing >= 0) {
    const Parameter &p = f_.params[size_t(existing)];
    auto &d = diags_.error(s.nameRange, p.implicit ? "parameter '" + s.name + "' is declared after its first use"
                                                   : "parameter '" + s.name + "' is declared twice");
    DiagnosticEngine::addNote(d, p.loc, p.implicit ? "it was first used here, which made it an implicit parameter"
                                                   : "first declared here");
    return;
  }
  if (auto it = scope_.find(s.name); it != scope_.end()) {
    auto &d = diags_.error(s.nameRange, "'" + s.name + "' is already a variable; a parameter needs a new name");
    DiagnosticEngine::addNote(d, it->second.where, "'" + s.name + "' is bound here");
    return;
  }
  Parameter p;
  p.name = s.name;
  p.loc = s.nameRange.begin;
  p.doc = trailingComment(source_.lineText(s.range.begin.line));
  if (s.typeName == "color")
    p.kind = ParamKind::Color;
  else if (s.typeName == "bool")
    p.kind = ParamKind::Bool;
  else if (!s.typeName.empty() && s.typeName != "float") {
    diags_.error(s.typeRange, "unknown parameter type '" + s.typeName +
                                  "'; the types are float (the default), color and bool");
    return;
  }
  auto def = evaluateConstant(s.expr, 0);
  if (!def)
    return;
  SourceRange defRange = program_.nodes[s.expr].range;
  if (p.kind == ParamKind::Color) {
    p.defaultValue = def->value; // a float default is a grey
  } else if (def->type == Type::Vec3) {
    diags_.error(defRange, "the default of a float parameter must be a number; for a colour write "
                           "'param " + s.name + ": color = rgb(r, g, b)'");
    return;
  } else {
    p.defaultValue = {def->value[0], def->value[0], def->value[0]};
  }
  if (p.kind == ParamKind::Bool && p.defaultValue[0] != 0 && p.defaultValue[0] != 1) {
    diags_.error(defRange, "the default of a bool parameter is true or false");
    return;
  }
  for (double v : p.defaultValue)
    if (!std::isfinite(v)) {
      diags_.error(defRange, "the default is not a finite number");
      return;
    }
  if (s.rangeMin >= 0) {
    if (p.kind == ParamKind::Bool) {
      diags_.error(program_.nodes[s.rangeMin].range, "a bool parameter takes no range");
      return;
    }
    auto lo = evaluateConstant(s.rangeMin, 0);
    auto hi = lo ? evaluateConstant(s.rangeMax, 0) : std::nullopt;
    if (!hi)
      return;
    SourceRange rangeRange{program_.nodes[s.rangeMin].range.begin, program_.nodes[s.rangeMax].range.end};
    if (lo->type != Type::Float || hi->type != Type::Float) {
      diags_.error(rangeRange, "a range's ends are numbers");
      return;
    }
    double a = lo->value[0], b = hi->value[0];
    if (!std::isfinite(a) || !std::isfinite(b)) {
      diags_.error(rangeRange, "a range's ends are finite numbers; [" + formatShortest(a) + ", " + formatShortest(b) +
                                   "] is not (leave the range out for an unbounded parameter)");
      return;
    }
    if (!(a <= b)) {
      diags_.error(rangeRange, "the range [" + formatShortest(a) + ", " + formatShortest(b) +
                                   "] is empty: its minimum is greater than its maximum");
      return;
    }
    unsigned components = p.kind == ParamKind::Color ? 3 : 1;
    for (unsigned k = 0; k < components; ++k)
      if (p.defaultValue[k] < a || p.defaultValue[k] > b) {
        diags_.error(defRange, "the default " + formatShortest(p.defaultValue[k]) + " is outside the range [" +
                                   formatShortest(a) + ", " + formatShortest(b) + "]");
        return;
      }
    p.range = std::make_pair(a, b);
  }
  paramIndex_[p.name] = unsigned(f_.params.size());
  f_.params.push_back(std::move(p));
}

void Sema::defineFunction(const Stmt &s) {
  if (!checkNewName(s.name, s.nameRange, "function name"))
    return;
  if (auto it = functionsByName_.find(s.name); it != functionsByName_.end()) {
    auto &d = diags_.error(s.nameRange, "function '" + s.name + "' is defined twice");
    DiagnosticEngine::addNote(d, functions_[it->second].stmt->nameRange, "first defined here");
    return;
  }
  if (scope_.count(s.name) || paramIndexOf(s.name) >= 0) {
    diags_.error(s.nameRange, "'" + s.name + "' is already a variable or parameter; a function needs a new name");
    return;
  }
  for (size_t i = 0; i < s.functionParams.size(); ++i) {
    if (!checkNewName(s.functionParams[i], s.functionParamRanges[i], "function parameter"))
      return;
    for (size_t j = 0; j < i; ++j)
      if (s.functionParams[j] == s.functionParams[i]) {
        diags_.error(s.functionParamRanges[i], "parameter '" + s.functionParams[i] + "' appears twice");
        return;
      }
  }
  functionsByName_[s.name] = functions_.size();
  functions_.push_back(UserFunction{&s, scope_});
}

Instruction *Sema::assign(const Stmt &s) {
  failedNames_.insert(s.name); // until the value is bound below
  if (!checkNewName(s.name, s.nameRange, "variable"))
    return nullptr;
  if (int p = paramIndexOf(s.name); p >= 0) {
    const Parameter &param = f_.params[size_t(p)];
    auto &d = diags_.error(s.nameRange, "cannot assign to parameter '" + s.name +
                                            "'; the engine sets parameters (bind a new name instead)");
    DiagnosticEngine::addNote(d, param.loc, param.implicit ? "it became an implicit parameter when first used here"
                                                           : "it is declared here");
    return nullptr;
  }
  if (functionsByName_.count(s.name)) {
    diags_.error(s.nameRange, "'" + s.name + "' is a function; a variable needs another name");
    return nullptr;
  }
  builder_.setLocation(s.nameRange.begin);
  Instruction *value = lower(s.expr, nullptr);
  if (!value)
    return nullptr;
  if (value->name.empty())
    value->name = s.name;
  scope_[s.name] = Binding{value, s.nameRange};
  failedNames_.erase(s.name);
  return value;
}

Instruction *Sema::resolveName(const Node &n, const Locals *locals) {
  if (auto b = builtinVector(n.name); b && !shadowedAliases_.count(n.name))
    return builder_.input(*b);
  if (auto c = builtinConstant(n.name); c && !shadowedAliases_.count(n.name))
    return builder_.constFloat(*c);
  if (locals)
    if (auto it = locals->values.find(n.name); it != locals->values.end())
      return it->second;
  const Scope &scope = locals ? *locals->captured : scope_;
  if (auto it = scope.find(n.name); it != scope.end())
    return it->second.value;
  if (auto p = paramIndex_.find(n.name); p != paramIndex_.end())
    return builder_.param(p->second);
  if (failedNames_.count(n.name))
    return nullptr; // its definition already failed with an error
  if (findFunction(n.name) || functionsByName_.count(n.name)) {
    diags_.error(n.range, "'" + n.name + "' is a function; call it with arguments, as in '" + n.name + "(...)'");
    return nullptr;
  }
  // Paper compatibility: an unknown name is an implicit float parameter.
  if (!quietImplicitParams_) {
    std::string near = suggestionsLeft_ ? suggest(n.name, suggestionCandidates(locals)) : "";
    auto &d = diags_.warning(Warning::ImplicitParameter, n.range,
                             "'" + n.name + "' is not defined; it becomes a parameter with default 1");
    if (std::string angle = angleSpelling(n.name); !angle.empty())
      DiagnosticEngine::addNote(d, n.range, "there are no angle builtins: the angle is '" + angle +
                                                "' (the builtins are the vectors I, O, N, H, R, T, B)");
    else if (!near.empty()) {
      DiagnosticEngine::addNote(d, n.range, "did you mean '" + near + "'?");
      DiagnosticEngine::addFixIt(d, n.range, near);
    } else
      DiagnosticEngine::addNote(d, n.range, "declare it to set its default and range: 'param " + n.name + " = 1'");
  }
  Parameter p;
  p.name = n.name;
  p.implicit = true;
  p.loc = n.range.begin;
  paramIndex_[p.name] = unsigned(f_.params.size());
  f_.params.push_back(p);
  return builder_.param(unsigned(f_.params.size() - 1));
}

std::vector<std::string> Sema::suggestionCandidates(const Locals *locals) const {
  const Scope &scope = locals ? *locals->captured : scope_;
  std::vector<std::string> candidates;
  for (const auto &[name, binding] : scope)
    candidates.push_back(name);
  for (const Parameter &p : f_.params)
    candidates.push_back(p.name);
  if (locals)
    for (const auto &[name, value] : locals->values)
      candidates.push_back(name);
  return candidates;
}

std::string Sema::suggest(const std::string &name, const std::vector<std::string> &candidates) {
  --suggestionsLeft_;
  return closestMatch(name, candidates);
}

bool Sema::expectType(int node, Type want, const std::string &context) {
  Instruction *v = nodeValues_[size_t(node)];
  if (v->type == want)
    return true;
  if (want == Type::Vec3 && reportLightOrViewAsVector(node))
    return false;
  diags_.error(program_.nodes[node].range, context + " needs a " + typeName(want) + ", but " + describe(node) +
                                               " is a " + typeName(v->type));
  return false;
}

bool Sema::reportLightOrViewAsVector(int node) {
  // The names L and V in the operand (a few dozen nodes at most) that
  // became implicit float parameters.
  std::vector<int> pending{node}, found;
  for (unsigned visited = 0; !pending.empty() && visited < 64; ++visited) {
    int at = pending.back();
    pending.pop_back();
    const Node &n = program_.nodes[size_t(at)];
    Instruction *value = nodeValues_[size_t(at)];
    if (n.kind == NodeKind::Name && lightOrViewVector(n.name) && value && value->op == Opcode::Param &&
        f_.params[value->index].implicit)
      found.push_back(at);
    if (n.kind != NodeKind::Shared)
      for (int child : n.children)
        pending.push_back(child);
  }
  if (found.empty())
    return false;
  std::sort(found.begin(), found.end(), [&](int a, int b) {
    const SourceLocation &x = program_.nodes[size_t(a)].range.begin, &y = program_.nodes[size_t(b)].range.begin;
    return std::make_pair(x.line, x.column) < std::make_pair(y.line, y.column);
  });
  const Node &first = program_.nodes[size_t(found.front())];
  const char *vector = lightOrViewVector(first.name);
  auto &d = diags_.error(first.range, "'" + first.name + "' is used as a vector, but it is not defined: the " +
                                          (vector[0] == 'I' ? "light" : "view") + " direction is '" + vector + "'");
  DiagnosticEngine::addNote(d, first.range, "the builtins are I (toward the light), O (toward the observer), N, "
                                            "H, R, T, B; an undeclared 'L' or 'V' is a float parameter");
  for (int at : found) {
    const Node &n = program_.nodes[size_t(at)];
    DiagnosticEngine::addFixIt(d, n.range, lightOrViewVector(n.name));
  }
  return true;
}

bool Sema::isDirectionValued(Instruction *value) {
  // By definition order, so every operand is decided before its users: a
  // vec3 is direction-valued when it is a builtin vector, or an operation
  // on direction-valued vectors and floats (a colour anywhere makes it a
  // colour).
  directionValued_.resize(f_.instructionLimit(), -1);
  for (Instruction *inst : f_.body) {
    signed char &known = directionValued_[inst->id];
    if (known >= 0)
      continue;
    bool direction = false;
    if (inst->type == Type::Vec3) {
      switch (inst->op) {
      case Opcode::Input: direction = true; break;
      case Opcode::Const:
      case Opcode::Param:
      case Opcode::MakeVec3:
      case Opcode::Splat: direction = false; break;
      default: {
        bool anyDirection = false, anyColour = false;
        for (unsigned k = 0; k < inst->numOperands; ++k) {
          Instruction *o = inst->operand(k);
          if (o->type != Type::Vec3 || o->op == Opcode::Splat)
            continue;
          (directionValued_[o->id] == 1 ? anyDirection : anyColour) = true;
        }
        direction = anyDirection && !anyColour;
      }
      }
    }
    known = direction ? 1 : 0;
  }
  return value->id < directionValued_.size() && directionValued_[value->id] == 1;
}

Instruction *Sema::lowerPower(const Node &power, int baseNode, int exponentNode) {
  Instruction *base = nodeValues_[size_t(baseNode)], *exponent = nodeValues_[size_t(exponentNode)];
  const Node &b = program_.nodes[size_t(baseNode)];
  // e^x is exp(x), exactly (language.md v1.2).
  if (b.kind == NodeKind::Name && b.name == "e" && base->op == Opcode::Const && base->constant[0] == std::numbers::e)
    return builder_.elementwise(Opcode::Exp, {exponent});
  if (base->type == Type::Vec3 && isDirectionValued(base)) {
    auto text = [&](const Node &n) {
      std::string_view t = sourceText(n);
      if (n.parenthesized && t.size() >= 2 && t.front() == '(' && t.back() == ')')
        t = t.substr(1, t.size() - 2);
      return std::string(t);
    };
    std::optional<double> k = uniformConstantValue(exponent);
    std::string v = text(b), kText = k ? formatShortest(*k) : text(program_.nodes[size_t(exponentNode)]);
    auto &d = diags_.warning(Warning::DirectionPower, power.range,
                             "a direction raised to a power is component-wise (each of x, y, z to the power), "
                             "which is almost never what a paper's (L + V)\xC2\xB2 means");
    if (!v.empty() && k && *k == 2) {
      DiagnosticEngine::addNote(d, power.range, "for the squared length, write 'dot(" + v + ", " + v + ")'");
      if (power.range.begin.line == power.range.end.line)
        DiagnosticEngine::addFixIt(d, power.range, "dot(" + v + ", " + v + ")");
    } else if (!v.empty() && !kText.empty()) {
      DiagnosticEngine::addNote(d, power.range, "for a power of the length, write 'pow(length(" + v + "), " + kText + ")'");
      if (power.range.begin.line == power.range.end.line)
        DiagnosticEngine::addFixIt(d, power.range, "pow(length(" + v + "), " + kText + ")");
    }
  }
  return builder_.elementwise(Opcode::Pow, {base, exponent});
}

Instruction *Sema::lowerCall(const Node &n) {
  const std::vector<int> &args = n.children;
  if (auto it = functionsByName_.find(n.name); it != functionsByName_.end())
    return expandUserFunction(n, it->second);
  const BuiltinFunction *fn = findFunction(n.name);
  SourceRange nameRange{n.opLoc, {n.opLoc.line, uint32_t(n.opLoc.column + n.name.size())}};
  if (!fn) {
    auto &d = diags_.error(nameRange, "unknown function '" + n.name + "'");
    static const std::unordered_set<std::string> vectorConstructors = {"vec3", "float3", "vec", "colour",
                                                                       "make_float3", "Vec3", "RGB", "Color"};
    std::string near;
    if (suggestionsLeft_ && !vectorConstructors.count(n.name)) {
      std::vector<std::string> candidates = builtinFunctionNames();
      for (const auto &[name, index] : functionsByName_)
        candidates.push_back(name);
      near = suggest(n.name, candidates);
    }
    if (vectorConstructors.count(n.name))
      DiagnosticEngine::addNote(d, nameRange, "a vector or colour is built with 'rgb(x, y, z)'");
    else if (!near.empty()) {
      DiagnosticEngine::addNote(d, nameRange, "did you mean '" + near + "'?");
      DiagnosticEngine::addFixIt(d, nameRange, near);
    }
    return nullptr;
  }
  if (args.size() != fn->arity) {
    auto &d = diags_.error(n.range, "'" + n.name + "' takes " + plural(fn->arity, "argument") + ", but " +
                                        std::to_string(args.size()) + (args.size() == 1 ? " was" : " were") +
                                        " given");
    DiagnosticEngine::addNote(d, nameRange, "usage: " + std::string(fn->usage));
    return nullptr;
  }
  std::vector<Instruction *> v;
  for (int a : args)
    v.push_back(nodeValues_[size_t(a)]);
  std::string context = "'" + n.name + "'";
  builder_.setLocation(n.opLoc);
  switch (fn->signature) {
  case Signature::Elementwise:
    if (fn->op == Opcode::Pow)
      return lowerPower(n, args[0], args[1]);
    if (fn->arity == 1)
      return builder_.elementwise(fn->op, {v[0]});
    if (fn->arity == 2)
      return builder_.elementwise(fn->op, {v[0], v[1]});
    return builder_.elementwise(fn->op, {v[0], v[1], v[2]});
  case Signature::Square:
    return builder_.elementwise(Opcode::Mul, {v[0], v[0]});
  case Signature::VecToFloat:
  case Signature::VecToVec: {
    bool ok = true;
    for (int a : args)
      ok &= expectType(a, Type::Vec3, context);
    if (!ok)
      return nullptr;
    Type result = fn->signature == Signature::VecToFloat ? Type::Float : Type::Vec3;
    if (fn->arity == 1)
      return builder_.create(fn->op, result, {v[0]});
    return builder_.create(fn->op, result, {v[0], v[1]});
  }
  case Signature::Fresnel:
    if (!expectType(args[1], Type::Float, "the cosine argument of 'fresnel'"))
      return nullptr;
    return builder_.create(Opcode::Fresnel, v[0]->type, {v[0], v[1]});
  case Signature::Rgb: {
    bool ok = true;
    for (int a : args)
      ok &= expectType(a, Type::Float, context);
    if (!ok)
      return nullptr;
    return builder_.create(Opcode::MakeVec3, Type::Vec3, {v[0], v[1], v[2]});
  }
  case Signature::Luminance: {
    if (!expectType(args[0], Type::Vec3, context))
      return nullptr;
    // Rec. 709 luma weights, as language.md fixes.
    Instruction *weights = builder_.constVec3(0.2126, 0.7152, 0.0722);
    return builder_.create(Opcode::Dot, Type::Float, {v[0], weights});
  }
  }
  return nullptr;
}

Instruction *Sema::expandUserFunction(const Node &call, size_t index) {
  const UserFunction &fn = functions_[index];
  for (size_t active : expansionStack_)
    if (active == index) {
      auto &d = diags_.error(call.range, "function '" + call.name + "' calls itself; recursion is not allowed");
      DiagnosticEngine::addNote(d, fn.stmt->nameRange, "'" + call.name + "' is defined here");
      return nullptr;
    }
  if (call.children.size() != fn.stmt->functionParams.size()) {
    auto &d = diags_.error(call.range, "'" + call.name + "' takes " +
                                           plural(unsigned(fn.stmt->functionParams.size()), "argument") +
                                           ", but " + std::to_string(call.children.size()) +
                                           (call.children.size() == 1 ? " was" : " were") + " given");
    DiagnosticEngine::addNote(d, fn.stmt->nameRange, "'" + call.name + "' is defined here");
    return nullptr;
  }
  if (expansionStack_.size() >= 256) {
    diags_.error(call.range, "user function calls are nested more than 256 deep");
    return nullptr;
  }
  if (expandedOperations_ > maxExpandedOperations_) {
    if (!expansionLimitReported_) {
      auto &d = diags_.error(call.range, "expanding the user functions makes more than " +
                                             std::to_string(maxExpandedOperations_) +
                                             " operations (each call is a copy of the function's body)");
      DiagnosticEngine::addNote(d, fn.stmt->nameRange,
                                "'" + call.name + "' is defined here; compute a value once and reuse it");
    }
    expansionLimitReported_ = true;
    return nullptr;
  }
  Locals locals;
  locals.captured = &fn.captured;
  for (size_t i = 0; i < call.children.size(); ++i)
    locals.values[fn.stmt->functionParams[i]] = nodeValues_[size_t(call.children[i])];
  expansionStack_.push_back(index);
  unsigned errorsBefore = diags_.errorCount();
  SourceLocation saved = builder_.location();
  Instruction *result = lower(fn.stmt->expr, &locals);
  builder_.setLocation(saved);
  expansionStack_.pop_back();
  if (diags_.errorCount() > errorsBefore && !diags_.diagnostics().empty()) {
    // The chain of calls, as clang's template backtrace: the innermost
    // and outermost five, and a count of those in between.
    Diagnostic &last = const_cast<Diagnostic &>(diags_.diagnostics().back());
    size_t added = 0, outer = expansionStack_.size();
    for (const Diagnostic &note : last.notes)
      added += note.message.rfind("in this call to", 0) == 0;
    if (added == 0)
      skippedCallNotes_ = 0;
    if (added < 5 || outer < 5) {
      if (skippedCallNotes_ > 0)
        DiagnosticEngine::addNote(last, call.range,
                                  "(" + std::to_string(skippedCallNotes_) + " more calls in between)");
      skippedCallNotes_ = 0;
      DiagnosticEngine::addNote(last, call.range, "in this call to '" + call.name + "'");
    } else {
      ++skippedCallNotes_;
    }
  }
  return result;
}

Instruction *Sema::lower(int root, const Locals *locals) {
  struct Frame {
    int node;
    bool childrenDone;
  };
  std::vector<Frame> stack{{root, false}};
  while (!stack.empty()) {
    Frame &top = stack.back();
    const Node &n = program_.nodes[size_t(top.node)];
    if (!top.childrenDone) {
      top.childrenDone = true;
      int index = top.node;
      // Push children in reverse so they are lowered left to right; an
      // index's component is a constant, never lowered.
      size_t count = n.kind == NodeKind::Index ? 1 : n.kind == NodeKind::Shared ? 0 : n.children.size();
      for (size_t i = count; i-- > 0;)
        stack.push_back({program_.nodes[size_t(index)].children[i], false});
      continue;
    }
    int index = top.node;
    stack.pop_back();
    if (locals)
      ++expandedOperations_;
    nodeValues_[size_t(index)] = finishNode(index, locals);
  }
  return nodeValues_[size_t(root)];
}

Instruction *Sema::finishNode(int index, const Locals *locals) {
  const Node &n = program_.nodes[size_t(index)];
  if (n.kind == NodeKind::Shared)
    return nodeValues_[size_t(n.children[0])]; // computed once, by its first comparison
  size_t lowered = n.kind == NodeKind::Index ? 1 : n.children.size();
  for (size_t i = 0; i < lowered; ++i)
    if (!nodeValues_[size_t(n.children[i])])
      return nullptr; // already diagnosed
  auto child = [&](size_t i) { return nodeValues_[size_t(n.children[i])]; };
  builder_.setLocation(n.opLoc);
  switch (n.kind) {
  case NodeKind::Number:
  case NodeKind::Bool:
    return builder_.constFloat(n.number);
  case NodeKind::Magnitude:
    // |x| as papers write it: abs of a float, the length of a vector.
    if (child(0)->type == Type::Vec3)
      return builder_.create(Opcode::Length, Type::Float, {child(0)});
    return builder_.elementwise(Opcode::Abs, {child(0)});
  case NodeKind::Shared:
    return nullptr; // handled above
  case NodeKind::Name:
    return resolveName(n, locals);
  case NodeKind::Call:
    return lowerCall(n);
  case NodeKind::Unary:
    if (n.op == Op::Neg)
      return builder_.elementwise(Opcode::Neg, {child(0)});
    if (!expectType(n.children[0], Type::Float, "'!'"))
      return nullptr;
    return builder_.create(Opcode::Not, Type::Float, {child(0)});
  case NodeKind::Select:
    if (!expectType(n.children[0], Type::Float, "the condition of '?:'"))
      return nullptr;
    return builder_.select(child(0), child(1), child(2));
  case NodeKind::Index: {
    const Node &k = program_.nodes[size_t(n.children[1])];
    if (k.kind != NodeKind::Number || (k.number != 0 && k.number != 1 && k.number != 2)) {
      diags_.error(k.range, "a component index is the constant 0, 1 or 2");
      return nullptr;
    }
    if (!expectType(n.children[0], Type::Vec3, "component access '[...]'"))
      return nullptr;
    return builder_.extract(child(0), unsigned(k.number));
  }
  case NodeKind::Binary:
    break;
  }
  Instruction *a = child(0), *b = child(1);
  switch (n.op) {
  case Op::Add: return builder_.elementwise(Opcode::Add, {a, b});
  case Op::Sub: return builder_.elementwise(Opcode::Sub, {a, b});
  case Op::Mul: return builder_.elementwise(Opcode::Mul, {a, b});
  case Op::Div: return builder_.elementwise(Opcode::Div, {a, b});
  case Op::Pow: return lowerPower(n, n.children[0], n.children[1]);
  case Op::DotProduct: {
    bool ok = expectType(n.children[0], Type::Vec3, "the dot product '.'");
    ok &= expectType(n.children[1], Type::Vec3, "the dot product '.'");
    return ok ? builder_.create(Opcode::Dot, Type::Float, {a, b}) : nullptr;
  }
  default:
    break;
  }
  static const std::unordered_map<int, std::pair<Opcode, const char *>> logic = {
      {int(Op::Lt), {Opcode::Lt, "'<'"}},   {int(Op::Le), {Opcode::Le, "'<='"}},
      {int(Op::Gt), {Opcode::Gt, "'>'"}},   {int(Op::Ge), {Opcode::Ge, "'>='"}},
      {int(Op::Eq), {Opcode::Eq, "'=='"}},  {int(Op::Ne), {Opcode::Ne, "'!='"}},
      {int(Op::And), {Opcode::And, "'&&'"}}, {int(Op::Or), {Opcode::Or, "'||'"}},
  };
  auto [op, spelling] = logic.at(int(n.op));
  bool ok = expectType(n.children[0], Type::Float, spelling);
  ok &= expectType(n.children[1], Type::Float, spelling);
  return ok ? builder_.create(op, Type::Float, {a, b}) : nullptr;
}

} // namespace brdf
