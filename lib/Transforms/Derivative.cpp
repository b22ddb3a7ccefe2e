// Forward mode: for each chosen parameter component, one sweep over the
// body in definition order gives every instruction's tangent (its
// derivative with respect to that component) from its operands' tangents,
// by the row's Derivative column. A tangent that is structurally zero (the
// instruction does not depend on the parameter) is a null Term and costs
// nothing, so a gradient is as large as the part of the formula that
// depends on each parameter. Reverse mode is not needed: BRDFs have a
// handful of parameters, and CSE merges what the sweeps share.
#include "brdf/Derivative.h"
#include "brdf/IRBuilder.h"
#include "brdf/InstructionMap.h"
#include "brdf/Spelling.h"
#include <cassert>
#include <numbers>

namespace brdf {

namespace {

// The builder every Term operation creates its instruction with: the one
// of the sweep in progress (a sweep is single-threaded, and the table's
// expressions read best without a builder argument).
thread_local IRBuilder *currentBuilder = nullptr;

constexpr double kLn2 = std::numbers::ln2;

// A value in a rule: a primal instruction or a tangent; null is an exact
// zero that every operation below propagates without creating anything.
struct Term {
  Term() = default;
  Term(Instruction *value) : v(value) {}
  Term(double constant) : v(currentBuilder->constFloat(constant)) {}
  Instruction *v = nullptr;
};

Instruction *elementwise(Opcode op, std::initializer_list<Instruction *> operands) {
  return currentBuilder->elementwise(op, operands);
}
// An exact zero of `like`'s type, where an operation needs an operand.
Instruction *zeroLike(Instruction *like) {
  return currentBuilder->broadcast(currentBuilder->constFloat(0), like->type);
}
// The operations below apply to primal values only (never null).
Term primal(Opcode op, Term x) {
  assert(x.v && "a nonlinear operation of a tangent");
  return elementwise(op, {x.v});
}

Term operator+(Term x, Term y) { return !x.v ? y : !y.v ? x : Term(elementwise(Opcode::Add, {x.v, y.v})); }
Term operator-(Term x) { return x.v ? Term(elementwise(Opcode::Neg, {x.v})) : x; }
Term operator-(Term x, Term y) { return !y.v ? x : !x.v ? -y : Term(elementwise(Opcode::Sub, {x.v, y.v})); }
Term operator*(Term x, Term y) { return x.v && y.v ? Term(elementwise(Opcode::Mul, {x.v, y.v})) : Term(); }
Term operator/(Term x, Term y) {
  assert(y.v && "a division by a tangent");
  return x.v ? Term(elementwise(Opcode::Div, {x.v, y.v})) : Term();
}
// A double beside a tangent that may be zero: no constant is made for it.
Term operator*(double k, Term y) { return y.v ? Term(k) * y : Term(); }

Term sin(Term x) { return primal(Opcode::Sin, x); }
Term cos(Term x) { return primal(Opcode::Cos, x); }
Term sqrt(Term x) { return primal(Opcode::Sqrt, x); }
Term sign(Term x) { return primal(Opcode::Sign, x); }
// Lane k of x (a float is the same in every lane).
Instruction *lane(Instruction *x, unsigned k) { return x->type == Type::Vec3 ? currentBuilder->extract(x, k) : x; }
// A comparison or logic operation. The IR compares floats only, so between
// colours it is taken lane by lane, and the condition is a vec3 of 1 or 0
// that choose() reads lane by lane: each channel follows its own branch.
Term logic(Opcode op, Term x, Term y) {
  if (x.v->type == Type::Float && y.v->type == Type::Float)
    return elementwise(op, {x.v, y.v});
  Instruction *lanes[3];
  for (unsigned k = 0; k < 3; ++k)
    lanes[k] = currentBuilder->create(op, Type::Float, {lane(x.v, k), lane(y.v, k)});
  return currentBuilder->create(Opcode::MakeVec3, Type::Vec3, {lanes[0], lanes[1], lanes[2]});
}
Term less(Term x, Term y) { return logic(Opcode::Lt, x, y); }
Term either(Term x, Term y) { return logic(Opcode::Or, x, y); }
Term maximum(Term x, Term y) { return elementwise(Opcode::Max, {x.v, y.v}); }
// x where `condition` holds, else y: the branch the value took.
Term choose(Term condition, Term x, Term y) {
  if (!x.v && !y.v)
    return {};
  Instruction *ifTrue = x.v ? x.v : zeroLike(y.v), *ifFalse = y.v ? y.v : zeroLike(x.v);
  if (condition.v->type == Type::Float)
    return currentBuilder->select(condition.v, ifTrue, ifFalse);
  Instruction *lanes[3];
  for (unsigned k = 0; k < 3; ++k)
    lanes[k] = currentBuilder->select(lane(condition.v, k), lane(ifTrue, k), lane(ifFalse, k));
  return currentBuilder->create(Opcode::MakeVec3, Type::Vec3, {lanes[0], lanes[1], lanes[2]});
}
Term dot(Term x, Term y) {
  return x.v && y.v ? Term(currentBuilder->create(Opcode::Dot, Type::Float, {x.v, y.v})) : Term();
}
Term cross(Term x, Term y) {
  return x.v && y.v ? Term(currentBuilder->create(Opcode::Cross, Type::Vec3, {x.v, y.v})) : Term();
}
Term length(Term x) { return currentBuilder->create(Opcode::Length, Type::Float, {x.v}); }
Term splat(Term x) { return x.v ? Term(currentBuilder->splat(x.v)) : Term(); }
Term extract(Term x, unsigned component) { return x.v ? Term(currentBuilder->extract(x.v, component)) : Term(); }
Term vec3(Term x, Term y, Term z) {
  if (!x.v && !y.v && !z.v)
    return {};
  auto lane = [](Term t) { return t.v ? t.v : currentBuilder->constFloat(0); };
  return currentBuilder->create(Opcode::MakeVec3, Type::Vec3, {lane(x), lane(y), lane(z)});
}
Term hemisphere(Term value, Term cosI, Term cosO) {
  return value.v ? Term(currentBuilder->create(Opcode::Hemisphere, value.v->type, {value.v, cosI.v, cosO.v}))
                 : Term();
}
// smoothstep(e0, e1, x) = t^2 (3 - 2t) with t the clamped ramp
// (x - e0) / (e1 - e0): its slope in t, 6 t (1 - t), is 0 where the clamp
// holds t at 0 or 1, so the ramp's own derivative needs no clamp.
Term ramp(Term e0, Term e1, Term x) { return (x - e0) / (e1 - e0); }
Term smoothstepSlope(Term e0, Term e1, Term x) {
  Term t = primal(Opcode::Saturate, ramp(e0, e1, x));
  return 6.0 * t * (1.0 - t);
}

// d pow(a, b) = b a^(b-1) da + a^b ln(a) db. The exponent's term is 0
// where a <= 0: there a^b is 0 (a = 0) or defined only at whole b, where
// it has no derivative in b; docs/derivatives.md states both.
Term powRule(Term a, Term b, Term r, Term da, Term db) {
  Term out;
  if (da.v)
    out = b * Term(elementwise(Opcode::Pow, {a.v, (b - 1.0).v})) * da;
  if (db.v)
    out = out + choose(less(0.0, a), r * Term(elementwise(Opcode::Log, {a.v})), Term(0.0)) * db;
  return out;
}

class Sweep {
public:
  Sweep(Function &f, unsigned param, unsigned component)
      : f_(f), param_(param), component_(component), tangent_(f, nullptr) {}

