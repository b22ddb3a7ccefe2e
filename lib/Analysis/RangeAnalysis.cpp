#include "brdf/RangeAnalysis.h"
#include <functional>
#include "brdf/Approximations.h"
#include "brdf/OpcodeSemantics.h"
#include <algorithm>
#include <numbers>

namespace brdf {

namespace {

constexpr double kInf = INFINITY;
// Relative outward widening for operations that round: a few float ulps,
// so float evaluation stays inside the interval (2^-20 ~ 9.5e-7).
constexpr double kRounding = 0x1p-20;

Interval all() { return {-kInf, kInf}; }
Interval point(double x) { return {x, x}; }
Interval hull(Interval a, Interval b) { return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)}; }

Interval widen(Interval a) {
  return {a.lo - std::fabs(a.lo) * kRounding, a.hi + std::fabs(a.hi) * kRounding};
}

// Products of bounds where a zero bound times an unbounded one is 0: the
// analysis describes finite values, and 0 times any finite value is 0.
double boundProduct(double a, double b) { return a == 0 || b == 0 ? 0 : a * b; }

Interval add(Interval a, Interval b) { return {a.lo + b.lo, a.hi + b.hi}; }
Interval sub(Interval a, Interval b) { return {a.lo - b.hi, a.hi - b.lo}; }
Interval neg(Interval a) { return {-a.hi, -a.lo}; }
Interval mul(Interval a, Interval b) {
  double c[4] = {boundProduct(a.lo, b.lo), boundProduct(a.lo, b.hi), boundProduct(a.hi, b.lo),
                 boundProduct(a.hi, b.hi)};
  return {*std::min_element(c, c + 4), *std::max_element(c, c + 4)};
}
Interval square(Interval a) {
  double m = a.maxMagnitude();
  double lo = a.contains(0) ? 0 : std::min(a.lo * a.lo, a.hi * a.hi);
  return {lo, m * m};
}
Interval absolute(Interval a) {
  if (a.lo >= 0)
    return a;
  if (a.hi <= 0)
    return neg(a);
  return {0, std::max(-a.lo, a.hi)};
}
// A lower bound on |x| for x in `a` (0 where the interval holds 0).
double magnitudeLowerBound(Interval a) { return a.lo > 0 ? a.lo : a.hi < 0 ? -a.hi : 0; }

Interval reciprocal(Interval y, double minMagnitude) {
  double m = std::max(minMagnitude, magnitudeLowerBound(y));
  if (m <= 0)
    return all();
  if (y.lo > 0 || y.hi < 0)
    return {1 / y.hi, 1 / y.lo};
  return {-1 / m, 1 / m};
}

// A monotone non-decreasing function applied to an interval.
template <class F> Interval increasing(Interval a, F fn) { return {fn(a.lo), fn(a.hi)}; }

double powBound(double x, double y) {
  if (x == 0)
    return y > 0 ? 0 : y == 0 ? 1 : kInf;
  return std::pow(x, y);
}

Interval power(Interval x, Interval y) {
  bool integerExponent = y.isPoint() && std::floor(y.lo) == y.lo;
  if (x.lo < 0 && !integerExponent)
    return all(); // a domain error, which the guard removes
  if (x.lo < 0) {
    // A constant integer exponent of a signed base.
    Interval m = absolute(x);
    double hi = powBound(m.hi, y.lo), lo = powBound(m.lo, y.lo);
    if (y.lo < 0)
      std::swap(hi, lo);
    double top = std::max(hi, lo);
    bool even = std::fmod(y.lo, 2) == 0;
    return even ? Interval{std::min(lo, hi), top} : Interval{-top, top};
  }
  double c[4] = {powBound(x.lo, y.lo), powBound(x.lo, y.hi), powBound(x.hi, y.lo), powBound(x.hi, y.hi)};
  Interval r{*std::min_element(c, c + 4), *std::max_element(c, c + 4)};
  if (y.contains(0))
    r = hull(r, point(1));
  return r;
}

