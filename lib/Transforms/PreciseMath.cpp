// precise-math: replaces acos, asin, atan, atan2, sin, cos and tan by the
// project's own polynomial expansions in IR, built from +, *, /, sqrt,
// floor, min and step only.
// The GPU specifications let those builtins be 4096 ulp off (GLSL 4.60 and
// Vulkan: atan and atan2 4096 ulp, asin and acos inherited from atan2;
// WGSL the same), and Mesa's acos is 2e-4 off: a formula with an angle in
// it (the full Oren-Nayar model) then misses float's accuracy by three
// orders of magnitude; sin and cos may be 2^-11 (4.9e-4) off absolutely.
// Basic arithmetic and sqrt are within a few ulp on
// every GPU, so these expansions are accurate wherever they run:
//   acos(x) = sqrt(1 - |x|) p(|x|), p of degree 7, and pi minus that for
//             x < 0 (Abramowitz & Stegun 4.4.46: |error| <= 2e-8, and
//             2.2e-8 measured with its 10-digit coefficients);
//   atan(x) = z q(z^2) with z = min(|x|, 1/|x|), q of degree 8, and
//             pi/2 minus that for |x| > 1 (Abramowitz & Stegun 4.4.49:
//             |error| <= 2e-8);
//   asin(x) = atan(x / sqrt(1 - x^2)) for |x| <= 1/2 (relative accuracy
//             near 0), pi/2 - acos(|x|) with x's sign above;
//   atan2(y, x) from atan of min/max of |x|, |y| and the quadrant;
//   sin, cos, tan by Cody-Waite reduction to [-pi/4, pi/4] and Taylor
//             polynomials (accurate while |x| < 2^12 pi/2).
// Both sides of each choice are computed and blended by 0/1 weights
// (step), so the expansion is branch-free in every target and lane.
// Values change by at most 2.2e-8 absolute (docs/passes.md); no -O level
// runs it: --precise-math asks for it.
#include "brdf/Pass.h"
#include "brdf/Rewriter.h"
#include <numbers>

namespace brdf {
namespace {

constexpr double kAcos[] = {1.5707963050, -0.2145988016, 0.0889789874, -0.0501743046,
                            0.0308918810, -0.0170881256, 0.0066700901, -0.0012624911};
constexpr double kAtan[] = {1.0,          -0.3333314528, 0.1999355085, -0.1420889944, 0.1065626393,
                            -0.0752896400, 0.0429096138,  -0.0161657367, 0.0028662257};

class Expander {
public:
  Expander(Rewriter &r, Type t) : r_(r), t_(t) {}

  Instruction *k(double v) { return t_ == Type::Float ? r_.constFloat(v) : r_.constVec3(v, v, v); }
  Instruction *op(Opcode o, Instruction *a) { return r_.create(o, t_, {a}); }
  Instruction *op(Opcode o, Instruction *a, Instruction *b) { return r_.create(o, t_, {a, b}); }
  Instruction *add(Instruction *a, Instruction *b) { return op(Opcode::Add, a, b); }
  Instruction *sub(Instruction *a, Instruction *b) { return op(Opcode::Sub, a, b); }
  Instruction *mul(Instruction *a, Instruction *b) { return op(Opcode::Mul, a, b); }

  // c[0] + c[1] u + ... by Horner's rule.
  template <size_t N> Instruction *horner(const double (&c)[N], Instruction *u) {
    static_assert(N > 0);
    Instruction *sum = k(c[N - 1]);
    for (size_t i = N - 1; i-- > 0;)
      sum = add(mul(sum, u), k(c[i]));
    return sum;
  }
  // w a + (1 - w) b for a weight w of 0 or 1: exact, and both sides finite.
  Instruction *blend(Instruction *w, Instruction *a, Instruction *b) {
    return add(mul(w, a), mul(sub(k(1), w), b));
  }
  // 1 where x < 0, else 0.
  Instruction *negative(Instruction *x) { return sub(k(1), op(Opcode::Step, k(0), x)); }
  // -1 where x < 0, else 1.
  Instruction *signOf(Instruction *x) { return sub(mul(k(2), op(Opcode::Step, k(0), x)), k(1)); }

  Instruction *acosOfNonNegative(Instruction *a) { return mul(op(Opcode::Sqrt, sub(k(1), a)), horner(kAcos, a)); }

  Instruction *acos(Instruction *x) {
    Instruction *r = acosOfNonNegative(op(Opcode::Abs, x));
    Instruction *s = negative(x);
    return add(mul(s, k(std::numbers::pi)), mul(sub(k(1), mul(k(2), s)), r));
  }

  // atan of z in [0, 1], and of its reciprocal's complement above 1.
  Instruction *atanOfNonNegative(Instruction *a) {
    Instruction *z = op(Opcode::Min, a, op(Opcode::Div, k(1), a));
    Instruction *r = mul(z, horner(kAtan, mul(z, z)));
    Instruction *above = op(Opcode::Step, k(1), a);
    return blend(above, sub(k(std::numbers::pi / 2), r), r);
  }