  Instruction *run(const std::vector<Instruction *> &body) {
    for (Instruction *inst : body) {
      currentBuilder->setLocation(inst->loc);
      tangent_[inst] = rule(*inst).v;
    }
    Instruction *d = tangent_[f_.result];
    return d ? d : zeroLike(f_.result);
  }

private:
  Term rule(const Instruction &inst) {
    auto operand = [&](unsigned k) { return k < inst.numOperands ? Term(inst.operands[k]) : Term(); };
    auto tangent = [&](unsigned k) { return k < inst.numOperands ? Term(tangent_[inst.operands[k]]) : Term(); };
    Term a = operand(0), b = operand(1), c = operand(2), r = Term(const_cast<Instruction *>(&inst));
    Term da = tangent(0), db = tangent(1), dc = tangent(2);
    // Most rules read only some of these.
    (void)c, (void)dc, (void)r;
    const unsigned immediate = inst.index;
#define Zero Term()
#define Custom custom(inst, a, b, r, da, db)
#define BRDF_OPCODE(Enum, Spelling, NumOperands, Kind, Property, Rounding, Range, Frame, Guard, Lowering, Call, Eval, \
                    Derivative)                                                                                    \
  case Opcode::Enum:                                                                                               \
    return Derivative;
    switch (inst.op) {
#include "brdf/Opcodes.def"
    }
#undef Zero
#undef Custom
    return {};
  }

