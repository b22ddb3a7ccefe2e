#include "brdf/IRVerifier.h"
#include "brdf/Approximations.h"
#include <cstring>
#include "brdf/NumberFormat.h"
#include <cmath>
#include "brdf/InstructionMap.h"
#include <utility>

namespace brdf {

namespace {
class Verifier {
public:
  explicit Verifier(const Function &f) : f_(f), defined_(f, nullptr) {}

  std::vector<VerifierError> run() {
    for (size_t i = 0; i < f_.params.size(); ++i)
      checkParam(f_.params[i]);
    for (size_t i = 0; i < f_.body.size(); ++i) {
      const Instruction &inst = *f_.body[i];
      where_ = "instruction " + std::to_string(i) + " (" + std::string(opcodeName(inst.op)) + ")";
      current_ = long(i);
      checkOperands(inst);
      checkImmediates(inst);
      checkTypes(inst);
      defined_[&inst] = &inst;
    }
    checkFrameInputs();
    current_ = -1;
    if (!f_.result)
      errors_.push_back({-1, "the function has no result (ret)"});
    else if (!isDefined(f_.result))
      errors_.push_back({-1, "the result is not an instruction of the function"});
    for (size_t k = 0; k < f_.partials.size(); ++k) {
      const Partial &d = f_.partials[k];
      for (size_t j = 0; j < k; ++j)
        if (f_.partials[j].param == d.param && f_.partials[j].component == d.component)
          errors_.push_back({-1, "two partials with respect to the same parameter component"});
      if (!d.value || !isDefined(d.value))
        errors_.push_back({-1, "a partial is not an instruction of the function"});
      else if (f_.result && d.value->type != f_.result->type)
        errors_.push_back({-1, "a partial's type is not the result's"});
      if (d.param >= f_.params.size() || d.component >= (f_.params[d.param].kind == ParamKind::Color ? 3u : 1u))
        errors_.push_back({-1, "a partial names no parameter component of the function"});
    }
    return std::move(errors_);
  }

private:
  void fail(const std::string &what) { errors_.push_back({current_, where_ + ": " + what}); }

  // T and B are arguments only of a function whose header says `tangents`:
  // a target's signature has no T where it does not, so a live read of
  // either would print a name that is not declared.
  void checkFrameInputs() {
    if (f_.tangentFrame || !f_.result)
      return;
    InstructionSet live = liveInstructions(f_);
    for (size_t i = 0; i < f_.body.size(); ++i) {
      const Instruction &inst = *f_.body[i];
      if (inst.op != Opcode::Input || !live.contains(&inst) || inst.index >= kBuiltinCount)
        continue;
      Builtin b = inst.builtin();
      if (b == Builtin::T || b == Builtin::B) {
        where_ = "instruction " + std::to_string(i) + " (input)";
        current_ = long(i);
        fail(std::string("reads ") + builtinName(b) +
             ", but the function's header does not declare the tangent frame ('tangents' after its name)");
      }
    }
  }

  void checkParam(const Parameter &p) {
    where_ = "parameter @" + p.name;
    current_ = -1;
    if (ParameterProblem problem = checkParameterValues(p); !problem.message.empty())
      fail(problem.message);
  }

  void checkOperands(const Instruction &inst) {
    if (inst.numOperands != opcodeOperandCount(inst.op))
      fail("has " + std::to_string(inst.numOperands) + " operands, expected " +
           std::to_string(opcodeOperandCount(inst.op)));
    for (unsigned k = 0; k < inst.numOperands; ++k)
      if (!inst.operands[k] || !isDefined(inst.operands[k]))
        fail("operand " + std::to_string(k) + " is used before it is defined");
  }

  // Every field an instruction carries is printed in the textual IR or
  // unused and zero, so a pass sees the same IR from memory and from text.
  void checkImmediates(const Instruction &inst) {
    bool usesIndex = inst.op == Opcode::Param || inst.op == Opcode::Input || hasIndexImmediate(inst.op);
    if (!usesIndex && inst.index != 0)
      fail("carries an immediate (" + std::to_string(inst.index) + ") that its opcode does not have");
    if (inst.op != Opcode::Const) {
      if (inst.constant != std::array<double, 3>{0, 0, 0})
        fail("carries a constant value that its opcode does not have");
    } else if (inst.type == Type::Float && !sameBits(inst.constant[0], inst.constant[1], inst.constant[2])) {
      fail("a float constant holds its number in all three lanes");
    }
    for (unsigned k = inst.numOperands; k < inst.operands.size(); ++k)
      if (inst.operands[k])
        fail("has an operand beyond its operand count");
  }
  static bool sameBits(double a, double b, double c) {
    return std::memcmp(&a, &b, sizeof a) == 0 && std::memcmp(&a, &c, sizeof a) == 0;
  }

  Type operandType(const Instruction &inst, unsigned k) const {
    return inst.operands[k] ? inst.operands[k]->type : Type::Float;
  }

  void expect(const Instruction &inst, unsigned k, Type t) {
    if (k < inst.numOperands && operandType(inst, k) != t)
      fail("operand " + std::to_string(k) + " must be a " + typeName(t));
  }