  Instruction *atan(Instruction *x) { return mul(signOf(x), atanOfNonNegative(op(Opcode::Abs, x))); }

  Instruction *asin(Instruction *x) {
    Instruction *a = op(Opcode::Abs, x);
    Instruction *small = op(Opcode::Min, a, k(0.5));
    Instruction *ratio = mul(small, op(Opcode::InverseSqrt, sub(k(1), mul(small, small))));
    Instruction *near0 = atanOfNonNegative(ratio);
    Instruction *near1 = sub(k(std::numbers::pi / 2), acosOfNonNegative(a));
    Instruction *large = op(Opcode::Step, k(0.5), a);
    return mul(signOf(x), blend(large, near1, near0));
  }

  // sin and cos together: x = k pi/2 + r with |r| <= pi/4 (Cody & Waite's
  // reduction, pi/2 in three parts whose products with k are exact for
  // |k| < 2^12 in float), the Taylor polynomials of degree 9 and 10 on r
  // (within 2e-9 there), and the quadrant k mod 4 chosen by weights.
  std::pair<Instruction *, Instruction *> sinCos(Instruction *x) {
    Instruction *n = op(Opcode::Floor, add(mul(x, k(2 / std::numbers::pi)), k(0.5)));
    Instruction *r = sub(x, mul(n, k(1.5703125)));
    r = sub(r, mul(n, k(4.837512969970703125e-4)));
    r = sub(r, mul(n, k(7.549789954891882e-8)));
    Instruction *r2 = mul(r, r);
    const double sinTerms[] = {1.0, -1.0 / 6, 1.0 / 120, -1.0 / 5040, 1.0 / 362880};
    const double cosTerms[] = {1.0, -1.0 / 2, 1.0 / 24, -1.0 / 720, 1.0 / 40320, -1.0 / 3628800};
    Instruction *sr = mul(r, horner(sinTerms, r2)), *cr = horner(cosTerms, r2);
    Instruction *q = sub(n, mul(k(4), op(Opcode::Floor, mul(n, k(0.25))))); // 0, 1, 2 or 3
    Instruction *at1 = op(Opcode::Step, k(0.5), q), *at2 = op(Opcode::Step, k(1.5), q), *at3 = op(Opcode::Step, k(2.5), q);
    Instruction *is1 = sub(at1, at2), *is2 = sub(at2, at3), *is0 = sub(k(1), at1);
    // q: 0 -> (s, c), 1 -> (c, -s), 2 -> (-s, -c), 3 -> (-c, s)
    Instruction *sinValue = add(mul(sub(is0, is2), sr), mul(sub(is1, at3), cr));
    Instruction *cosValue = add(mul(sub(is0, is2), cr), mul(sub(at3, is1), sr));
    return {sinValue, cosValue};
  }

  Instruction *atan2(Instruction *y, Instruction *x) {
    Instruction *ax = op(Opcode::Abs, x), *ay = op(Opcode::Abs, y);
    Instruction *big = op(Opcode::Max, op(Opcode::Max, ax, ay), k(1e-30)); // atan2(0, 0) = 0, as libm
    Instruction *z = op(Opcode::Div, op(Opcode::Min, ax, ay), big);
    Instruction *r = mul(z, horner(kAtan, mul(z, z)));
    r = blend(sub(k(1), op(Opcode::Step, ay, ax)), sub(k(std::numbers::pi / 2), r), r); // |y| > |x|
    r = blend(negative(x), sub(k(std::numbers::pi), r), r);
    return mul(signOf(y), r);
  }

private:
  Rewriter &r_;
  Type t_;
};

class PreciseMath final : public Pass {
public:
  explicit PreciseMath(const PassOptions &) {}
  std::string_view name() const override { return "precise-math"; }

  bool run(Function &f) override {
    Rewriter r(f);
    return r.run([&](Instruction &inst) -> Instruction * {
      Expander e(r, inst.type);
      switch (inst.op) {
      case Opcode::Acos: return e.acos(inst.operands[0]);
      case Opcode::Asin: return e.asin(inst.operands[0]);
      case Opcode::Atan: return e.atan(inst.operands[0]);
      case Opcode::Atan2: return e.atan2(inst.operands[0], inst.operands[1]);
      case Opcode::Sin: return e.sinCos(inst.operands[0]).first;
      case Opcode::Cos: return e.sinCos(inst.operands[0]).second;
      case Opcode::Tan: {
        auto [sine, cosine] = e.sinCos(inst.operands[0]);
        return e.op(Opcode::Div, sine, cosine);
      }
      default: return nullptr;
      }
    });
  }
};

} // namespace

std::unique_ptr<Pass> createPreciseMath(const PassOptions &options) { return std::make_unique<PreciseMath>(options); }

} // namespace brdf
