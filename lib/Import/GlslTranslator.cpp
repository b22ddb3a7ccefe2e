// The shader section of a BRDF Explorer file, compiled by glslang's front
// end inside a small host (a #version line, the parameters as uniforms, a
// main that calls BRDF), and its AST walked by a TIntermTraverser into
// statements of the language.
//
// The language has no control flow and no mutation, so the walk executes
// the GLSL symbolically: every variable maps to the language value it holds
// now (an assignment binds a fresh name), an `if` runs both branches and
// merges what they assigned with selects on the condition, a `return`
// under a condition records a flag and a value that later returns select
// against, and a call to a helper function walks its body with the
// parameters bound to the arguments (inlining it). glslang folds `const`
// variables and #define constants into literals itself.
#include <cctype>
#include <cstring>
#include <unordered_map>
#include "GlslTranslator.h"
#include "brdf/Frontend.h"
#include "brdf/NumberFormat.h"
#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <charconv>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

namespace brdf::import {
namespace {

using namespace glslang;

// Uniforms BRDF Explorer declares for its own use; a shader may read them,
// the language has nothing they could mean.
const char *const kExplorerUniforms[][2] = {
    {"vec3", "incidentVector"}, {"float", "incidentTheta"}, {"float", "incidentPhi"}, {"float", "brightness"},
    {"float", "gamma"},         {"float", "exposure"},      {"bool", "useNDotL"},     {"bool", "useThetaHSquared"},
    {"bool", "showChroma"},     {"bool", "logPlot"}};

// The BRDF's arguments, in order, as the language's builtins: L, V, N, X, Y.
const char *const kArgumentBuiltins[] = {"I", "O", "N", "T", "B"};

const char *const kBrdfSignature = "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)";

enum class Kind { Float, Vec3 }; // a GLSL bool or int is a float, 1 or 0 for a bool

// A value of the language: an expression's text. `atomic` text (a name, a
// number, something in parentheses) needs no parentheses as an operand.
struct Value {
  std::string text = "0";
  Kind kind = Kind::Float;
  bool atomic = true;
  bool isName = false;
  bool isLiteral = false; // a number: never worth a name
};

Value number(double x) {
  // A GLSL float literal is single precision: print the shortest text that
  // reads back to the same float when it is one ("0.8", not 0.800000011920929).
  std::string text;
  float f = float(x);
  if (double(f) == x) {
    char buffer[64];
    auto result = std::to_chars(buffer, buffer + sizeof buffer, f);
    text.assign(buffer, result.ptr);
  } else {
    text = formatShortest(x);
  }
  if (text[0] == '-')
    return {"(" + text + ")", Kind::Float, true, false, true};
  return {text, Kind::Float, true, false, true};
}

Value expression(std::string text, Kind kind) { return {std::move(text), kind, false, false}; }

// The components `v[1]` or `v.zyx` selects (constants after glslang), or
// none for anything else.
std::vector<int> accessedComponents(TIntermBinary *access) {
  std::vector<int> components;
  if (access && access->getOp() == EOpIndexDirect && access->getRight()->getAsConstantUnion())
    components.push_back(access->getRight()->getAsConstantUnion()->getConstArray()[0].getIConst());
  else if (access && access->getOp() == EOpVectorSwizzle && access->getRight()->getAsAggregate())
    for (TIntermNode *index : access->getRight()->getAsAggregate()->getSequence())
      if (index->getAsConstantUnion())
        components.push_back(index->getAsConstantUnion()->getConstArray()[0].getIConst());
  return components;
}

std::string operand(const Value &v) { return v.atomic ? v.text : "(" + v.text + ")"; }

// What the function being walked has returned so far: `flag` is "" (on no
// path), "1" (on every path) or the language's value for "has returned".
struct Frame {
  std::string flag;
  std::optional<Value> result;
};

class Translator final : public TIntermTraverser {
public:
  Translator(const SourceBuffer &file, const ShaderSection &shader, const std::vector<ExplorerParameter> &parameters,
             const std::vector<std::string> &reserved, DiagnosticEngine &diags, std::vector<TranslatedLine> &out)
      : TIntermTraverser(true, false, true), file_(file), shader_(shader), diags_(diags), out_(out) {
    for (const std::string &name : reserved)
      used_.insert(name);
    for (const std::string &name : builtinFunctionNames())
      used_.insert(name);
    for (const char *name : {"I", "i", "O", "o", "N", "n", "H", "h", "R", "r", "T", "B", "pi", "param", "color",
                             "bool", "true", "false", "in", "float", "vec3"})
      used_.insert(name);
    for (const ExplorerParameter &p : parameters)
      parameters_[p.name] = &p;
  }

  bool run(TIntermediate &intermediate);

  // The traverser's visits: expressions push their value on `stack_`;
  // statements and control flow are walked by hand from the pre-visit.
  void visitSymbol(TIntermSymbol *node) override;
  void visitConstantUnion(TIntermConstantUnion *node) override;
  bool visitBinary(TVisit visit, TIntermBinary *node) override;
  bool visitUnary(TVisit visit, TIntermUnary *node) override;
  bool visitSelection(TVisit visit, TIntermSelection *node) override;
  bool visitAggregate(TVisit visit, TIntermAggregate *node) override;
  bool visitLoop(TVisit visit, TIntermLoop *node) override;
  bool visitBranch(TVisit visit, TIntermBranch *node) override;
  bool visitSwitch(TVisit visit, TIntermSwitch *node) override;

private:
  SourceLocation where(const TSourceLoc &loc) const {
    if (loc.string != 1 || loc.line <= 0)
      return shader_.begin;
    return {shader_.firstLine + uint32_t(loc.line) - 1, uint32_t(std::max(loc.column, 1))};
  }
  // The identifier a node's location points at or, for a call glslang
  // places at its ')', the name before the matching '('.
  SourceRange constructRange(const TSourceLoc &loc) const;
  std::string constructName(const TSourceLoc &loc, const char *fallback) const;
  void unsupported(const TSourceLoc &loc, const std::string &message) {
    failed_ = true;
    if (!diags_.tooManyErrors())
      diags_.error(constructRange(loc), message);
  }
  // The type check every value passes: float, int, bool scalars, float vec3.
  std::optional<Kind> kindOf(const TType &type, const TSourceLoc &loc);
  bool checkType(TIntermTyped *node, std::optional<Kind> &kind);