  void checkTypes(const Instruction &inst) {
    switch (opcodeKind(inst.op)) {
    case OpcodeKind::Leaf:
      if (inst.op == Opcode::Param) {
        if (inst.index >= f_.params.size())
          fail("names no parameter");
        else if (f_.params[inst.index].type() != inst.type)
          fail("its type differs from the parameter's");
      } else if (inst.op == Opcode::Input) {
        if (inst.index >= kBuiltinCount)
          fail("names no builtin");
        else if (inst.type != Type::Vec3)
          fail("a builtin vector is a vec3");
      }
      return;
    case OpcodeKind::Elementwise:
      for (unsigned k = 0; k < inst.numOperands; ++k)
        expect(inst, k, inst.type);
      if ((inst.op == Opcode::ApproxExp2 || inst.op == Opcode::ApproxLog2) &&
          !findApproximation(inst.op == Opcode::ApproxExp2, inst.index))
        fail("no polynomial of degree " + std::to_string(inst.index) + " for " + std::string(opcodeName(inst.op)));
      return;
    case OpcodeKind::Logic:
      if (inst.type != Type::Float)
        fail("a comparison or logic result is a float");
      for (unsigned k = 0; k < inst.numOperands; ++k)
        expect(inst, k, Type::Float);
      return;
    case OpcodeKind::Special:
      break;
    }
    auto result = [&](Type t) {
      if (inst.type != t)
        fail(std::string("its result must be a ") + typeName(t));
    };
    switch (inst.op) {
    case Opcode::Select:
      expect(inst, 0, Type::Float);
      expect(inst, 1, inst.type);
      expect(inst, 2, inst.type);
      break;
    case Opcode::Splat:
      expect(inst, 0, Type::Float);
      result(Type::Vec3);
      break;
    case Opcode::Extract:
      expect(inst, 0, Type::Vec3);
      result(Type::Float);
      if (inst.index > 2)
        fail("the component must be 0, 1 or 2");
      break;
    case Opcode::MakeVec3:
      for (unsigned k = 0; k < 3; ++k)
        expect(inst, k, Type::Float);
      result(Type::Vec3);
      break;
    case Opcode::Dot:
      expect(inst, 0, Type::Vec3);
      expect(inst, 1, Type::Vec3);
      result(Type::Float);
      break;
    case Opcode::Length:
      expect(inst, 0, Type::Vec3);
      result(Type::Float);
      break;
    case Opcode::Normalize:
      expect(inst, 0, Type::Vec3);
      result(Type::Vec3);
      break;
    case Opcode::Cross:
    case Opcode::Reflect:
      expect(inst, 0, Type::Vec3);
      expect(inst, 1, Type::Vec3);
      result(Type::Vec3);
      break;
    case Opcode::Fresnel:
      expect(inst, 0, inst.type);
      expect(inst, 1, Type::Float);
      break;
    case Opcode::Hemisphere: // value, cos_i, cos_o
      expect(inst, 0, inst.type);
      expect(inst, 1, Type::Float);
      expect(inst, 2, Type::Float);
      break;
    // Their kinds' rules, above.
#define BRDF_Leaf_OPCODE(Enum, ...) case Opcode::Enum:
#define BRDF_Elementwise_OPCODE(Enum, ...) case Opcode::Enum:
#define BRDF_Logic_OPCODE(Enum, ...) case Opcode::Enum:
#include "brdf/Opcodes.def"
      break;
    }
  }

  const Function &f_;
  // Each id's instruction once the walk has passed it; comparing the pointer
  // (not only the id) catches an operand from another function.
  InstructionMap<const Instruction *> defined_;
  bool isDefined(const Instruction *x) const { return std::as_const(defined_)[x] == x; }
  std::vector<VerifierError> errors_;
  std::string where_;
  long current_ = -1;
};
} // namespace

ParameterProblem checkParameterValues(const Parameter &p) {
  // What the language accepts for a parameter (language.md, "Parameters"),
  // so that no emitter has to write a literal its language lacks (GLSL has
  // no 'inf').
  unsigned components = p.kind == ParamKind::Color ? 3 : 1;
  for (unsigned k = 0; k < components; ++k)
    if (!std::isfinite(p.defaultValue[k]))
      return {"its default " + formatShortest(p.defaultValue[k]) + " is not a finite number", false};
  if (p.kind == ParamKind::Bool && p.defaultValue[0] != 0 && p.defaultValue[0] != 1)
    return {"the default of a bool parameter is 0 or 1 (false or true), not " + formatShortest(p.defaultValue[0]),
            false};
  if (!p.range)
    return {};
  if (p.kind == ParamKind::Bool)
    return {"a bool parameter takes no range", true};
  auto [lo, hi] = *p.range;
  std::string range = "[" + formatShortest(lo) + ", " + formatShortest(hi) + "]";
  if (!std::isfinite(lo) || !std::isfinite(hi))
    return {"its range " + range + " has an end that is not a finite number", true};
  if (lo > hi)
    return {"its range " + range + " is empty: its minimum is greater than its maximum", true};
  for (unsigned k = 0; k < components; ++k)
    if (p.defaultValue[k] < lo || p.defaultValue[k] > hi)
      return {"its default " + formatShortest(p.defaultValue[k]) + " is outside its range " + range, false};
  return {};
}

std::vector<VerifierError> verifyFunction(const Function &f) { return Verifier(f).run(); }

} // namespace brdf
