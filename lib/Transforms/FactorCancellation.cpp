// cancel: a factor common to a quotient's numerator and denominator
// cancels, as a paper's reader cancels it:
//   D * (2 N.I / a) * (2 N.O / b) * F / (4 * N.I * N.O)  ->  D * F / (a * b)
// The product of microfacet G terms over 4 N.I N.O is the common case: the
// division by a value that is 0 at grazing angles goes, with its guard.
//
// Exact in real arithmetic wherever the source is defined: a cancelled
// factor that is 0 (or infinite) made the source's quotient 0/0, which the
// language leaves undefined (language.md, "Domains"), and the result there
// is now the limit. Elsewhere the value changes by rounding only; the
// constants combine into one, computed in double.
//
// A product is followed through `mul`, `splat` of a float, and `div` by a
// value that can be 0. A division the range analysis proves safe (GGX's D)
// stays one factor: merged into a divisor that needs a guard it would widen
// the inputs where that guard changes the value. The product is rebuilt only
// when a factor cancels and the rebuilt form takes no more instructions than
// the ones that die with the old (a product that other instructions also
// read stays for them), with the float factors multiplied as floats before
// one splat.
//
// Overflow: each constant is within [1e-30, 1e30] and their combination
// within [1e-100, 1e100]; the products of the numerator's and of the
// denominator's factors, each at its range's largest magnitude taken as at
// least 1, the combined constant with the numerator, stay within 1e300, so
// no partial product of the rebuilt quotient overflows. One numerator
// factor may have no bound (a colour parameter has none) if the rest of
// the numerator is within 1e8: it is multiplied in after the division.
// Underflow is not ruled out, and the guard acts on the rebuilt divisor
// (docs/passes.md, "cancel's rules", says where that changes a value).
#include "brdf/ExpressionPrinter.h"
#include "brdf/Pass.h"
#include "brdf/RangeAnalysis.h"
#include "brdf/Rewriter.h"
#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <utility>

namespace brdf {
namespace {

constexpr double kLargestProduct = 1e300;
constexpr double kSmallestConstant = 1e-30;
// The combined constant stays a normal number far from overflow.
constexpr double kLargestCombinedConstant = 1e100;
constexpr double kLargestNumeratorBeforeUnbounded = 1e8;
// The most products opened from one root: keeps the pass linear on a long
// chain of products, where every `mul` is a root.
constexpr size_t kMostOpened = 256;

struct Factors {
  // In source order; float and vec3 factors apart.
  std::vector<Instruction *> numerator, denominator;
  double constant = 1;
  // The largest magnitudes' products, and the numerator's one factor
  // without a bound (null: none).
  double numeratorBound = 1, denominatorBound = 1;
  Instruction *unbounded = nullptr;
  std::vector<Instruction *> opened; // each product opened, once per path to it
  std::vector<Instruction *> constants; // each constant factor, once per path to it
  bool ok = true;
};

class FactorCancellation final : public Pass {
public:
  explicit FactorCancellation(const PassOptions &options) : options_(options) {}
  std::string_view name() const override { return "cancel"; }

  bool run(Function &f) override {
    uses_ = InstructionMap<unsigned>(f, 0);
    position_ = InstructionMap<unsigned>(f, 0);
    for (size_t k = 0; k < f.body.size(); ++k) {
      Instruction *inst = f.body[k];
      position_[inst] = unsigned(k);
      for (unsigned i = 0; i < inst->numOperands; ++i)
        ++uses_[inst->operands[i]];
    }
    if (f.result)
      ++uses_[f.result];
    for (const Partial &d : f.partials)
      ++uses_[d.value];
    ranges_ = computeRanges(f);
    // A product whose one user is a product is opened from the top of its
    // tree, and is not a root itself: so each instruction is opened about
    // once, and the pass stays linear on a long chain of products.
    // Users come after their operands: a walk back sees whether a splat is
    // itself inside a product before it looks at the splat's operand.
    InstructionSet inner(f);
    for (auto it = f.body.rbegin(); it != f.body.rend(); ++it) {
      Instruction *inst = *it;
      if (inst->op == Opcode::Mul || inst->op == Opcode::Div || (inst->op == Opcode::Splat && inner.contains(inst)))
        for (unsigned i = 0; i < inst->numOperands; ++i)
          if (Instruction *x = inst->operands[i]; uses_[x] == 1 && opens(x))
            inner.insert(x);
    }
    Rewriter rewriter(f);
    return rewriter.run([&](Instruction &inst) -> Instruction * {
      if ((inst.op != Opcode::Mul && inst.op != Opcode::Div) || inner.contains(&inst))
        return nullptr;
      Factors factors;
      collect(&inst, false, factors, /*root=*/true);
      if (!factors.ok || !constantFits(factors))
        return nullptr;
      std::vector<Instruction *> cancelled = cancelCommon(factors);
      if (cancelled.empty() || rebuiltCost(factors, inst.type) > dyingCount(factors, &inst))
        return nullptr;
      if (options_.remarks)
        remark(f, inst, cancelled);
      return rebuild(&rewriter, factors, inst.type);
    });
  }

private:
  bool opens(const Instruction *x) const {
    if (x->op == Opcode::Mul)
      return true;
    if (x->op == Opcode::Splat)
      return x->operands[0]->type == Type::Float;
    return x->op == Opcode::Div && std::as_const(ranges_)[x->operands[1]].mayBeZero();
  }