  Value pop() {
    if (stack_.empty())
      return Value();
    Value v = stack_.back();
    stack_.pop_back();
    return v;
  }
  // A name for `base` (a GLSL name) that nothing else uses.
  std::string freshName(std::string base);
  // Binds `v` to a new name unless it is one already or a number.
  Value bind(const Value &v, const std::string &base, const TSourceLoc &loc);
  Value select(const Value &condition, const Value &a, const Value &b, const std::string &base,
               const TSourceLoc &loc);
  Value component(const Value &v, int index, const TSourceLoc &loc);
  // int(x): toward zero, as GLSL converts.
  Value truncated(const Value &v, const TSourceLoc &loc) {
    Value named = bind(v, "v", loc);
    return expression("sign(" + named.text + ") * floor(abs(" + named.text + "))", Kind::Float);
  }
  Value evaluate(TIntermNode *node) {
    size_t depth = stack_.size();
    node->traverse(this);
    Value v = stack_.size() > depth ? pop() : Value();
    stack_.resize(std::min(stack_.size(), depth));
    return v;
  }
  void statements(TIntermNode *node);
  void ifStatement(TIntermSelection *node);
  bool assign(TIntermTyped *target, const Value &value, const TSourceLoc &loc);
  std::optional<Value> current(TIntermTyped *target);
  Value builtin(TOperator op, const std::vector<Value> &args, TIntermOperator *node);
  Value call(TIntermAggregate *node);