// A monotone function (either way) applied to an interval, after clipping
// it to the function's domain: the row's Eval in double at the two ends.
template <class F> Interval monotone(Interval a, Interval domain, F fn) {
  double lo = fn(std::clamp(a.lo, domain.lo, domain.hi)), hi = fn(std::clamp(a.hi, domain.lo, domain.hi));
  return {std::min(lo, hi), std::max(lo, hi)};
}

// select(lt(abs(y), c), k, y) with c > 0 and k != 0 is never 0: the guard
// pass's form for a divisor of either sign.
double guardedSelectMagnitude(const Instruction &inst, const ValueRange *v) {
  const Instruction *cond = inst.operands[0];
  if (cond->op != Opcode::Lt || cond->operands[0]->op != Opcode::Abs ||
      cond->operands[0]->operands[0] != inst.operands[2])
    return 0;
  auto c = uniformConstantValue(cond->operands[1]);
  if (!c || *c <= 0)
    return 0;
  return std::min(*c, magnitudeLowerBound(v[1].value));
}

// x * x, and (k * x) * x in any order of the factors, is k x^2: a
// square is never negative, which the product of two independent
// intervals loses (`(1 - a2) * x * x` is what Smith's G1 and most
// microfacet denominators hold under a square root). In floats the
// rounded product keeps the sign of k x^2 too.
Interval productRange(const Instruction &inst, const InstructionMap<ValueRange> &ranges) {
  const Instruction *a = inst.operands[0], *b = inst.operands[1];
  Interval ra = ranges.at(a).value, rb = ranges.at(b).value;
  if (a == b)
    return square(ra);
  for (int flip = 0; flip < 2; ++flip, std::swap(a, b), std::swap(ra, rb)) {
    if (a->op != Opcode::Mul || a->type != inst.type)
      continue;
    for (unsigned k = 0; k < 2; ++k)
      if (a->operands[k] == b)
        return mul(ranges.at(a->operands[1 - k]).value, square(rb));
  }
  return mul(ra, rb);
}

} // namespace

HemisphereCosine hemisphereCosine(const Instruction &inst, const Function &f) {
  // The mask itself is never simplified (no pass has a rule for it) and
  // becomes a select only as a target prints it, so what is derived from
  // it here cannot remove it.
  if (!f.result || f.result->op != Opcode::Hemisphere || inst.op != Opcode::Dot)
    return HemisphereCosine::None;
  auto is = [](const Instruction *x, Builtin b) { return x->op == Opcode::Input && x->index == unsigned(b); };
  const Instruction *n = inst.operands[0], *v = inst.operands[1];
  if (is(v, Builtin::N))
    std::swap(n, v);
  if (!is(n, Builtin::N))
    return HemisphereCosine::None;
  if (is(v, Builtin::I) || is(v, Builtin::O))
    return HemisphereCosine::Exact;
  // A vector on N's side of the horizon there: H, R, N, a sum of such
  // vectors, its normalisation, a choice between two (the guard pass's
  // H at I = -O, which cannot happen there, is one).
  std::function<bool(const Instruction *, int)> above = [&](const Instruction *x, int depth) {
    if (x->op == Opcode::Input)
      return is(x, Builtin::I) || is(x, Builtin::O) || is(x, Builtin::H) || is(x, Builtin::R) || is(x, Builtin::N);
    if (depth == 0)
      return false;
    switch (x->op) {
    case Opcode::Normalize: return above(x->operands[0], depth - 1);
    case Opcode::Add: return above(x->operands[0], depth - 1) && above(x->operands[1], depth - 1);
    case Opcode::Select: return above(x->operands[1], depth - 1) && above(x->operands[2], depth - 1);
    default: return false;
    }
  };
  return above(v, 4) ? HemisphereCosine::Rounded : HemisphereCosine::None;
}

