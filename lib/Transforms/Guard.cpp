// guard: removes NaN and Inf at degenerate inputs without changing the BRDF
// anywhere else. The range analysis (include/brdf/RangeAnalysis.h) says
// where an operand can leave its operation's domain; each rule inserts the
// smallest fix a careful graphics programmer writes, after a production
// renderer's precedent (docs/passes.md, "guard's rules"):
//
//   H (= normalize(I + O))    select(|I+O|^2 > tiny, normalize(I+O), N): H stays a unit vector
//   normalize(v), |v| -> 0    the same select
//   x / y, y can be 0         max(y, eps) | min(y, -eps) | select(|y| < eps, eps, y)  pbrt's "cos = 0: return 0"
//   sqrt(x), x can be < 0     sqrt(max(x, 0))                              pbrt-v4 SafeSqrt
//   inversesqrt(x), x <= 0    inversesqrt(max(x, tiny))
//   log(x), log2(x), x <= 0   log(max(x, tiny))
//   pow(x, y), x < 0          pow(max(x, 0), y) (max(x, tiny) when y <= 0 is possible)  Filament's saturate(NoH)
//   acos(x), asin(x), |x|>1   acos(clamp(x, -1, 1))                        pbrt-v4 SafeACos / SafeASin
//   exp(x), exp2(x) overflow  exp(min(x, 88)), exp2(min(x, 127))
// and, for fp16 (mediump) only, 1 - dot(u, v)^2 -> |cross(u, v)|^2 for unit
// u, v, which does not cancel near dot = 1 (Filament's D_GGX for mediump).
//
// eps and tiny are far below any value these operands take away from the
// degenerate points, so values there do not change; in float 1/eps times
// a numerator of up to 1e18 stays finite.
#include "brdf/ExpressionPrinter.h"
#include "brdf/InstructionMap.h"
#include "brdf/NumberFormat.h"
#include "brdf/Pass.h"
#include "brdf/RangeAnalysis.h"
#include "brdf/Rewriter.h"
#include <map>
#include <tuple>

namespace brdf {

namespace {

struct Epsilons {
  double divisor, tiny, expCeiling, exp2Ceiling;
};
// fp16's smallest normal is 6.1e-5 and its largest value 65504.
constexpr Epsilons kFloat{1e-20, 1e-30, 88, 127};
constexpr Epsilons kHalf{6.2e-5, 6.2e-5, 11, 15};

std::string rangeText(Interval v) { return "[" + formatShortest(v.lo) + ", " + formatShortest(v.hi) + "]"; }

class Guard final : public Pass {
public:
  explicit Guard(const PassOptions &options)
      : options_(options), eps_(options.precision == PassOptions::Precision::Half ? kHalf : kFloat) {}
  std::string_view name() const override { return "guard"; }

  bool run(Function &f) override {
    f_ = &f;
    Rewriter r(f);
    r_ = &r;
    ranges_ = InstructionMap<ValueRange>(f);
    guarded_.clear();
    findGuardedNormalizes(f);
    bool changed = r.run([&](Instruction &inst) -> Instruction * {
      Instruction *replacement = visit(inst);
      if (!replacement)
        ranges_[&inst] = rangeOf(inst);
      return replacement;
    });
    r_ = nullptr;
    return changed;
  }

private:
  PassOptions options_;
  Epsilons eps_;
  Function *f_ = nullptr;
  Rewriter *r_ = nullptr;
  InstructionMap<ValueRange> ranges_;
  // One guard per value, rule and, where the guard reads it too, the
  // operation's other operand (pow's exponent).
  std::map<std::tuple<Instruction *, int, Instruction *>, Instruction *> guarded_;
  InstructionSet guardedNormalizes_;

  // normalize(v) already under select(dot(v, v) > c, normalize(v), 0):
  // this pass's own form, which a second run must leave alone.
  void findGuardedNormalizes(const Function &f) {
    guardedNormalizes_ = InstructionSet(f);
    for (const auto &inst : f.body) {
      if (inst->op != Opcode::Select || inst->operands[1]->op != Opcode::Normalize)
        continue;
      const Instruction *cond = inst->operands[0], *v = inst->operands[1]->operands[0];
      auto c = cond->op == Opcode::Gt ? uniformConstantValue(cond->operands[1]) : std::nullopt;
      const Instruction *d = cond->op == Opcode::Gt ? cond->operands[0] : nullptr;
      if (c && *c > 0 && d->op == Opcode::Dot && d->operands[0] == v && d->operands[1] == v)
        guardedNormalizes_.insert(inst->operands[1]);
    }
  }