  const SourceBuffer &file_;
  const ShaderSection &shader_;
  DiagnosticEngine &diags_;
  std::vector<TranslatedLine> &out_;
  std::map<std::string, const ExplorerParameter *> parameters_;
  std::map<std::string, TIntermAggregate *> functions_; // by mangled name
  std::vector<std::string> callStack_;
  std::map<long long, Value> env_; // GLSL variable id -> its value now
  std::map<long long, std::string> names_; // GLSL variable id -> its name
  std::set<std::string> used_;
  // The most statements a translation may write (the frontend's own
  // expansion limit is 1 000 000 operations); said once.
  static constexpr size_t kMaxTranslatedStatements = 250000;
  bool expansionReported_ = false;
  std::unordered_map<std::string, unsigned> nextSuffix_; // freshName's last suffix per base
  std::vector<Value> stack_;
  Frame frame_;
  bool failed_ = false;
};

SourceRange Translator::constructRange(const TSourceLoc &loc) const {
  SourceLocation at = where(loc);
  std::string_view line = file_.lineText(at.line);
  auto isWord = [](char c) { return std::isalnum((unsigned char)c) || c == '_'; };
  size_t i = at.column - 1;
  if (i >= line.size())
    return SourceRange(at);
  if (line[i] == ')') {
    int depth = 0;
    for (size_t j = i + 1; j-- > 0;) {
      depth += line[j] == ')' ? 1 : line[j] == '(' ? -1 : 0;
      if (depth == 0) {
        size_t end = j;
        while (end > 0 && line[end - 1] == ' ')
          --end;
        size_t begin = end;
        while (begin > 0 && isWord(line[begin - 1]))
          --begin;
        if (begin < end)
          return SourceRange({at.line, uint32_t(begin + 1)}, {at.line, uint32_t(end + 1)});
        break;
      }
    }
    return SourceRange(at);
  }
  size_t begin = i, end = i;
  while (begin > 0 && isWord(line[begin - 1]) && isWord(line[i]))
    --begin;
  while (end < line.size() && isWord(line[end]))
    ++end;
  if (end == begin)
    return SourceRange(at);
  return SourceRange({at.line, uint32_t(begin + 1)}, {at.line, uint32_t(end + 1)});
}

std::string Translator::constructName(const TSourceLoc &loc, const char *fallback) const {
  SourceRange r = constructRange(loc);
  std::string_view line = file_.lineText(r.begin.line);
  if (r.begin.line == r.end.line && r.end.column > r.begin.column + 0 && r.end.column - 1 <= line.size()) {
    std::string_view word = line.substr(r.begin.column - 1, r.end.column - r.begin.column);
    if (!word.empty() && (std::isalpha((unsigned char)word[0]) || word[0] == '_'))
      return "'" + std::string(word) + "'";
  }
  return fallback;
}

std::optional<Kind> Translator::kindOf(const TType &type, const TSourceLoc &loc) {
  if (type.isArray()) {
    unsupported(loc, "arrays are not supported: the language has float and vec3 values only");
    return std::nullopt;
  }
  if (type.isStruct()) {
    unsupported(loc, "structs are not supported: the language has float and vec3 values only");
    return std::nullopt;
  }
  TBasicType basic = type.getBasicType();
  bool number = basic == EbtFloat || basic == EbtDouble || basic == EbtInt || basic == EbtUint || basic == EbtBool;
  if (number && !type.isMatrix() && type.isScalar())
    return Kind::Float;
  if ((basic == EbtFloat || basic == EbtDouble) && !type.isMatrix() && type.getVectorSize() == 3)
    return Kind::Vec3;
  std::string name;
  if (basic == EbtSampler)
    name = "samplers and textures";
  else if (type.isMatrix())
    name = "matrices (mat" + std::to_string(type.getMatrixCols()) +
           (type.getMatrixCols() == type.getMatrixRows() ? "" : "x" + std::to_string(type.getMatrixRows())) + ")";
  else if (type.isVector())
    name = std::string(basic == EbtInt ? "i" : basic == EbtUint ? "u" : basic == EbtBool ? "b" : "") + "vec" +
           std::to_string(type.getVectorSize());
  else
    name = "the GLSL type '" + std::string(type.getBasicTypeString().c_str()) + "'";
  unsupported(loc, name + (type.isVector() && !type.isMatrix() ? " values are" : " are") +
                       " not supported: the language has float and vec3 values only");
  return std::nullopt;
}

bool Translator::checkType(TIntermTyped *node, std::optional<Kind> &kind) {
  if (node->getType().getBasicType() == EbtVoid)
    return true;
  kind = kindOf(node->getType(), node->getLoc());
  return kind.has_value();
}

std::string Translator::freshName(std::string base) {
  if (base.empty() || base.rfind("gl_", 0) == 0)
    base = "t";
  if (!used_.count(base)) {
    used_.insert(base);
    return base;
  }
  // The next suffix to try for this base: a loop that assigns `s` 100 000
  // times must not search s_1, s_2, ... from 1 each time (issue #34, G23:
  // importing was quadratic).
  unsigned &k = nextSuffix_[base];
  for (++k;; ++k) {
    std::string name = base + "_" + std::to_string(k);
    if (!used_.count(name)) {
      used_.insert(name);
      return name;
    }
  }
}

Value Translator::bind(const Value &v, const std::string &base, const TSourceLoc &loc) {
  if (v.isName || v.isLiteral)
    return v;
  std::string name = freshName(base);
  out_.push_back({name + " = " + v.text, where(loc)});
  return {name, v.kind, true, true};
}

Value Translator::select(const Value &condition, const Value &a, const Value &b, const std::string &base,
                         const TSourceLoc &loc) {
  if (a.text == b.text)
    return a;
  Kind kind = a.kind == Kind::Vec3 || b.kind == Kind::Vec3 ? Kind::Vec3 : Kind::Float;
  return bind(expression(operand(condition) + " ? " + operand(a) + " : " + operand(b), kind), base, loc);
}

Value Translator::component(const Value &v, int index, const TSourceLoc &loc) {
  if (v.kind == Kind::Float)
    return v;
  Value named = bind(v, "v", loc);
  return {named.text + "[" + std::to_string(index) + "]", Kind::Float, true, false};
}

void Translator::visitSymbol(TIntermSymbol *node) {
  std::optional<Kind> kind;
  if (!checkType(node, kind)) {
    stack_.push_back(Value());
    return;
  }
  std::string name(node->getName().c_str());
  auto known = env_.find(node->getId());
  if (known != env_.end()) {
    stack_.push_back(known->second);
    return;
  }
  if (node->getQualifier().storage == EvqUniform) {
    auto p = parameters_.find(name);
    if (p != parameters_.end()) {
      stack_.push_back({p->second->emittedName, *kind, true, true});
      return;
    }
    unsupported(node->getLoc(), "'" + name +
                                    "' is one of BRDF Explorer's own uniforms, which mean nothing outside its "
                                    "viewer: a BRDF may read only its parameters and L, V, N, X, Y");
  } else if (name.rfind("gl_", 0) == 0) {
    unsupported(node->getLoc(), "'" + name + "' is not supported: a BRDF reads only its parameters and L, V, N, X, Y");
  } else {
    // Declared without a value: GLSL leaves it undefined; 0 is as good.
    diags_.warning(Warning::ImportUninitialized, constructRange(node->getLoc()), "'" + name + "' is read before it is assigned; it reads as 0");
    Value zero = *kind == Kind::Vec3 ? expression("rgb(0, 0, 0)", Kind::Vec3) : number(0);
    env_[node->getId()] = zero;
    stack_.push_back(zero);
    return;
  }
  stack_.push_back(Value());
}

void Translator::visitConstantUnion(TIntermConstantUnion *node) {
  std::optional<Kind> kind;
  if (!checkType(node, kind) || !kind) {
    stack_.push_back(Value());
    return;
  }
  const TConstUnionArray &values = node->getConstArray();
  auto scalar = [&](int i) -> Value {
    const TConstUnion &c = values[i];
    double x = 0;
    switch (c.getType()) {
    case EbtBool: x = c.getBConst() ? 1 : 0; break;
    case EbtInt: x = c.getIConst(); break;
    case EbtUint: x = c.getUConst(); break;
    default: x = c.getDConst(); break;
    }
    if (!std::isfinite(x)) {
      unsupported(node->getLoc(), "a constant that is not finite is not supported");
      return number(0);
    }
    return number(x);
  };
  if (*kind == Kind::Float) {
    stack_.push_back(scalar(0));
    return;
  }
  Value x = scalar(0), y = scalar(1), z = scalar(2);
  stack_.push_back(expression("rgb(" + x.text + ", " + y.text + ", " + z.text + ")", Kind::Vec3));
  stack_.back().atomic = true;
}

// The value an l-value (a variable, or components of one) holds now.
std::optional<Value> Translator::current(TIntermTyped *target) {
  if (TIntermSymbol *symbol = target->getAsSymbolNode()) {
    auto known = env_.find(symbol->getId());
    if (known != env_.end())
      return known->second;
  }
  return evaluate(target);
}

bool Translator::assign(TIntermTyped *target, const Value &value, const TSourceLoc &loc) {
  if (TIntermSymbol *symbol = target->getAsSymbolNode()) {
    if (symbol->getQualifier().storage == EvqUniform) {
      unsupported(target->getLoc(), "a parameter cannot be assigned");
      return false;
    }
    names_[symbol->getId()] = symbol->getName().c_str();
    env_[symbol->getId()] = bind(value, symbol->getName().c_str(), loc);
    return true;
  }
  // Components of a vec3 variable: the whole vector again, with those
  // components replaced.
  TIntermBinary *access = target->getAsBinaryNode();
  TIntermSymbol *base = access ? access->getLeft()->getAsSymbolNode() : nullptr;
  std::vector<int> components = accessedComponents(access);
  if (access && access->getLeft()->getType().isArray()) {
    unsupported(access->getLeft()->getLoc(), "arrays are not supported: the language has float and vec3 values only");
    return false;
  }
  if (!base || components.empty() || base->getType().getVectorSize() != 3) {
    unsupported(target->getLoc(), "this assignment is not supported: assign to a variable or to components of a vec3");
    return false;
  }
  Value old = bind(evaluate(base), base->getName().c_str(), loc);
  Value rhs = components.size() > 1 ? bind(value, "v", loc) : value;
  std::array<std::string, 3> parts;
  for (int k = 0; k < 3; ++k)
    parts[k] = old.text + "[" + std::to_string(k) + "]";
  for (size_t j = 0; j < components.size() && components[j] >= 0 && components[j] < 3; ++j)
    parts[components[j]] = components.size() == 1 ? rhs.text : rhs.text + "[" + std::to_string(j) + "]";
  return assign(base, expression("rgb(" + parts[0] + ", " + parts[1] + ", " + parts[2] + ")", Kind::Vec3), loc);
}

bool Translator::visitBinary(TVisit visit, TIntermBinary *node) {
  std::optional<Kind> kind;
  if (visit == EvPreVisit) {
    if (!checkType(node, kind)) {
      stack_.push_back(Value());
      return false;
    }
    TOperator op = node->getOp();
    static const std::map<TOperator, const char *> compound = {{EOpAddAssign, "+"},
                                                               {EOpSubAssign, "-"},
                                                               {EOpMulAssign, "*"},
                                                               {EOpVectorTimesScalarAssign, "*"},
                                                               {EOpDivAssign, "/"}};
    if (op == EOpAssign || compound.count(op)) {
      Value rhs = evaluate(node->getRight());
      if (op != EOpAssign) {
        if (op == EOpDivAssign && node->getType().getBasicType() != EbtFloat &&
            node->getType().getBasicType() != EbtDouble)
          unsupported(node->getLoc(), "integer division is not supported");
        std::optional<Value> old = current(node->getLeft());
        rhs = expression(operand(*old) + " " + compound.at(op) + " " + operand(rhs), *kind);
      }
      bool assigned = assign(node->getLeft(), rhs, node->getLoc());
      stack_.push_back(assigned ? current(node->getLeft()).value_or(Value()) : Value());
      return false;
    }
    if (op == EOpIndexDirect || op == EOpVectorSwizzle) {
      Value v = evaluate(node->getLeft());
      std::vector<int> components = accessedComponents(node);
      if (components.size() == 1) {
        stack_.push_back(component(v, components[0], node->getLoc()));
      } else if (components == std::vector<int>{0, 1, 2} || components.size() != 3) {
        stack_.push_back(v);
      } else {
        Value named = bind(v, "v", node->getLoc());
        std::string parts[3];
        for (int k = 0; k < 3; ++k)
          parts[k] = named.text + "[" + std::to_string(components[k]) + "]";
        stack_.push_back(expression("rgb(" + parts[0] + ", " + parts[1] + ", " + parts[2] + ")", Kind::Vec3));
        stack_.back().atomic = true;
      }
      return false;
    }
    if (op == EOpIndexIndirect || op == EOpIndexDirectStruct) {
      unsupported(node->getLoc(), "indexing is not supported: write v.x, v.y, v.z or v[0], v[1], v[2]");
      stack_.push_back(Value());
      return false;
    }
    return true;
  }
  if (visit != EvPostVisit)
    return true;
  Value b = pop(), a = pop();
  kind = node->getType().getVectorSize() == 3 ? Kind::Vec3 : Kind::Float;
  const char *symbol = nullptr;
  switch (node->getOp()) {
  case EOpAdd: symbol = "+"; break;
  case EOpSub: symbol = "-"; break;
  case EOpMul:
  case EOpVectorTimesScalar: symbol = "*"; break;
  case EOpDiv:
    symbol = "/";
    if (node->getType().getBasicType() != EbtFloat && node->getType().getBasicType() != EbtDouble)
      unsupported(node->getLoc(), "integer division is not supported");
    break;
  case EOpLessThan: symbol = "<"; break;
  case EOpGreaterThan: symbol = ">"; break;
  case EOpLessThanEqual: symbol = "<="; break;
  case EOpGreaterThanEqual: symbol = ">="; break;
  case EOpEqual: symbol = "=="; break;
  case EOpNotEqual: symbol = "!="; break;
  case EOpLogicalAnd: symbol = "&&"; break;
  case EOpLogicalOr: symbol = "||"; break;
  case EOpLogicalXor: symbol = "!="; break;
  default: break;
  }
  if (symbol && (node->getOp() == EOpEqual || node->getOp() == EOpNotEqual) && a.kind == Kind::Vec3) {
    unsupported(node->getLoc(), "comparing vectors is not supported: compare their components");
    symbol = nullptr;
  }
  if (!symbol) {
    if (!failed_)
      unsupported(node->getLoc(), "this operator is not supported");
    stack_.push_back(Value());
    return true;
  }
  stack_.push_back(expression(operand(a) + " " + symbol + " " + operand(b), *kind));
  return true;
}

bool Translator::visitUnary(TVisit visit, TIntermUnary *node) {
  std::optional<Kind> kind;
  TOperator op = node->getOp();
  if (visit == EvPreVisit) {
    if (!checkType(node, kind)) {
      stack_.push_back(Value());
      return false;
    }
    bool increment = op == EOpPostIncrement || op == EOpPreIncrement;
    if (increment || op == EOpPostDecrement || op == EOpPreDecrement) {
      Value old = bind(current(node->getOperand()).value_or(Value()), "v", node->getLoc());
      bool assigned =
          assign(node->getOperand(), expression(old.text + (increment ? " + 1" : " - 1"), *kind), node->getLoc());
      bool post = op == EOpPostIncrement || op == EOpPostDecrement;
      stack_.push_back(post || !assigned ? old : current(node->getOperand()).value_or(Value()));
      return false;
    }
    return true;
  }
  if (visit != EvPostVisit)
    return true;
  Value a = pop();
  kind = node->getType().getVectorSize() == 3 ? Kind::Vec3 : Kind::Float;
  switch (op) {
  case EOpNegative: stack_.push_back(expression("-" + operand(a), *kind)); return true;
  case EOpLogicalNot: stack_.push_back(expression("!" + operand(a), *kind)); return true;
  case EOpConvIntToFloat:
  case EOpConvUintToFloat:
  case EOpConvBoolToFloat:
  case EOpConvBoolToInt:
  case EOpConvIntToBool:
  case EOpConvUintToInt:
  case EOpConvIntToUint:
  case EOpConvFloatToDouble:
  case EOpConvDoubleToFloat:
  case EOpConvIntToDouble:
    if (op == EOpConvIntToBool)
      a = expression(operand(a) + " != 0", Kind::Float);
    stack_.push_back(a);
    return true;
  case EOpConvFloatToBool: stack_.push_back(expression(operand(a) + " != 0", Kind::Float)); return true;
  case EOpConvFloatToInt:
  case EOpConvFloatToUint: stack_.push_back(truncated(a, node->getLoc())); return true;
  default: break;
  }
  stack_.push_back(builtin(op, {a}, node));
  return true;
}

Value Translator::builtin(TOperator op, const std::vector<Value> &args, TIntermOperator *node) {
  Kind kind = node->getType().getVectorSize() == 3 ? Kind::Vec3 : Kind::Float;
  static const std::map<TOperator, const char *> sameName = {
      {EOpSin, "sin"},         {EOpCos, "cos"},       {EOpTan, "tan"},         {EOpAsin, "asin"},
      {EOpAcos, "acos"},       {EOpExp, "exp"},       {EOpLog, "log"},         {EOpExp2, "exp2"},
      {EOpLog2, "log2"},       {EOpSqrt, "sqrt"},     {EOpInverseSqrt, "inversesqrt"},
      {EOpAbs, "abs"},         {EOpSign, "sign"},     {EOpFloor, "floor"},     {EOpCeil, "ceil"},
      {EOpFract, "fract"},     {EOpNormalize, "normalize"}, {EOpLength, "length"}, {EOpMin, "min"},
      {EOpMax, "max"},         {EOpClamp, "clamp"},   {EOpMix, "mix"},         {EOpStep, "step"},
      {EOpSmoothStep, "smoothstep"}, {EOpPow, "pow"}, {EOpDot, "dot"},         {EOpCross, "cross"},
      {EOpReflect, "reflect"}};
  auto join = [&](const char *name, const std::vector<Value> &values) {
    std::string text = std::string(name) + "(";
    for (size_t i = 0; i < values.size(); ++i)
      text += (i ? ", " : "") + values[i].text;
    Value v = expression(text + ")", kind);
    v.atomic = true;
    return v;
  };
  bool scalarArguments = !args.empty() && args[0].kind == Kind::Float;
  if (op == EOpAtan && args.size() == 1)
    return join("atan", args);
  if (op == EOpAtan && args.size() == 2)
    return join("atan2", args);
  if (op == EOpDot && scalarArguments)
    return expression(operand(args[0]) + " * " + operand(args[1]), Kind::Float);
  if ((op == EOpLength && scalarArguments))
    return join("abs", args);
  if (op == EOpMix && args.size() == 3 && node->getAsAggregate() &&
      node->getAsAggregate()->getSequence()[2]->getAsTyped()->getType().getBasicType() == EbtBool) {
    unsupported(node->getLoc(), "mix with a bool selector is not supported: write c ? b : a");
    return Value();
  }
  if (auto it = sameName.find(op); it != sameName.end())
    return join(it->second, args);
  if (op == EOpDistance) {
    return join("length", {expression(operand(args[0]) + " - " + operand(args[1]), args[0].kind)});
  }
  if (op == EOpRadians || op == EOpDegrees)
    return expression(operand(args[0]) + (op == EOpRadians ? " * (pi / 180)" : " * (180 / pi)"), kind);
  if (op == EOpMod && args.size() == 2) {
    Value x = bind(args[0], "v", node->getLoc()), y = bind(args[1], "v", node->getLoc());
    return expression(x.text + " - " + y.text + " * floor(" + x.text + " / " + y.text + ")", kind);
  }
  unsupported(node->getLoc(), "the GLSL built-in " + constructName(node->getLoc(), "called here") + " is not supported");
  return Value();
}

bool Translator::visitSelection(TVisit visit, TIntermSelection *node) {
  if (visit != EvPreVisit)
    return false;
  std::optional<Kind> kind;
  if (!checkType(node, kind)) {
    stack_.push_back(Value());
    return false;
  }
  if (!kind) {
    ifStatement(node);
    return false;
  }
  // c ? a : b: both sides have no effects, so it is a select.
  Value c = evaluate(node->getCondition());
  Value a = evaluate(node->getTrueBlock());
  Value b = evaluate(node->getFalseBlock());
  stack_.push_back(expression(operand(c) + " ? " + operand(a) + " : " + operand(b), *kind));
  return false;
}

void Translator::ifStatement(TIntermSelection *node) {
  Value c = bind(evaluate(node->getCondition()), "c", node->getLoc());
  std::map<long long, Value> before = env_;
  Frame frameBefore = frame_;
  if (node->getTrueBlock())
    statements(node->getTrueBlock());
  std::map<long long, Value> thenEnv = std::move(env_);
  Frame thenFrame = frame_;
  env_ = before;
  frame_ = frameBefore;
  if (node->getFalseBlock())
    statements(node->getFalseBlock());
  std::map<long long, Value> elseEnv = std::move(env_);
  Frame elseFrame = frame_;

  // A branch that returned on every path leaves nothing to merge: what
  // follows runs only after the other one.
  if (thenFrame.flag == "1" && elseFrame.flag != "1")
    env_ = std::move(elseEnv);
  else if (elseFrame.flag == "1" && thenFrame.flag != "1")
    env_ = std::move(thenEnv);
  else {
    env_ = before;
    for (auto &[id, value] : thenEnv) {
      auto other = elseEnv.find(id);
      std::string base = names_.count(id) ? names_[id] : "v";
      env_[id] = other == elseEnv.end() ? value : select(c, value, other->second, base, node->getLoc());
    }
    for (auto &[id, value] : elseEnv)
      if (!thenEnv.count(id))
        env_[id] = value;
  }
  // The frame: "has returned" and the value returned, each a select.
  auto flagValue = [](const std::string &flag) { return flag.empty() ? std::string("0") : flag; };
  if (thenFrame.flag == elseFrame.flag && thenFrame.flag.empty()) {
    frame_ = frameBefore;
    return;
  }
  Frame merged;
  std::string thenFlag = flagValue(thenFrame.flag), elseFlag = flagValue(elseFrame.flag);
  if (thenFlag == elseFlag)
    merged.flag = thenFlag;
  else if (thenFlag == "1" && elseFlag == "0")
    merged.flag = c.text;
  else
    merged.flag = select(c, {thenFlag, Kind::Float, true, false}, {elseFlag, Kind::Float, true, false}, "returned",
                         node->getLoc())
                      .text;
  if (!thenFrame.result || !elseFrame.result)
    merged.result = thenFrame.result ? thenFrame.result : elseFrame.result;
  else
    merged.result = select(c, *thenFrame.result, *elseFrame.result, "result", node->getLoc());
  frame_ = merged;
}

// A statement or a block: each in turn until one returns on every path.
void Translator::statements(TIntermNode *node) {
  TIntermAggregate *block = node->getAsAggregate();
  if (!block || block->getOp() != EOpSequence) {
    evaluate(node);
    return;
  }
  for (TIntermNode *statement : block->getSequence()) {
    if (frame_.flag == "1" || diags_.tooManyErrors())
      break;
    if (statement)
      statements(statement);
  }
}

Value Translator::call(TIntermAggregate *node) {
  std::string mangled(node->getName().c_str());
  std::string name = mangled.substr(0, mangled.find('('));
  std::vector<Value> args;
  for (TIntermNode *argument : node->getSequence())
    args.push_back(evaluate(argument));
  auto definition = functions_.find(mangled);
  if (definition == functions_.end() || definition->second->getSequence().empty()) {
    unsupported(node->getLoc(), "'" + name + "' is declared but not defined");
    return Value();
  }
  if (std::find(callStack_.begin(), callStack_.end(), mangled) != callStack_.end()) {
    unsupported(node->getLoc(), "'" + name + "' calls itself: recursion is not supported");
    return Value();
  }
  // Each call is a copy of the body: helpers that call themselves twice, 22
  // levels deep, wrote 379 MiB in 32 s before the frontend refused it
  // (issue #34, G04). Past the budget, the first call that would grow the
  // translation is the error, and the rest return at once.
  if (out_.size() > kMaxTranslatedStatements) {
    if (!expansionReported_)
      unsupported(node->getLoc(), "inlining the shader's functions writes more than " +
                                      std::to_string(kMaxTranslatedStatements) +
                                      " statements (each call is a copy of the function's body); compute a value "
                                      "once and reuse it");
    expansionReported_ = true;
    return Value();
  }
  TIntermAggregate *function = definition->second;
  TIntermAggregate *parameters = function->getSequence()[0]->getAsAggregate();
  for (size_t i = 0; parameters && i < parameters->getSequence().size() && i < args.size(); ++i) {
    TIntermSymbol *parameter = parameters->getSequence()[i]->getAsSymbolNode();
    if (!parameter)
      continue;
    TStorageQualifier storage = parameter->getQualifier().storage;
    if (storage == EvqOut || storage == EvqInOut) {
      unsupported(parameter->getLoc(), "out and inout parameters are not supported: return the value instead");
      return Value();
    }
    env_[parameter->getId()] = bind(args[i], parameter->getName().c_str(), node->getLoc());
  }
  Frame caller = std::move(frame_);
  frame_ = Frame();
  callStack_.push_back(mangled);
  if (function->getSequence().size() > 1 && function->getSequence()[1])
    statements(function->getSequence()[1]);
  callStack_.pop_back();
  Frame callee = std::move(frame_);
  frame_ = std::move(caller);
  if (!callee.result) {
    if (function->getType().getBasicType() != EbtVoid)
      unsupported(function->getLoc(), "'" + name + "' does not return a value");
    return Value();
  }
  return bind(*callee.result, name, node->getLoc());
}

bool Translator::visitAggregate(TVisit visit, TIntermAggregate *node) {
  TOperator op = node->getOp();
  if (visit == EvPreVisit) {
    std::optional<Kind> kind;
    if (op == EOpSequence) {
      statements(node);
      return false;
    }
    if (node->isTexture() || node->isImage()) {
      unsupported(node->getLoc(), "texture lookups (" + constructName(node->getLoc(), "this call") +
                                      ") are not supported: the language has no textures");
      stack_.push_back(Value());
      return false;
    }
    if (!checkType(node, kind)) {
      stack_.push_back(Value());
      return false;
    }
    if (op == EOpFunctionCall) {
      stack_.push_back(node->isUserDefined() ? call(node) : Value());
      if (!node->isUserDefined())
        unsupported(node->getLoc(), "the call to " + constructName(node->getLoc(), "this function") + " is not supported");
      return false;
    }
    if (op == EOpComma) {
      Value last;
      for (TIntermNode *child : node->getSequence())
        last = evaluate(child);
      stack_.push_back(last);
      return false;
    }
    return true;
  }
  if (visit != EvPostVisit)
    return true;
  size_t n = node->getSequence().size();
  std::vector<Value> args(n);
  for (size_t i = n; i-- > 0;)
    args[i] = pop();
  switch (op) {
  case EOpConstructFloat:
  case EOpConstructDouble:
  case EOpConstructInt:
  case EOpConstructUint:
  case EOpConstructBool: {
    Value v = component(args[0], 0, node->getLoc());
    if (op == EOpConstructBool)
      v = expression(operand(v) + " != 0", Kind::Float);
    else if (op == EOpConstructInt || op == EOpConstructUint)
      v = truncated(v, node->getLoc());
    stack_.push_back(v);
    return true;
  }
  case EOpConstructVec3:
  case EOpConstructDVec3: {
    if (n == 1 && args[0].kind == Kind::Vec3) {
      stack_.push_back(args[0]);
      return true;
    }
    if (n == 1) {
      Value s = bind(args[0], "v", node->getLoc());
      args = {s, s, s};
    }
    std::vector<std::string> parts;
    for (const Value &a : args) {
      if (a.kind == Kind::Vec3) {
        unsupported(node->getLoc(), "this vec3 constructor is not supported: give it three floats");
        break;
      }
      parts.push_back(a.text);
    }
    Value v = expression("rgb(" + (parts.size() == 3 ? parts[0] + ", " + parts[1] + ", " + parts[2] : "0, 0, 0") + ")",
                         Kind::Vec3);
    v.atomic = true;
    stack_.push_back(v);
    return true;
  }
  default: break;
  }
  stack_.push_back(builtin(op, args, node));
  return true;
}

bool Translator::visitLoop(TVisit, TIntermLoop *node) {
  std::string keyword = constructName(node->getLoc(), "'for'");
  if (keyword != "'for'" && keyword != "'while'" && keyword != "'do'")
    keyword = node->testFirst() ? "'for' or 'while'" : "'do'";
  unsupported(node->getLoc(), "loops (" + keyword + ") are not supported: the language has no control flow");
  stack_.push_back(Value());
  return false;
}

bool Translator::visitBranch(TVisit, TIntermBranch *node) {
  if (node->getFlowOp() != EOpReturn) {
    const char *what = node->getFlowOp() == EOpKill ? "'discard'"
                       : node->getFlowOp() == EOpBreak ? "'break'"
                       : node->getFlowOp() == EOpContinue ? "'continue'"
                                                          : "this jump";
    unsupported(node->getLoc(), std::string(what) + " is not supported: the language has no control flow");
    return false;
  }
  if (!node->getExpression()) {
    frame_.flag = "1";
    return false;
  }
  Value v = evaluate(node->getExpression());
  if (frame_.flag.empty() || !frame_.result)
    frame_.result = v;
  else
    frame_.result = select({frame_.flag, Kind::Float, true, true}, *frame_.result, v, "result", node->getLoc());
  frame_.flag = "1";
  return false;
}

bool Translator::visitSwitch(TVisit, TIntermSwitch *node) {
  unsupported(node->getLoc(), "'switch' is not supported: the language has no control flow; write c ? a : b");
  return false;
}

bool Translator::run(TIntermediate &intermediate) {
  TIntermAggregate *root = intermediate.getTreeRoot() ? intermediate.getTreeRoot()->getAsAggregate() : nullptr;
  if (!root)
    return false;
  std::vector<TIntermNode *> globals;
  for (TIntermNode *child : root->getSequence()) {
    TIntermAggregate *aggregate = child->getAsAggregate();
    if (aggregate && aggregate->getOp() == EOpFunction)
      functions_[aggregate->getName().c_str()] = aggregate;
    else if (!aggregate || aggregate->getOp() != EOpLinkerObjects)
      globals.push_back(child);
  }
  auto brdf = functions_.find("BRDF(vf3;vf3;vf3;vf3;vf3;");
  if (brdf == functions_.end() || brdf->second->getType().getVectorSize() != 3) {
    diags_.error(shader_.begin, std::string("the shader defines no ") + kBrdfSignature);
    return false;
  }
  // Global variables' initialisers run first, as they do before main.
  for (TIntermNode *global : globals)
    statements(global);
  TIntermAggregate *parameters = brdf->second->getSequence()[0]->getAsAggregate();
  for (size_t i = 0; i < 5 && parameters && i < parameters->getSequence().size(); ++i)
    if (TIntermSymbol *argument = parameters->getSequence()[i]->getAsSymbolNode())
      env_[argument->getId()] = {kArgumentBuiltins[i], Kind::Vec3, true, true};
  callStack_.push_back(brdf->first);
  if (brdf->second->getSequence().size() > 1 && brdf->second->getSequence()[1])
    statements(brdf->second->getSequence()[1]);
  if (failed_ || diags_.hasErrors())
    return false;
  if (!frame_.result) {
    diags_.error(where(brdf->second->getLoc()), "BRDF does not return a value");
    return false;
  }
  out_.push_back({frame_.result->text, where(brdf->second->getLoc())});
  return true;
}

void initializeGlslangOnce() {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
}

// glslang's messages: "ERROR: 1:12: 'foo' : undeclared identifier".
void reportGlslangLog(const std::string &log, const SourceBuffer &file, const ShaderSection &shader,
                      const std::vector<SourceLocation> &hostLines, DiagnosticEngine &diags) {
  static const std::regex line(R"(^(ERROR|WARNING): (\d+):(\d+): (.*)$)");
  std::istringstream in(log);
  std::string text;
  bool reported = false;
  while (std::getline(in, text)) {
    std::smatch m;
    if (!std::regex_match(text, m, line) || m[1] != "ERROR" || text.find("compilation terminated") != std::string::npos)
      continue;
    int string = std::stoi(m[2]), number = std::stoi(m[3]);
    std::string message = m[4];
    if (message.rfind("'' : ", 0) == 0) // glslang's empty token
      message = message.substr(5);
    while (!message.empty() && message.back() == ' ')
      message.pop_back();
    while (!message.empty() && message.front() == ' ')
      message.erase(0, 1);
    SourceLocation at = shader.begin;
    if (string == 1) {
      at = {shader.firstLine + uint32_t(number) - 1, 1};
    } else if (string == 0 && number >= 1 && size_t(number) <= hostLines.size() && hostLines[number - 1].valid()) {
      at = hostLines[number - 1];
      message = "the parameter does not compile as a GLSL uniform: " + message;
    } else if (string == 2) {
      message = std::string("the shader must define ") + kBrdfSignature + " (" + message + ")";
    }
    // Put the caret under the token glslang quotes, when the line has it.
    std::smatch quoted;
    std::regex token(R"(^'([^']+)')");
    std::string_view source = file.lineText(at.line);
    SourceRange range(at);
    // ... or under the keyword of "unexpected RETURN".
    std::smatch unexpected;
    std::string word;
    if (std::regex_search(message, quoted, token))
      word = quoted[1].str();
    else if (std::regex_search(message, unexpected, std::regex(R"(unexpected ([A-Z_]+))")))
      for (char c : unexpected[1].str())
        word += char(std::tolower((unsigned char)c));
    size_t found = word.empty() ? std::string_view::npos : source.find(word);
    if (found != std::string_view::npos && at.column == 1)
      range = SourceRange({at.line, uint32_t(found + 1)}, {at.line, uint32_t(found + 1 + word.size())});
    diags.error(range, "GLSL: " + message);
    reported = true;
  }
  if (!reported)
    diags.error(shader.begin, "glslang rejects the shader: " + log);
}

} // namespace

// glslang's parser and its tree walk recurse once per operator and per
// bracket: a statement of 200 000 `+ 0.0` terms overflowed the native stack
// (issue #34, G02). Before glslang sees the shader, a statement with more
// operators, or brackets nested deeper, than these is an error at its line.
constexpr size_t kMaxOperatorsPerStatement = 10000, kMaxBracketDepth = 1000;

bool checkExpressionSize(const SourceBuffer &file, const ShaderSection &shader, DiagnosticEngine &diags) {
  size_t operators = 0, depth = 0;
  uint32_t line = shader.firstLine, statementLine = shader.firstLine;
  for (char c : shader.text) {
    if (c == '\n') {
      ++line;
      continue;
    }
    if (c == ';' || c == '{' || c == '}') {
      operators = 0;
      statementLine = line;
      continue;
    }
    if (c == '(' || c == '[')
      ++depth;
    else if ((c == ')' || c == ']') && depth > 0)
      --depth;
    else if (std::strchr("+-*/<>=!&|?:^%", c))
      ++operators;
    if (operators == 0)
      statementLine = line;
    const char *what = operators > kMaxOperatorsPerStatement ? "has more than 10000 operators"
                       : depth > kMaxBracketDepth              ? "nests brackets more than 1000 deep"
                                                               : nullptr;
    if (what) {
      uint32_t at = std::min(statementLine, file.lineCount());
      diags.error(SourceLocation{at, 1}, std::string("this statement ") + what +
                                             ", the importer's limit (docs/reliability.md): glslang recurses once "
                                             "per operator; split it into statements");
      return false;
    }
  }
  return true;
}

// A #define that expands to an exponential number of tokens (each macro
// twice its predecessor: 26 lines made 2^26, 10 s and 2 GB in glslang's
// preprocessor before "out of memory"; issue #34, G03) is an error at its
// line: the expansion size of each object- or function-like macro is
// counted from its body, a macro in the body counting as its own size.
constexpr double kMaxMacroExpansion = 100000;

bool checkMacroExpansion(const SourceBuffer &file, const ShaderSection &shader, DiagnosticEngine &diags) {
  std::unordered_map<std::string, double> size; // tokens a macro expands to
  std::istringstream in(shader.text);
  std::string text;
  for (uint32_t line = shader.firstLine; std::getline(in, text); ++line) {
    size_t at = text.find_first_not_of(" \t");
    if (at == std::string::npos || text[at] != '#')
      continue;
    size_t word = text.find_first_not_of(" \t", at + 1);
    if (word == std::string::npos || text.compare(word, 6, "define") != 0)
      continue;
    size_t nameBegin = text.find_first_not_of(" \t", word + 6), nameEnd = nameBegin;
    while (nameEnd < text.size() && (std::isalnum((unsigned char)text[nameEnd]) || text[nameEnd] == '_'))
      ++nameEnd;
    if (nameBegin == std::string::npos || nameEnd == nameBegin)
      continue;
    std::string name = text.substr(nameBegin, nameEnd - nameBegin);
    size_t body = nameEnd;
    if (body < text.size() && text[body] == '(') // a function-like macro: the body after its parameters
      body = text.find(')', body) == std::string::npos ? text.size() : text.find(')', body) + 1;
    double total = 0;
    for (size_t i = body; i < text.size();) {
      unsigned char c = (unsigned char)text[i];
      if (std::isspace(c)) {
        ++i;
        continue;
      }
      size_t j = i;
      if (std::isalpha(c) || c == '_') {
        while (j < text.size() && (std::isalnum((unsigned char)text[j]) || text[j] == '_'))
          ++j;
        auto known = size.find(text.substr(i, j - i));
        total += known == size.end() ? 1 : known->second;
      } else {
        j = i + 1;
        total += 1;
      }
      i = j;
    }
    size[name] = total;
    if (total > kMaxMacroExpansion) {
      diags.error(SourceLocation{std::min(line, file.lineCount()), uint32_t(at + 1)},
                  "the macro '" + name + "' expands to more than 100000 tokens, the importer's limit "
                  "(docs/reliability.md)");
      return false;
    }
  }
  return true;
}

bool translateShader(const SourceBuffer &file, const ShaderSection &shader,
                     const std::vector<ExplorerParameter> &parameters, const std::vector<std::string> &reserved,
                     DiagnosticEngine &diags, std::vector<TranslatedLine> &out) {
  if (!checkExpressionSize(file, shader, diags) || !checkMacroExpansion(file, shader, diags))
    return false;
  initializeGlslangOnce();
  // String 0: the host's declarations (the #version line, BRDF Explorer's
  // uniforms, the parameters); string 1: the shader section as written, so
  // glslang's lines are its lines; string 2: a main that calls BRDF.
  std::string host = "#version 410 core\n";
  std::vector<SourceLocation> hostLines = {SourceLocation()};
  std::set<std::string> declared;
  for (const ExplorerParameter &p : parameters) {
    const char *type = p.kind == ExplorerParamKind::Color ? "vec3" : p.kind == ExplorerParamKind::Bool ? "bool" : "float";
    host += std::string("uniform ") + type + " " + p.name + ";\n";
    hostLines.push_back(p.loc);
    declared.insert(p.name);
  }
  for (auto &[type, name] : kExplorerUniforms)
    if (!declared.count(name)) {
      host += std::string("uniform ") + type + " " + name + ";\n";
      hostLines.push_back(SourceLocation());
    }
  std::string main = "\nout vec4 brdf_import_color_;\nvoid main() { brdf_import_color_ = vec4(BRDF(vec3(0.0), "
                     "vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0)), 1.0); }\n";
  const char *strings[3] = {host.c_str(), shader.text.c_str(), main.c_str()};
  glslang::TShader glsl(EShLangFragment);
  glsl.setStrings(strings, 3);
  if (!glsl.parse(GetDefaultResources(), 410, false, EShMsgDefault)) {
    reportGlslangLog(glsl.getInfoLog(), file, shader, hostLines, diags);
    return false;
  }
  Translator translator(file, shader, parameters, reserved, diags, out);
  return translator.run(*glsl.getIntermediate());
}

} // namespace brdf::import