double Interval::maxMagnitude() const { return std::max(std::fabs(lo), std::fabs(hi)); }

ValueRange transferRange(const Instruction &inst, const Function &f, const InstructionMap<ValueRange> &ranges) {
  ValueRange v[3];
  for (unsigned k = 0; k < inst.numOperands; ++k)
    v[k] = ranges.at(inst.operands[k]);
  ValueRange r;
  auto a = [&] { return v[0].value; };
  auto b = [&] { return v[1].value; };
  auto c = [&] { return v[2].value; };
  bool lengthSet = false;
  auto setLength = [&](Interval len) {
    r.length = len;
    lengthSet = true;
  };
  switch (inst.op) {
  case Opcode::Const: {
    auto &k = inst.constant;
    unsigned lanes = inst.type == Type::Vec3 ? 3 : 1;
    r.value = point(k[0]);
    double minMag = std::fabs(k[0]);
    for (unsigned i = 1; i < lanes; ++i) {
      r.value = hull(r.value, point(k[i]));
      minMag = std::min(minMag, std::fabs(k[i]));
    }
    if (std::isnan(r.value.lo) || std::isnan(r.value.hi))
      r.value = all();
    r.minMagnitude = minMag;
    if (lanes == 3)
      setLength(point(std::sqrt(k[0] * k[0] + k[1] * k[1] + k[2] * k[2])));
    break;
  }
  case Opcode::Param: {
    const Parameter &p = f.params[inst.index];
    if (p.kind == ParamKind::Bool)
      r.value = {0, 1};
    else if (p.range)
      r.value = {p.range->first, p.range->second};
    break;
  }
  case Opcode::Input:
    // Unit vectors. H = normalize(I + O) is undefined at I = -O; the guard
    // pass replaces it by a guarded form before anything relies on this.
    r.value = {-1, 1};
    setLength(point(1));
    break;
  case Opcode::Neg: r.value = neg(a()); r.minMagnitude = v[0].minMagnitude; setLength(v[0].length); break;
  case Opcode::Abs: r.value = absolute(a()); r.minMagnitude = v[0].minMagnitude; setLength(v[0].length); break;
  case Opcode::Add: r.value = add(a(), b()); break;
  case Opcode::Sub: r.value = sub(a(), b()); break;
  case Opcode::Mul:
    r.value = productRange(inst, ranges);
    r.minMagnitude = v[0].minMagnitude * v[1].minMagnitude;
    break;
  case Opcode::Div:
    r.value = mul(a(), reciprocal(b(), v[1].minMagnitude));
    break;
  case Opcode::Pow: r.value = power(a(), b()); break;
  case Opcode::Min: r.value = {std::min(a().lo, b().lo), std::min(a().hi, b().hi)}; break;
  case Opcode::Max: r.value = {std::max(a().lo, b().lo), std::max(a().hi, b().hi)}; break;
  case Opcode::Clamp:
    r.value = {std::min(std::max(a().lo, b().lo), c().lo), std::min(std::max(a().hi, b().hi), c().hi)};
    break;
  case Opcode::Saturate: r.value = {std::clamp(a().lo, 0.0, 1.0), std::clamp(a().hi, 0.0, 1.0)}; break;
  case Opcode::Sin: case Opcode::Cos: r.value = {-1, 1}; break;
  case Opcode::Tan: break;
  case Opcode::Atan2: r.value = {-std::numbers::pi, std::numbers::pi}; break;
  case Opcode::ApproxExp2: {
    // Within the polynomial's relative error of 2^clamp(x, -126, 127).
    const PolynomialApproximation *p = findApproximation(true, inst.index);
    double e = p ? p->maxError : 1;
    r.value = increasing(a(), [&](double x) { return std::exp2(std::clamp(x, -126.0, 127.0)); });
    r.value = {r.value.lo * (1 - e), r.value.hi * (1 + e)};
    break;
  }
  case Opcode::ApproxLog2: {
    const PolynomialApproximation *p = findApproximation(false, inst.index);
    double e = p ? p->maxError : 1;
    r.value = increasing(a(), [&](double x) { return std::log2(std::max(x, 0x1p-126)); });
    r.value = {r.value.lo - e, r.value.hi + e};
    break;
  }
  case Opcode::Log:
    if (a().lo > 0)
      r.value = increasing(a(), [](double x) { return std::log(x); });
    break;
  case Opcode::Log2:
    if (a().lo > 0)
      r.value = increasing(a(), [](double x) { return std::log2(x); });
    break;
  case Opcode::InverseSqrt:
    if (a().lo > 0)
      r.value = {1 / std::sqrt(a().hi), 1 / std::sqrt(a().lo)};
    break;
  case Opcode::Floor: r.value = {std::floor(a().lo), std::floor(a().hi)}; break;
  case Opcode::Ceil: r.value = {std::ceil(a().lo), std::ceil(a().hi)}; break;
  case Opcode::Fract: r.value = {0, 1}; break;
  case Opcode::Sign: r.value = {a().lo < 0 ? -1.0 : a().lo > 0 ? 1.0 : 0.0, a().hi > 0 ? 1.0 : a().hi < 0 ? -1.0 : 0.0}; break;
  case Opcode::Mix:
    r.value = add(mul(a(), sub(point(1), c())), mul(b(), c()));
    // For t in [0, 1] the mix is a convex combination, between its ends:
    // mix(0.1, 0.001, t) is in [0.001, 0.1], where the sum above loses that
    // a and b are weighted by 1 - t and t, and gives [0, 0.101].
    if (c().lo >= 0 && c().hi <= 1)
      r.value = {std::max(r.value.lo, std::min(a().lo, b().lo)), std::min(r.value.hi, std::max(a().hi, b().hi))};
    break;
  case Opcode::Step: case Opcode::Smoothstep: r.value = {0, 1}; break;
  case Opcode::Select:
    r.value = hull(b(), c());
    r.minMagnitude = std::max(std::min(v[1].minMagnitude, v[2].minMagnitude), guardedSelectMagnitude(inst, v));
    if (inst.type == Type::Vec3)
      setLength(hull(v[1].length, v[2].length));
    break;
  case Opcode::Splat:
    r.value = a();
    r.minMagnitude = v[0].minMagnitude;
    break;
  case Opcode::Extract: r.value = a(); break;
  case Opcode::MakeVec3:
    r.value = hull(hull(a(), b()), c());
    r.minMagnitude = std::min({v[0].minMagnitude, v[1].minMagnitude, v[2].minMagnitude});
    break;
  case Opcode::Dot:
    if (HemisphereCosine cosine = hemisphereCosine(inst, f); cosine != HemisphereCosine::None) {
      // A float dot of unit vectors is within 2^-20 of the exact one.
      r.value = {cosine == HemisphereCosine::Exact ? 0 : -kRounding, 1};
    } else if (inst.operands[0] == inst.operands[1]) {
      r.value = square(v[0].length);
    } else {
      double m = v[0].length.hi * v[1].length.hi;
      r.value = {-m, m};
    }
    break;
  case Opcode::Cross: {
    double m = v[0].length.hi * v[1].length.hi;
    r.value = {-m, m};
    setLength({0, m});
    break;
  }
  case Opcode::Length: r.value = v[0].length; break;
  case Opcode::Normalize:
    // The domain needs length > 0, which the guard makes sure of.
    r.value = {-1, 1};
    setLength(point(1));
    break;
  case Opcode::Reflect: {
    double m = v[0].length.hi * (1 + 2 * v[1].length.hi * v[1].length.hi);
    r.value = {-m, m};
    setLength({0, m});
    break;
  }
  case Opcode::Fresnel: {
    Interval one = point(1);
    Interval t = sub(one, b());
    r.value = add(a(), mul(sub(one, a()), power(t, point(5))));
    break;
  }
  case Opcode::Hemisphere:
    r.value = hull(a(), point(0));
    if (inst.type == Type::Vec3)
      setLength(hull(v[0].length, point(0)));
    break;
#define BRDF_Logic_OPCODE(Enum, ...) case Opcode::Enum:
#include "brdf/Opcodes.def"
    r.value = {0, 1};
    break;
  // The row's Eval, in double, at the ends of the operand's interval.
#define BRDF_OPCODE(Enum, Spelling, NumOperands, Kind, Property, Rounding, Range, Frame, Guard, Lowering, Call, Eval, Derivative) \
  BRDF_RANGE_##Range(Enum, Eval)
#define BRDF_RANGE_Custom(Enum, Eval)
#define BRDF_RANGE_MONOTONE(Enum, Eval, Domain)                                                                      \
  case Opcode::Enum:                                                                                                 \
    r.value = monotone(a(), Domain, [&](double a) {                                                                  \
      using Real [[maybe_unused]] = double;                                                                          \
      [[maybe_unused]] double b = 0, c = 0;                                                                          \
      [[maybe_unused]] unsigned d = inst.index;                                                                      \
      return double(Eval);                                                                                           \
    });                                                                                                              \
    break;
#define BRDF_RANGE_Monotone(Enum, Eval) BRDF_RANGE_MONOTONE(Enum, Eval, all())
#define BRDF_RANGE_MonotoneOnNonNegative(Enum, Eval) BRDF_RANGE_MONOTONE(Enum, Eval, (Interval{0, kInf}))
#define BRDF_RANGE_MonotoneOnUnitInterval(Enum, Eval) BRDF_RANGE_MONOTONE(Enum, Eval, (Interval{-1, 1}))
#include "brdf/Opcodes.def"
#undef BRDF_RANGE_Custom
#undef BRDF_RANGE_MONOTONE
#undef BRDF_RANGE_Monotone
#undef BRDF_RANGE_MonotoneOnNonNegative
#undef BRDF_RANGE_MonotoneOnUnitInterval
  }
  if (!isExactOpcode(inst.op))
    r.value = widen(r.value);
  for (double *bound : {&r.value.lo, &r.value.hi})
    if (std::isnan(*bound))
      *bound = bound == &r.value.lo ? -kInf : kInf;
  r.minMagnitude = std::max(r.minMagnitude, magnitudeLowerBound(r.value));
  if (inst.type == Type::Vec3 && !lengthSet) {
    double m = r.value.maxMagnitude();
    Interval len{0, std::sqrt(3.0) * m};
    if (inst.op == Opcode::Add || inst.op == Opcode::Sub) {
      Interval la = v[0].length, lb = v[1].length;
      len.hi = std::min(len.hi, la.hi + lb.hi);
      len.lo = std::max({0.0, la.lo - lb.hi, lb.lo - la.hi});
    } else if (inst.op == Opcode::Mul && (inst.operands[0]->op == Opcode::Splat || inst.operands[1]->op == Opcode::Splat)) {
      unsigned s = inst.operands[0]->op == Opcode::Splat ? 0 : 1;
      Interval scale = absolute(v[s].value);
      Interval vec = v[1 - s].length;
      len.hi = std::min(len.hi, scale.hi * vec.hi);
      len.lo = boundProduct(scale.lo, vec.lo);
    } else if (inst.op == Opcode::MakeVec3 || inst.op == Opcode::Splat) {
      len.lo = r.minMagnitude;
    }
    r.length = widen(len);
    r.length.lo = std::max(r.length.lo, 0.0);
  }
  return r;
}

InstructionMap<ValueRange> computeRanges(const Function &f) {
  InstructionMap<ValueRange> ranges(f);
  for (const auto &inst : f.body)
    ranges[inst] = transferRange(*inst, f, ranges);
  return ranges;
}

} // namespace brdf