  Term custom(const Instruction &inst, Term a, Term b, Term r, Term da, Term db) {
    switch (inst.op) {
    case Opcode::Param:
      if (inst.index != param_)
        return {};
      if (inst.type == Type::Float)
        return currentBuilder->constFloat(1);
      return currentBuilder->constVec3(component_ == 0, component_ == 1, component_ == 2);
    case Opcode::Pow:
      return powRule(a, b, r, da, db);
    default:
      // Fresnel is expanded before the sweeps (differentiate).
      assert(false && "an opcode whose Derivative is Custom without a case here");
      return {};
    }
  }

  Function &f_;
  unsigned param_, component_;
  InstructionMap<Instruction *> tangent_;
};

} // namespace

Expected<std::vector<unsigned>> gradientParameters(const Function &f, const std::vector<std::string> &names) {
  std::vector<bool> chosen(f.params.size(), names.empty());
  std::vector<std::string> candidates;
  for (const Parameter &p : f.params)
    if (p.kind != ParamKind::Bool)
      candidates.push_back(p.name);
  for (const std::string &name : names) {
    int index = f.findParam(name);
    if (index < 0) {
      std::string suggestion = closestMatch(name, candidates);
      return failure("'" + f.name + "' has no parameter '" + name + "'" +
                     (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)"));
    }
    if (f.params[index].kind == ParamKind::Bool)
      return failure("parameter '" + name + "' is a bool: it has no derivative");
    if (chosen[index])
      return failure("parameter '" + name + "' is named twice");
    chosen[index] = true;
  }
  std::vector<unsigned> out;
  for (size_t i = 0; i < f.params.size(); ++i)
    if (chosen[i] && f.params[i].kind != ParamKind::Bool)
      out.push_back(unsigned(i));
  return out;
}

Status differentiate(Function &f, const std::vector<std::string> &names, const PassOptions &options) {
  if (!f.result)
    return failure("the function has no result");
  Expected<std::vector<unsigned>> params = gradientParameters(f, names);
  if (!params)
    return failure(params.error());
  if (!f.partials.empty()) {
    // A .bir from brdf-opt --gradient: fine if it holds what is asked for.
    std::vector<unsigned> have;
    for (const Partial &d : f.partials)
      if (have.empty() || have.back() != d.param)
        have.push_back(d.param);
    if (have == *params)
      return {};
    return failure("the function has partial derivatives already, with respect to other parameters");
  }
  createPass("fresnel-inline", options)->run(f);
  const std::vector<Instruction *> body = f.body; // the sweeps append to f.body
  IRBuilder builder(f);
  IRBuilder *saved = std::exchange(currentBuilder, &builder);
  for (unsigned param : *params) {
    unsigned components = f.params[param].kind == ParamKind::Color ? 3 : 1;
    for (unsigned component = 0; component < components; ++component) {
      Sweep sweep(f, param, component);
      f.partials.push_back({param, component, sweep.run(body)});
    }
  }
  currentBuilder = saved;
  f.removeDeadInstructions();
  return {};
}

std::string partialName(const Function &f, const Partial &d) {
  const Parameter &p = f.params[d.param];
  if (p.kind != ParamKind::Color)
    return p.name;
  return p.name + "." + "rgb"[d.component];
}

} // namespace brdf