  ValueRange rangeOf(const Instruction &inst) { return transferRange(inst, *f_, ranges_); }
  const ValueRange &range(Instruction *x) { return ranges_.at(x); }

  Instruction *make(Opcode op, Type type, std::initializer_list<Instruction *> operands) {
    Instruction *x = r_->create(op, type, operands);
    ranges_[x] = rangeOf(*x);
    return x;
  }
  Instruction *constant(double value, Type like) {
    Instruction *c = r_->constFloat(value);
    ranges_[c] = rangeOf(*c);
    if (like == Type::Float)
      return c;
    return make(Opcode::Splat, Type::Vec3, {c});
  }
  Instruction *input(Builtin b) {
    Instruction *x = r_->input(b);
    ranges_[x] = rangeOf(*x);
    return x;
  }
  void remark(const Instruction &at, std::string message) {
    if (options_.remarks)
      options_.remarks->push_back({"guard", at.loc, std::move(message)});
  }
  std::string describe(const Instruction *x) { return "`" + describeExpression(*f_, x) + "`"; }

  // normalize(v) if |v|^2 > tiny, else `fallback` (the zero vector when
  // null): normalize's degenerate case.
  Instruction *safeNormalize(Instruction *v, Instruction *fallback = nullptr) {
    Instruction *lengthSquared = make(Opcode::Dot, Type::Float, {v, v});
    Instruction *nonDegenerate = make(Opcode::Gt, Type::Float, {lengthSquared, constant(eps_.tiny, Type::Float)});
    Instruction *unit = make(Opcode::Normalize, Type::Vec3, {v});
    if (!fallback) {
      fallback = r_->constVec3(0, 0, 0);
      ranges_[fallback] = rangeOf(*fallback);
    }
    return make(Opcode::Select, Type::Vec3, {nonDegenerate, unit, fallback});
  }

  Instruction *divisorAwayFromZero(Instruction *y) {
    if (y->op == Opcode::Splat) // a float divisor broadcast: guard the float
      return make(Opcode::Splat, Type::Vec3, {divisorAwayFromZero(y->operands[0])});
    Interval v = range(y).value;
    Type t = y->type;
    if (v.lo >= 0)
      return make(Opcode::Max, t, {y, constant(eps_.divisor, t)});
    if (v.hi <= 0)
      return make(Opcode::Min, t, {y, constant(-eps_.divisor, t)});
    auto lane = [&](Instruction *s) {
      Instruction *small = make(Opcode::Lt, Type::Float, {make(Opcode::Abs, Type::Float, {s}), constant(eps_.divisor, Type::Float)});
      return make(Opcode::Select, Type::Float, {small, constant(eps_.divisor, Type::Float), s});
    };
    if (t == Type::Float)
      return lane(y);
    // Extract's component is an immediate: set on each before its range.
    Instruction *parts[3];
    for (unsigned k = 0; k < 3; ++k) {
      Instruction *e = r_->extract(y, k);
      ranges_[e] = rangeOf(*e);
      parts[k] = lane(e);
    }
    return make(Opcode::MakeVec3, Type::Vec3, {parts[0], parts[1], parts[2]});
  }

  // select(floor(y) == y, x, clamped), lane by lane for a vec3 exponent:
  // the base as written where the power is whole (defined for any x).
  Instruction *keepAtWholeExponent(Instruction *x, Instruction *y, Instruction *clamped) {
    auto lane = [&](Instruction *xs, Instruction *ys, Instruction *cs) {
      Instruction *floorY = make(Opcode::Floor, Type::Float, {ys});
      return make(Opcode::Select, xs->type, {make(Opcode::Eq, Type::Float, {floorY, ys}), xs, cs});
    };
    if (x->type == Type::Float)
      return lane(x, y, clamped);
    if (y->op == Opcode::Splat) // one exponent for the three lanes
      return lane(x, y->operands[0], clamped);
    Instruction *parts[3];
    for (unsigned k = 0; k < 3; ++k) {
      Instruction *lanes[3];
      for (Instruction **slot = lanes; Instruction *v : {x, y, clamped}) {
        Instruction *e = r_->extract(v, k);
        ranges_[e] = rangeOf(*e);
        *slot++ = e;
      }
      parts[k] = lane(lanes[0], lanes[1], lanes[2]);
    }
    return make(Opcode::MakeVec3, Type::Vec3, {parts[0], parts[1], parts[2]});
  }

