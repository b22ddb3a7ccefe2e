// The expression printer every C-like target shares (GLSL, HLSL, C++, WGSL).
// It folds single-use values back into nested expressions, so generated
// code reads like hand-written code, and names a local only for a value
// that is reused, that the source named, or that would nest too deeply.
// A target overrides only the hooks where its syntax differs.
#pragma once
#include <functional>
#include "OperationTable.h"
#include "brdf/Function.h"
#include "brdf/InstructionMap.h"
#include "brdf/Target.h"
#include <algorithm>
#include <array>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace brdf {

class CLikeEmitter {
public:
  // `operations`: the target's own spelling table (OperationTable.h).
  // `operators`: for a language with no operators, only calls (TSL, whose
  // node graphs are JavaScript calls), the spelling of every operation the
  // printer otherwise writes as an operator (+ - * /, the comparisons,
  // && || !, ?: and unary minus); null where the language has operators.
  explicit CLikeEmitter(const OperationTable &operations, const OperationTable *operators = nullptr)
      : operations_(operations), operators_(operators) {}
  virtual ~CLikeEmitter() = default;
  // The table this printer spells with (a target's static table).
  const OperationTable &operationTable() const { return operations_; }

  // Gives each parameter a legal, unique identifier in this target (its own
  // name unless that is reserved), reserves it, and returns them in order.
  std::vector<std::string> assignParamNames(const Function &f);
  // How the body refers to parameter i (defaults to the names above).
  void setParamReferences(std::vector<std::string> references) { paramNames_ = std::move(references); }
  // Locals must not take these names (uniforms, interface, keywords).
  void reserveName(const std::string &name) { taken_.insert(name); }

  // The function's statements, each on its own line after `indent`, ending
  // with "return ...;" of a vec3.
  std::string emitBody(const Function &f, const std::string &indent);
  // emitBody, with one statement per partial (Function::partials) before the
  // return: assign(k, value of partial k, a vec3 like the result).
  std::string emitBodyWithPartials(const Function &f, const std::string &indent,
                                   const std::function<std::string(size_t, const std::string &)> &assign);
  // A helper function printed from IR by this printer: `body`'s parameters
  // are the arguments `args` (in order), its result the return value, of
  // type `result`. The state of the function being printed is kept.
  std::string helperFromIR(const Function &body, const std::string &name, const std::vector<std::string> &args,
                           Type result);
  // Whether the text printed so far refers to builtin b (a frame axis a dot
  // product picked a component of is not referred to).
  bool printed(Builtin b) const { return printedBuiltins_[unsigned(b)]; }

  // The shading-language form of the BRDF: the helpers the function uses
  // (fresnel, the sign-correct pow), then `VEC3 entry(VEC3 I, VEC3 O,
  // VEC3 N[, VEC3 T, VEC3 B][, STRUCT params])`. The signature is the
  // interface, fixed by the source (interfaceBuiltins), whatever the body
  // still reads; the body computes H and R itself, and first expresses the
  // directions in the local shading frame when the BRDF depends on the
  // frame (brdf/FrameDependence.h), as the language defines components.
  // Fails if the body needs a frame the interface lacks.
  Expected<std::string> emitFunction(const Function &f, const std::string &entry);
  // I, O, N, then T, B when the interface has the tangent frame.
  static std::vector<Builtin> interfaceBuiltins(const Function &f);
  // "I, O, N": the arguments a caller passes to emitFunction's function,
  // spelled with `names` (indexed by Builtin) when given.
  static std::string builtinArguments(const Function &f, const std::vector<std::string> &names = {});