  // Adds x's factors (inverted under a division); clears `ok` where a
  // factor could overflow or the product is too large to open.
  void collect(Instruction *x, bool inverted, Factors &out, bool root = false) {
    if (!out.ok)
      return;
    if (root || opens(x)) {
      if (out.opened.size() == kMostOpened) {
        out.ok = false;
        return;
      }
      out.opened.push_back(x);
      collect(x->operands[0], inverted, out);
      if (x->op != Opcode::Splat)
        collect(x->operands[1], x->op == Opcode::Div ? !inverted : inverted, out);
      return;
    }
    // A partial product of factors is at most the product of their bounds
    // that exceed 1.
    double &bound = inverted ? out.denominatorBound : out.numeratorBound;
    if (auto c = uniformConstantValue(x)) {
      out.ok = std::fabs(*c) >= kSmallestConstant && std::fabs(*c) <= 1 / kSmallestConstant;
      out.constant = inverted ? out.constant / *c : out.constant * *c;
      out.constants.push_back(x);
    } else if (double magnitude = std::as_const(ranges_)[x].value.maxMagnitude(); magnitude <= kLargestProduct) {
      bound *= std::max(magnitude, 1.0);
      (inverted ? out.denominator : out.numerator).push_back(x);
    } else if (!inverted && !out.unbounded) {
      out.unbounded = x;
    } else {
      out.ok = false;
    }
    out.ok = out.ok && out.numeratorBound <= kLargestProduct && out.denominatorBound <= kLargestProduct;
  }

  // The combined constant is finite and normal, and multiplies a numerator
  // whose partial products stay within the bound. With a factor without a
  // bound, multiplied in after the division, the bounded numerator must be
  // small: the quotient before that factor overflows only where its
  // divisor is below 1e8 / DBL_MAX, which the guard keeps it from.
  static bool constantFits(const Factors &factors) {
    double c = std::fabs(factors.constant);
    double numerator = std::max(c, 1.0) * factors.numeratorBound;
    return c >= 1 / kLargestCombinedConstant && c <= kLargestCombinedConstant && numerator <= kLargestProduct &&
           (!factors.unbounded || numerator <= kLargestNumeratorBeforeUnbounded);
  }

  // Takes each factor in both lists out of both, once per occurrence, and
  // returns them in the order of their ids; the rest keep their source
  // order. Sorted copies, so a quotient of many factors costs n log n.
  static std::vector<Instruction *> cancelCommon(Factors &factors) {
    auto byId = [](const Instruction *a, const Instruction *b) { return a->id < b->id; };
    std::vector<Instruction *> up = factors.numerator, down = factors.denominator, common;
    std::sort(up.begin(), up.end(), byId);
    std::sort(down.begin(), down.end(), byId);
    std::set_intersection(up.begin(), up.end(), down.begin(), down.end(), std::back_inserter(common), byId);
    auto drop = [&](std::vector<Instruction *> &xs) {
      std::vector<Instruction *> left = common, kept; // sorted: one match taken per occurrence
      for (Instruction *x : xs)
        if (auto at = std::lower_bound(left.begin(), left.end(), x, byId); at != left.end() && *at == x)
          left.erase(at);
        else
          kept.push_back(x);
      xs = std::move(kept);
    };
    drop(factors.numerator);
    drop(factors.denominator);
    return common;
  }

