// instsimplify: algebraic identities that are exact in IEEE arithmetic, or
// exact up to what docs/passes.md states for each (the sign of a zero; the
// language's promise that builtins other than H are unit vectors).
#include "brdf/MagnitudeBounds.h"
#include "brdf/Pass.h"
#include "brdf/Rewriter.h"
#include <cmath>
#include <optional>
#include <utility>

namespace brdf {
namespace {

// The number a constant (or a splat of one) holds in every lane.
std::optional<double> uniformConstant(const Instruction *x) { return uniformConstantValue(x); }

bool isConstant(const Instruction *x, double value) {
  auto c = uniformConstant(x);
  return c && *c == value && !(value == 0 && std::signbit(*c));
}

bool isBuiltin(const Instruction *x, Builtin b) { return x->op == Opcode::Input && x->builtin() == b; }

// A builtin the language promises is a unit vector (H is NaN when I = -O).
bool isUnitBuiltin(const Instruction *x) { return x->op == Opcode::Input && x->builtin() != Builtin::H; }

// 2^k with 1/2^k a normal double: then x / c and x * (1/c) round alike.
bool isExactReciprocal(double c) {
  int exponent = 0;
  double mantissa = std::frexp(c, &exponent);
  return std::fabs(mantissa) == 0.5 && std::isnormal(1 / c);
}

class InstSimplify final : public Pass {
public:
  explicit InstSimplify(const PassOptions &options) : options_(options) {}
  std::string_view name() const override { return "instsimplify"; }

  bool run(Function &f) override {
    InstructionMap<double> bound = computeMagnitudeBounds(f);
    auto finite = [&](const Instruction *x) { return options_.assumeFinite || std::isfinite(std::as_const(bound)[x]); };
    Rewriter rewriter(f);
    auto zero = [&](Type t) { return t == Type::Float ? rewriter.constFloat(0) : rewriter.constVec3(0, 0, 0); };
    return rewriter.run([&](Instruction &inst) -> Instruction * {
      Instruction *a = inst.numOperands > 0 ? inst.operands[0] : nullptr;
      Instruction *b = inst.numOperands > 1 ? inst.operands[1] : nullptr;
      switch (inst.op) {
      case Opcode::Mul:
        if (isConstant(b, 1))
          return a;
        if (isConstant(a, 1))
          return b;
        if (isConstant(b, -1))
          return rewriter.create(Opcode::Neg, inst.type, {a});
        if (isConstant(a, -1))
          return rewriter.create(Opcode::Neg, inst.type, {b});
        // x * 0 is NaN for an infinite or NaN x: only a provably finite x.
        if ((isConstant(b, 0) && finite(a)) || (isConstant(a, 0) && finite(b)))
          return zero(inst.type);
        return nullptr;
      case Opcode::Add:
        // Exact but for the sign of a zero: -0 + 0 is +0 in IEEE.
        if (uniformConstant(b) == 0.0)
          return a;
        if (uniformConstant(a) == 0.0)
          return b;
        return nullptr;
      case Opcode::Sub:
        if (uniformConstant(b) == 0.0)
          return a;
        if (a == b && finite(a))
          return zero(inst.type);
        return nullptr;
      case Opcode::Div:
        if (isConstant(b, 1))
          return a;
        if (auto c = uniformConstant(b); c && isExactReciprocal(*c)) {
          Instruction *reciprocal =
              inst.type == Type::Float ? rewriter.constFloat(1 / *c) : rewriter.constVec3(1 / *c, 1 / *c, 1 / *c);
          return rewriter.create(Opcode::Mul, inst.type, {a, reciprocal});
        }
        return nullptr;
      case Opcode::Neg:
        return a->op == Opcode::Neg ? a->operands[0] : nullptr;
      case Opcode::Abs:
        if (a->op == Opcode::Abs)
          return a;
        if (a->op == Opcode::Neg)
          return rewriter.create(Opcode::Abs, inst.type, {a->operands[0]});
        return nullptr;
      case Opcode::Saturate:
        return a->op == Opcode::Saturate ? a : nullptr;
      case Opcode::Min:
      case Opcode::Max:
        return a == b ? a : nullptr;
      case Opcode::Select:
        return inst.operands[1] == inst.operands[2] ? inst.operands[1] : nullptr;
      case Opcode::Sqrt:
        // sqrt(x*x) = |x| in real arithmetic, but x*x can overflow or
        // underflow: only under --fast-math.
        if (options_.fastMath && a->op == Opcode::Mul && a->operands[0] == a->operands[1])
          return rewriter.create(Opcode::Abs, inst.type, {a->operands[0]});
        return nullptr;
      case Opcode::Dot:
        if (a == b && isUnitBuiltin(a))
          return rewriter.constFloat(1);
        // The tangent frame is orthonormal.
        for (auto [x, y] : {std::pair{Builtin::N, Builtin::T}, {Builtin::N, Builtin::B}, {Builtin::T, Builtin::B}})
          if ((isBuiltin(a, x) && isBuiltin(b, y)) || (isBuiltin(a, y) && isBuiltin(b, x)))
            return rewriter.constFloat(0);
        // R = 2 (N.I) N - I, so N.R = N.I for a unit N.
        if ((isBuiltin(a, Builtin::N) && isBuiltin(b, Builtin::R)) || (isBuiltin(a, Builtin::R) && isBuiltin(b, Builtin::N))) {
          Instruction *n = isBuiltin(a, Builtin::N) ? a : b;
          // A fresh input here keeps definitions before uses; cse merges it
          // with an I defined earlier.
          return rewriter.create(Opcode::Dot, Type::Float, {n, rewriter.input(Builtin::I)});
        }
        return nullptr;
      case Opcode::Length:
        return isUnitBuiltin(a) ? rewriter.constFloat(1) : nullptr;
      case Opcode::Normalize:
        return a->op == Opcode::Input || a->op == Opcode::Normalize ? a : nullptr;
      default:
        return nullptr;
      }
    });
  }

private:
  PassOptions options_;
};
} // namespace

std::unique_ptr<Pass> createInstSimplify(const PassOptions &options) { return std::make_unique<InstSimplify>(options); }

} // namespace brdf