  // --prefix and --params: every global name this emitter writes
  // (parameters as uniforms, helpers, the function, the parameter struct)
  // starts with the prefix; under --params=struct the parameters are
  // members of one struct the function takes as its last argument.
  void configure(const TargetOptions &options);
  const std::string &globalPrefix() const { return prefix_; }
  bool parametersInStruct() const { return !parameterStruct_.empty(); }
  // "brdf_blinn_phong", after the prefix.
  std::string entryName(const Function &f) const;
  // The struct type, and the name of its one uniform in a whole shader.
  const std::string &parameterStructType() const { return parameterStruct_; }
  std::string parameterStructInstance() const { return prefix_ + "brdf_parameters"; }
  // "struct T {\n  TYPE member;\n ...};\n" for the members `names`.
  virtual std::string parameterStructDeclaration(const Function &f, const std::vector<std::string> &names) const;

  // Node graphs (Unity's Custom Function, Unreal's Custom node) wire every
  // parameter into the function: then it takes them as arguments after the
  // directions, with no prefix, and --params does not apply. Call before
  // assignParamNames.
  void passParametersAsArguments() { parameterArguments_ = true; }
  struct Argument {
    std::string name;
    Type type;
    std::string typeSpelling = ""; // a struct's name, where the type is not a Type
  };
  // The function's arguments in order: the interface's directions, then
  // each parameter under `names` when they are arguments.
  std::vector<Argument> functionArguments(const Function &f, const std::vector<std::string> &names) const;
  // --emit=gradient: the argument emitFunction's function writes the
  // partials into (GLSL's and HLSL's `out vec3 grad[K]`), and the
  // statement that writes partial k.
  virtual Argument gradientArgument(size_t count) const {
    return {"grad[" + std::to_string(count) + "]", Type::Vec3, "out " + typeName(Type::Vec3)};
  }
  virtual std::string gradientAssignment(size_t k, const std::string &value) const {
    return "grad[" + std::to_string(k) + "] = " + value + ";";
  }

  // The identifier rules of this target: a legal, non-reserved name.
  std::string legalIdentifier(const std::string &hint) const;

protected:
  enum Precedence {
    Conditional = 3, LogicalOr = 4, LogicalAnd = 5, Equality = 9, Relational = 10,
    Additive = 12, Multiplicative = 13, Unary = 15, Primary = 16
  };
  struct Expr {
    std::string text;
    int precedence;
  };

  virtual std::string typeName(Type t) const = 0;
  virtual bool isReserved(const std::string &name) const = 0;
  virtual std::string floatLiteral(double value) const;
  virtual std::string vectorLiteral(double x, double y, double z) const;
  virtual std::string makeVector(const std::string &x, const std::string &y, const std::string &z) const;
  virtual std::string splat(const std::string &scalar) const;
  virtual std::string component(const std::string &vector, unsigned k) const;
  virtual std::string boolToFloat(const std::string &condition) const;
  virtual std::string builtinReference(Builtin b) const;
  // The component that dot(b, v) picks out where the builtin b is an axis
  // of the target's frame (the C++ header's local frame: T = x, B = y,
  // N = z): dot(N, v) prints as v.z, the same value for a finite v up to
  // the sign of a zero, without two products and two sums. None by default.
  virtual std::optional<unsigned> frameAxis(Builtin) const { return std::nullopt; }
  // Whether `float op vec3` works as is for + - * / (so splats vanish).
  virtual bool scalarsBroadcastInArithmetic() const { return true; }
  virtual std::string declareLocal(Type t, const std::string &name, const std::string &value) const;
  // "VEC3 name(VEC3 I, FLOAT c)": a function definition's first line,
  // without the brace.
  virtual std::string functionHeader(Type result, const std::string &name, const std::vector<Argument> &args) const;
  // Whether the language has `c ? t : f`; otherwise a select prints as
  // WGSL's select(f, t, c) (both sides are evaluated either way: the IR's
  // values have no side effects).
  virtual bool hasConditionalOperator() const { return true; }
  // Whether `c ? t : f` evaluates only one side, so that a front end must
  // branch where a side is more than a name or a literal (glslang does, in
  // GLSL): then every such side is printed into a local first, and the
  // select stays one instruction (OpSelect) instead of a branch and a phi.
  virtual bool conditionalEvaluatesOneSide() const { return false; }
  // Whether `a || b && c` needs parentheses around `b && c` (WGSL forbids
  // mixing the two without them).
  virtual bool logicalOperatorsNeedParentheses() const { return false; }
  // Whether a function may assign to its arguments. Where it may not
  // (WGSL), the function that moves its directions into the local frame
  // takes them as I_world, ... and declares I, ... as locals.
  virtual bool argumentsAreMutable() const { return true; }
  // The name of a helper's argument or local `name` (f0, c, m, x, ...):
  // itself, except where a local may not shadow a uniform (Godot).
  virtual std::string helperVariable(const std::string &name) const { return name; }
  // Whether two functions may share a name (WGSL and Godot's shading
  // language have no overloading).
  virtual bool hasOverloading() const { return true; }
  // A helper's name: the prefix and `base`; without overloading the vec3
  // form is told apart.
  std::string helperName(const std::string &base, Type t) const {
    return prefix_ + base + (!hasOverloading() && t == Type::Vec3 ? "_vec3" : "");
  }
  // Appended to a local's declaration: where in the source it comes from.
  virtual std::string lineComment(SourceLocation loc) const;
  // Whether the language's pow(x, y) is undefined for x < 0 (GLSL, HLSL):
  // then a pow whose base may be negative calls a sign-correct helper,
  // since the language defines pow(-2, 3) = -8.
  virtual bool powNeedsNonNegativeBase() const { return true; }
  // The name a parameter gets in this target, before uniqueness: a legal
  // identifier, with the global prefix when parameters are globals.
  virtual std::string parameterName(const std::string &sourceName) const;
  // A helper's definition as emitted: `name` (with the prefix) and type
  // say which overload it is, for a target that guards each one.
  virtual std::string helperDefinition(const std::string &name, Type t, const std::string &text) const {
    (void)name, (void)t;
    return text;
  }