  // The opened products that nothing outside the tree reads: they go when
  // the root is replaced. Users come after their operands in the body, so
  // a walk from the last opened product back to the first sees every user
  // of a product before the product.
  unsigned dyingCount(const Factors &factors, const Instruction *root) const {
    std::vector<Instruction *> opened = factors.opened;
    std::sort(opened.begin(), opened.end(), [&](auto *a, auto *b) { return position_[a] > position_[b]; });
    opened.erase(std::unique(opened.begin(), opened.end()), opened.end());
    InstructionMap<unsigned> readsFromDying;
    unsigned dying = 0;
    for (Instruction *x : opened) {
      if (x != root && readsFromDying[x] != uses_[x])
        continue;
      ++dying;
      for (unsigned i = 0; i < x->numOperands; ++i)
        ++readsFromDying[x->operands[i]];
    }
    // A constant goes too where only the dying products read it.
    std::vector<Instruction *> constants = factors.constants;
    std::sort(constants.begin(), constants.end(), [](auto *a, auto *b) { return a->id < b->id; });
    constants.erase(std::unique(constants.begin(), constants.end()), constants.end());
    for (Instruction *c : constants)
      dying += readsFromDying[c] == uses_[c];
    return dying;
  }

  // Builds the rebuilt product, or with `r` null only counts the
  // instructions it would create (constants included), so the cost test
  // and the rebuild cannot disagree. A null value is the number 1.
  static Instruction *rebuild(Rewriter *r, const Factors &factors, Type type, unsigned *count = nullptr) {
    static Instruction counted(Opcode::Const, Type::Float); // stands for any value while counting
    auto make = [&](Opcode op, Type t, Instruction *a, Instruction *b) -> Instruction * {
      if (!r)
        return ++*count, &counted;
      return b ? r->create(op, t, {a, b}) : r->create(op, t, {a});
    };
    auto one = [&](Type t) -> Instruction * {
      if (!r)
        return ++*count, &counted;
      return t == Type::Float ? r->constFloat(1) : r->constVec3(1, 1, 1);
    };
    auto mul = [&](Instruction *a, Instruction *b, Type t) { return !a ? b : !b ? a : make(Opcode::Mul, t, a, b); };
    auto product = [&](const std::vector<Instruction *> &xs, Type t) {
      Instruction *p = nullptr;
      for (Instruction *x : xs)
        if (x->type == t)
          p = mul(p, x, t);
      return p;
    };
    auto divide = [&](Instruction *a, Instruction *b, Type t) { return !b ? a : make(Opcode::Div, t, a ? a : one(t), b); };
    Instruction *unboundedFloat = factors.unbounded && factors.unbounded->type == Type::Float ? factors.unbounded : nullptr;
    Instruction *unboundedVector = factors.unbounded && factors.unbounded->type == Type::Vec3 ? factors.unbounded : nullptr;

    Instruction *constant = factors.constant == 1 ? nullptr : r ? r->constFloat(factors.constant) : (++*count, &counted);
    Instruction *scalar = mul(constant, product(factors.numerator, Type::Float), Type::Float);
    scalar = mul(divide(scalar, product(factors.denominator, Type::Float), Type::Float), unboundedFloat, Type::Float);
    if (type == Type::Float)
      return scalar ? scalar : one(Type::Float);
    Instruction *vector = scalar ? make(Opcode::Splat, Type::Vec3, scalar, nullptr) : nullptr;
    vector = mul(mul(vector, product(factors.numerator, Type::Vec3), Type::Vec3), unboundedVector, Type::Vec3);
    vector = divide(vector, product(factors.denominator, Type::Vec3), Type::Vec3);
    return vector ? vector : one(Type::Vec3);
  }

  static unsigned rebuiltCost(const Factors &factors, Type type) {
    unsigned count = 0;
    rebuild(nullptr, factors, type, &count);
    return count;
  }

  void remark(const Function &f, const Instruction &at, const std::vector<Instruction *> &cancelled) {
    // `cancelled` is sorted by id: a repeated factor is a run, named once
    // with its count ("`k` (2 times)").
    std::vector<std::string> names;
    for (size_t k = 0; k < cancelled.size();) {
      size_t run = 1;
      while (k + run < cancelled.size() && cancelled[k + run] == cancelled[k])
        ++run;
      names.push_back("`" + describeExpression(f, cancelled[k]) + "`" + (run > 1 ? " (" + std::to_string(run) + " times)" : ""));
      k += run;
    }
    std::string list;
    for (size_t k = 0; k < names.size(); ++k)
      list += std::string(k == 0 ? "" : k + 1 == names.size() ? " and " : ", ") + names[k];
    options_.remarks->push_back({"cancel", at.loc,
                                 list + (cancelled.size() == 1 ? " cancels" : " cancel") + " in `" +
                                     describeExpression(f, &at) + "`"});
  }

  PassOptions options_;
  InstructionMap<unsigned> uses_, position_;
  InstructionMap<ValueRange> ranges_;
};
} // namespace

std::unique_ptr<Pass> createFactorCancellation(const PassOptions &options) {
  return std::make_unique<FactorCancellation>(options);
}

} // namespace brdf