  // select(|x| < tiny, tiny, x), lane by lane.
  Instruction *awayFromZero(Instruction *x) {
    Instruction *magnitude = make(Opcode::Abs, x->type, {x});
    Instruction *tiny = constant(eps_.tiny, x->type);
    if (x->type == Type::Float)
      return make(Opcode::Select, Type::Float, {make(Opcode::Lt, Type::Float, {magnitude, tiny}), tiny, x});
    Instruction *parts[3];
    for (unsigned k = 0; k < 3; ++k) {
      Instruction *lane = r_->extract(x, k);
      ranges_[lane] = rangeOf(*lane);
      parts[k] = awayFromZero(lane);
    }
    return make(Opcode::MakeVec3, Type::Vec3, {parts[0], parts[1], parts[2]});
  }

  // Whether `base` is keepAtWholeExponent's select for the exponent `y`.
  static bool isWholeExponentGuard(const Instruction *base, const Instruction *y) {
    auto isLaneGuard = [](const Instruction *b, const Instruction *ys) {
      if (b->op != Opcode::Select || b->operands[0]->op != Opcode::Eq)
        return false;
      const Instruction *eq = b->operands[0];
      return eq->operands[1] == ys && eq->operands[0]->op == Opcode::Floor && eq->operands[0]->operands[0] == ys;
    };
    if (y->op == Opcode::Splat)
      return isLaneGuard(base, y->operands[0]);
    if (base->type == Type::Float)
      return isLaneGuard(base, y);
    if (base->op != Opcode::MakeVec3)
      return false;
    for (unsigned k = 0; k < 3; ++k) {
      const Instruction *lane = base->operands[k];
      if (lane->op != Opcode::Select || lane->operands[0]->op != Opcode::Eq)
        return false;
      const Instruction *ys = lane->operands[0]->operands[1];
      if (ys->op != Opcode::Extract || ys->operands[0] != y || ys->index != k || !isLaneGuard(lane, ys))
        return false;
    }
    return true;
  }

  // Replaces operand k of `inst` by fix(operand), once per value and rule
  // (and per `alsoReads`, the other value the fix reads, if any: pow's
  // guarded base depends on its exponent, so two pows of one base with
  // different exponents need two guards).
  template <class Fix>
  void guardOperand(Instruction &inst, unsigned k, int rule, Fix fix, const std::string &why,
                    Instruction *alsoReads = nullptr) {
    Instruction *x = inst.operands[k];
    auto [it, fresh] = guarded_.try_emplace({x, rule, alsoReads}, nullptr);
    if (fresh) {
      it->second = fix(x);
      remark(inst, why);
    }
    r_->setOperand(inst, k, it->second);
  }

  // Whether a divisor can be 0 in the target precision: in fp16 anything
  // smaller than the epsilon flushes to 0 or loses its precision.
  bool mayVanish(const ValueRange &r) const {
    if (options_.precision == PassOptions::Precision::Half)
      return r.minMagnitude < eps_.divisor; // the range analysis folds the interval's own bound in
    return r.mayBeZero();
  }

  // A unit vector, or this pass's guarded normalize (unit except at the
  // degenerate point, where it is 0 and any rewrite is as good).
  bool isUnitVector(Instruction *x) {
    const Interval &len = range(x).length;
    if (x->type == Type::Vec3 && len.lo == 1 && len.hi == 1)
      return true;
    return x->op == Opcode::Select && x->operands[1]->op == Opcode::Normalize && x->operands[2]->op == Opcode::Const &&
           uniformConstantValue(x->operands[2]) == 0.0;
  }