  // `c ? t : f`, or select(f, t, c) where the language has no `?:` (a target
  // without `?:` may print its own call instead).
  virtual std::string selectText(const std::string &condition, const std::string &ifTrue, const std::string &ifFalse) const;

private:
  const std::function<std::string(size_t, const std::string &)> *assignPartial_ = nullptr;
  // `a op b` (or `-a`), or the operator table's call where the language
  // has no operators. The operands are names, literals or calls.
  std::string operatorText(Opcode op, const std::string &a, const std::string &b = "") const;
  // The helper an operation the table marks $h calls, printed from the
  // operation's IR definition for `use`'s types, and its name.
  std::string operationHelper(const Instruction &use);
  std::string operationHelperName(Opcode op, Type t) const;
  std::string fresnelHelper(Type t);
  // emitBody, with a float result returned as a float.
  std::string emitStatements(const Function &f, const std::string &indent, bool resultAsVec3);
  std::string powHelper(Type t);
  // Set while helperFromIR prints: a helper's own pow is the language's
  // definition already, and calls no helper.
  bool printingHelper_ = false;
  Expr print(const Instruction *inst) const;
  Expr printInline(const Instruction *inst) const;
  Expr condition(const Instruction *inst) const;
  std::string conditionOperand(const Instruction *inst, int minimumPrecedence) const;
  std::string operand(const Instruction *inst, int minimumPrecedence) const;

  const OperationTable &operations_;
  const OperationTable *operators_;
  std::string prefix_, parameterStruct_;
  bool parameterArguments_ = false;
  InstructionSet signCorrectPow_;
  std::vector<std::string> paramNames_;
  std::set<std::string> taken_;
  // The local variable holding each value; empty where it prints inline.
  InstructionMap<std::string> locals_;
  mutable std::array<bool, kBuiltinCount> printedBuiltins_{};
  bool isLocal(const Instruction *inst) const { return !locals_[inst].empty(); }
};

// A name fit for code: "Paper Blinn-Phong" -> "paper_blinn_phong".
std::string snakeCaseIdentifier(const std::string &name);

} // namespace brdf
