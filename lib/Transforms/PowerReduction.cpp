// pow-reduce: strength reduction of pow with a constant exponent.
//   pow(x, 0) -> 1 and pow(x, 1) -> x          exact (IEEE pow(NaN, 0) = 1)
//   pow(x, n), 2 <= |n| <= 32, n an integer    the shortest addition chain
//                                              of products, 1/chain for n < 0
//   pow(x, 0.5) -> sqrt(x)                     equal except at x = -0 and -inf
//   pow(x, -0.5) -> inversesqrt(x)
//   exp(log(x)) -> x, exp2(log2(x)) -> x       equal for x >= 0; for x < 0 the
//                                              source's NaN becomes x
// With an integer exponent a negative base gives the real value, as the
// interpreter does; GLSL and HLSL leave pow of a negative base undefined,
// so the chain is also the portable form (docs/passes.md).
#include "brdf/Pass.h"
#include "brdf/Rewriter.h"
#include <array>
#include <cmath>
#include <optional>

namespace brdf {

// Shortest addition chains for 1..32 (OEIS A003313 gives their lengths).
const std::vector<unsigned> &additionChain(unsigned n);

namespace {

const std::array<std::vector<unsigned>, 33> kChains = {{
    {}, {1}, {1, 2}, {1, 2, 3}, {1, 2, 4}, {1, 2, 4, 5}, {1, 2, 3, 6}, {1, 2, 4, 6, 7}, {1, 2, 4, 8},
    {1, 2, 4, 8, 9}, {1, 2, 4, 5, 10}, {1, 2, 3, 5, 10, 11}, {1, 2, 3, 6, 12}, {1, 2, 3, 5, 10, 13},
    {1, 2, 3, 5, 7, 14}, {1, 2, 3, 6, 12, 15}, {1, 2, 4, 8, 16}, {1, 2, 4, 8, 16, 17}, {1, 2, 3, 6, 12, 18},
    {1, 2, 4, 8, 16, 18, 19}, {1, 2, 4, 5, 10, 20}, {1, 2, 3, 6, 12, 18, 21}, {1, 2, 3, 5, 10, 11, 22},
    {1, 2, 3, 5, 10, 20, 23}, {1, 2, 3, 6, 12, 24}, {1, 2, 3, 5, 10, 20, 25}, {1, 2, 3, 5, 10, 13, 26},
    {1, 2, 3, 6, 9, 18, 27}, {1, 2, 3, 5, 7, 14, 28}, {1, 2, 3, 5, 7, 14, 28, 29}, {1, 2, 3, 6, 12, 15, 30},
    {1, 2, 3, 5, 10, 20, 30, 31}, {1, 2, 4, 8, 16, 32},
}};

std::optional<double> uniformConstant(const Instruction *x) { return uniformConstantValue(x); }

class PowerReduction final : public Pass {
public:
  std::string_view name() const override { return "pow-reduce"; }

  bool run(Function &f) override {
    Rewriter r(f);
    return r.run([&](Instruction &inst) -> Instruction * {
      Type t = inst.type;
      if ((inst.op == Opcode::Exp && inst.operands[0]->op == Opcode::Log) ||
          (inst.op == Opcode::Exp2 && inst.operands[0]->op == Opcode::Log2))
        return inst.operands[0]->operands[0];
      if (inst.op != Opcode::Pow)
        return nullptr;
      auto e = uniformConstant(inst.operands[1]);
      if (!e)
        return nullptr;
      Instruction *x = inst.operands[0];
      auto one = [&] { return t == Type::Float ? r.constFloat(1) : r.constVec3(1, 1, 1); };
      if (*e == 0)
        return one();
      if (*e == 0.5)
        return r.create(Opcode::Sqrt, t, {x});
      if (*e == -0.5)
        return r.create(Opcode::InverseSqrt, t, {x});
      double magnitude = std::fabs(*e);
      if (magnitude != std::floor(magnitude) || magnitude > 32)
        return nullptr;
      const std::vector<unsigned> &chain = additionChain(unsigned(magnitude));
      std::vector<Instruction *> powers{x};
      for (size_t k = 1; k < chain.size(); ++k) {
        // chain[k] = chain[i] + chain[j] for some earlier i, j.
        Instruction *product = nullptr;
        for (size_t i = 0; i < k && !product; ++i)
          for (size_t j = i; j < k && !product; ++j)
            if (chain[i] + chain[j] == chain[k])
              product = r.create(Opcode::Mul, t, {powers[j], powers[i]});
        powers.push_back(product);
      }
      Instruction *result = powers.back();
      if (*e < 0)
        result = r.create(Opcode::Div, t, {one(), result});
      return result;
    });
  }
};
} // namespace

const std::vector<unsigned> &additionChain(unsigned n) { return kChains.at(n); }

std::unique_ptr<Pass> createPowerReduction(const PassOptions &) { return std::make_unique<PowerReduction>(); }

} // namespace brdf