  Instruction *visit(Instruction &inst) {
    const char *opName = opcodeName(inst.op).data();
    switch (inst.op) {
    case Opcode::Input:
      if (inst.builtin() != Builtin::H)
        return nullptr;
      // N rather than 0 keeps H a unit vector, so N.H^2 + |N x H|^2 and
      // every microfacet denominator built from them stay away from 0.
      remark(inst, "H = normalize(I + O) is undefined at I = -O: it becomes N there, so H stays a unit vector");
      {
        // One statement per instruction: the order of a call's arguments is
        // unspecified, and the IR must not depend on the compiler that built
        // brdfc (a braced list, as in make's operands, is ordered).
        Instruction *sum = make(Opcode::Add, Type::Vec3, {input(Builtin::I), input(Builtin::O)});
        Instruction *normal = input(Builtin::N);
        return safeNormalize(sum, normal);
      }
    case Opcode::Normalize:
      if (range(inst.operands[0]).length.lo > 0 || guardedNormalizes_.contains(&inst))
        return nullptr;
      remark(inst, "normalize of " + describe(inst.operands[0]) + ", which can be the zero vector: "
                   "the zero vector there (pbrt: a degenerate half vector contributes nothing)");
      return safeNormalize(inst.operands[0]);
    case Opcode::Div:
      if (mayVanish(range(inst.operands[1])))
        guardOperand(inst, 1, 0, [&](Instruction *y) { return divisorAwayFromZero(y); },
                     "division by " + describe(inst.operands[1]) + ", which can be 0 (range " +
                         rangeText(range(inst.operands[1]).value) + "): divisor kept " + formatShortest(eps_.divisor) +
                         " away from 0 (pbrt returns 0 where a cosine is 0; Filament clamps NoV away from 0)");
      return nullptr;
    case Opcode::Sqrt:
      if (range(inst.operands[0]).value.lo < 0)
        guardOperand(inst, 0, 1, [&](Instruction *x) { return make(Opcode::Max, x->type, {x, constant(0, x->type)}); },
                     "sqrt of " + describe(inst.operands[0]) + ", which can be negative (range " +
                         rangeText(range(inst.operands[0]).value) + "): sqrt(max(x, 0)) (pbrt-v4 SafeSqrt)");
      return nullptr;
    case Opcode::InverseSqrt:
    case Opcode::Log:
    case Opcode::Log2:
      if (range(inst.operands[0]).value.lo <= 0)
        guardOperand(inst, 0, 2, [&](Instruction *x) { return make(Opcode::Max, x->type, {x, constant(eps_.tiny, x->type)}); },
                     std::string(opName) + " of " + describe(inst.operands[0]) + ", which can be 0 or negative (range " +
                         rangeText(range(inst.operands[0]).value) + "): " + opName + "(max(x, " +
                         formatShortest(eps_.tiny) + "))");
      return nullptr;
    case Opcode::Pow: {
      // The language defines pow(x, y) for x < 0 when y is whole (pow(-0.9, 2)
      // = 0.81): only a fractional y at x < 0 is NaN, and only there may the
      // base change. pow(0, y <= 0) is 1 or inf; its floor keeps it finite.
      if (isWholeExponentGuard(inst.operands[0], inst.operands[1]))
        return nullptr; // this pass's own form, from an earlier run
      Interval base = range(inst.operands[0]).value, exponent = range(inst.operands[1]).value;
      // Under @hemisphere N.H is positive but for rounding, where its pow
      // is 0 to float precision: a max is enough (what a hand-written
      // shader does), with no whole-exponent select.
      if (base.lo < 0 && exponent.lo > 0 &&
          hemisphereCosine(*inst.operands[0], *f_) == HemisphereCosine::Rounded) {
        guardOperand(inst, 0, 1, [&](Instruction *x) { return make(Opcode::Max, x->type, {x, constant(0, x->type)}); },
                     "pow of " + describe(inst.operands[0]) + ", positive under @hemisphere but for rounding (range " +
                         rangeText(base) + "): pow(max(x, 0), y)");
        return nullptr;
      }
      bool wholeExponent = exponent.isPoint() && std::floor(exponent.lo) == exponent.lo;
      bool negativeBase = base.lo < 0 && !wholeExponent;
      bool zeroToNonPositive = base.contains(0) && exponent.lo <= 0 && !wholeExponent;
      if (negativeBase || zeroToNonPositive) {
        double floor = zeroToNonPositive || exponent.lo <= 0 ? eps_.tiny : 0;
        bool fractionalExponent = exponent.isPoint() && !wholeExponent;
        Instruction *y = inst.operands[1];
        guardOperand(inst, 0, floor == 0 ? 3 : 4,
                     [&](Instruction *x) {
                       Instruction *clamped = make(Opcode::Max, x->type, {x, constant(floor, x->type)});
                       if (fractionalExponent)
                         return clamped;
                       // A whole y <= 0 at x = 0 is 1 or inf: x keeps its sign
                       // but stays the epsilon away from 0 there.
                       Instruction *whole = floor == 0 ? x : awayFromZero(x);
                       return keepAtWholeExponent(whole, y, clamped);
                     },
                     "pow of " + describe(inst.operands[0]) + " (range " + rangeText(base) + ") to the power " +
                         describe(inst.operands[1]) + " (range " + rangeText(exponent) + "): pow(max(x, " +
                         formatShortest(floor) + "), y)" + (fractionalExponent ? "" : " where y is fractional") +
                         " (Filament clamps NoH to [0, 1] before pow)",
                     fractionalExponent ? nullptr : y);
      }
      return nullptr;
    }
    case Opcode::Acos:
    case Opcode::Asin: {
      Interval v = range(inst.operands[0]).value;
      if (v.lo < -1 || v.hi > 1)
        guardOperand(inst, 0, 5,
                     [&](Instruction *x) {
                       return make(Opcode::Clamp, x->type, {x, constant(-1, x->type), constant(1, x->type)});
                     },
                     std::string(opName) + " of " + describe(inst.operands[0]) + ", which rounding can push past ±1 (range " +
                         rangeText(v) + "): " + opName + "(clamp(x, -1, 1)) (pbrt-v4 Safe" +
                         (inst.op == Opcode::Acos ? "ACos" : "ASin") + ")");
      return nullptr;
    }
    case Opcode::Exp:
    case Opcode::Exp2: {
      double ceiling = inst.op == Opcode::Exp ? eps_.expCeiling : eps_.exp2Ceiling;
      if (range(inst.operands[0]).value.hi > ceiling)
        guardOperand(inst, 0, 6, [&](Instruction *x) { return make(Opcode::Min, x->type, {x, constant(ceiling, x->type)}); },
                     std::string(opName) + " of " + describe(inst.operands[0]) + " can overflow (range " +
                         rangeText(range(inst.operands[0]).value) + "): " + opName + "(min(x, " +
                         formatShortest(ceiling) + "))");
      return nullptr;
    }
    case Opcode::Sub:
      return options_.precision == PassOptions::Precision::Half ? sineSquared(inst) : nullptr;
    // Finite for finite operands, or (tan near an odd multiple of pi/2,
    // which no float reaches exactly) large but finite: nothing to guard.
    // smoothstep(e, e, x) divides by 0 as GLSL's does; the language leaves
    // it undefined, and no example writes it. No default: an opcode added
    // to Opcodes.def with Guard None comes here; one with Guard Custom
    // needs its case above (-Werror=switch).
#define BRDF_OPCODE(Enum, Spelling, NumOperands, Kind, Property, Rounding, Range, Frame, Guard, ...) \
  BRDF_GUARD_##Guard(Enum)
#define BRDF_GUARD_None(Enum) case Opcode::Enum:
#define BRDF_GUARD_Custom(Enum)
#include "brdf/Opcodes.def"
#undef BRDF_GUARD_None
#undef BRDF_GUARD_Custom
      return nullptr;
    }
    return nullptr;
  }

  // 1 - dot(u, v)^2 for unit u and v is |u x v|^2, which keeps its
  // precision where dot(u, v) -> 1 and fp16 cancels to 0.
  Instruction *sineSquared(Instruction &inst) {
    auto one = uniformConstantValue(inst.operands[0]);
    Instruction *sq = inst.operands[1];
    if (!one || *one != 1 || inst.type != Type::Float || sq->op != Opcode::Mul || sq->operands[0] != sq->operands[1])
      return nullptr;
    Instruction *d = sq->operands[0];
    if (d->op != Opcode::Dot || !isUnitVector(d->operands[0]) || !isUnitVector(d->operands[1]))
      return nullptr;
    remark(inst, describe(&inst) + " cancels in fp16 where " + describe(d) + " -> 1: rewritten as |cross|^2");
    Instruction *c = make(Opcode::Cross, Type::Vec3, {d->operands[0], d->operands[1]});
    return make(Opcode::Dot, Type::Float, {c, c});
  }
};

} // namespace

std::unique_ptr<Pass> createGuard(const PassOptions &options) { return std::make_unique<Guard>(options); }

} // namespace brdf
