// fresnel-inline: expands fresnel(f0, c) into IR, as --fresnel chooses:
//   schlick  f0 + (1 - f0) (1 - c)^5, the fifth power as three products
//            (Schlick 1994, "An Inexpensive BRDF Model for Physically-based
//            Rendering", Eq. 15): the language's meaning of fresnel.
//   exact    the unpolarised dielectric Fresnel reflectance with the index
//            of refraction that gives f0 at normal incidence,
//            eta = (1 + sqrt f0) / (1 - sqrt f0) (Cook & Torrance 1982, Eq. 8
//            with g = sqrt(eta^2 + c^2 - 1)).
//   sg       Schlick with the power replaced by the spherical-Gaussian fit
//            exp2((-5.55473 c - 6.98316) c) (Karis 2013, "Real Shading in
//            Unreal Engine 4"): within the bound docs/passes.md states.
#include "brdf/Expansions.h"
#include "brdf/Pass.h"
#include "brdf/Rewriter.h"

namespace brdf {
namespace {

class FresnelInline final : public Pass {
public:
  explicit FresnelInline(const PassOptions &options) : mode_(options.fresnel) {}
  std::string_view name() const override { return "fresnel-inline"; }

  bool run(Function &f) override {
    Rewriter r(f);
    return r.run([&](Instruction &inst) -> Instruction * {
      if (inst.op != Opcode::Fresnel)
        return nullptr;
      Type t = inst.type;
      Instruction *f0 = inst.operands[0], *c = inst.operands[1];
      auto k = [&](double v) { return t == Type::Float ? r.constFloat(v) : r.constVec3(v, v, v); };
      auto op = [&](Opcode o, Instruction *x, Instruction *y) { return r.create(o, t, {x, y}); };
      // One statement per instruction: argument evaluation order is
      // unspecified in C++, and the output must not depend on the compiler.
      if (mode_ == FresnelExpansion::Exact) {
        Instruction *cv = r.broadcast(c, t);
        Instruction *one = k(1);
        Instruction *s = r.create(Opcode::Sqrt, t, {f0});
        Instruction *onePlusS = op(Opcode::Add, one, s);
        Instruction *oneMinusS = op(Opcode::Sub, one, s);
        Instruction *eta = op(Opcode::Div, onePlusS, oneMinusS);
        Instruction *eta2 = op(Opcode::Mul, eta, eta);
        Instruction *c2 = op(Opcode::Mul, cv, cv);
        Instruction *g2 = op(Opcode::Sub, op(Opcode::Add, eta2, c2), one);
        Instruction *g = r.create(Opcode::Sqrt, t, {g2});
        Instruction *gmc = op(Opcode::Sub, g, cv);
        Instruction *gpc = op(Opcode::Add, g, cv);
        Instruction *q = op(Opcode::Div, gmc, gpc);
        Instruction *numerator = op(Opcode::Sub, op(Opcode::Mul, cv, gpc), one);
        Instruction *denominator = op(Opcode::Add, op(Opcode::Mul, cv, gmc), one);
        Instruction *p = op(Opcode::Div, numerator, denominator);
        Instruction *half = k(0.5);
        Instruction *halfQ2 = op(Opcode::Mul, half, op(Opcode::Mul, q, q));
        Instruction *onePlusP2 = op(Opcode::Add, one, op(Opcode::Mul, p, p));
        return op(Opcode::Mul, halfQ2, onePlusP2);
      }
      if (mode_ == FresnelExpansion::Schlick)
        return schlickFresnel(r, f0, c, t);
      Instruction *slope = r.create(Opcode::Mul, Type::Float, {r.constFloat(-5.55473), c});
      Instruction *inner = r.create(Opcode::Sub, Type::Float, {slope, r.constFloat(6.98316)});
      Instruction *exponent = r.create(Opcode::Mul, Type::Float, {inner, c});
      Instruction *weight = r.create(Opcode::Exp2, Type::Float, {exponent});
      Instruction *oneMinus = op(Opcode::Sub, k(1), f0);
      Instruction *scaled = op(Opcode::Mul, oneMinus, r.broadcast(weight, t));
      return op(Opcode::Add, f0, scaled);
    });
  }

private:
  FresnelExpansion mode_;
};
} // namespace

std::unique_ptr<Pass> createFresnelInline(const PassOptions &options) { return std::make_unique<FresnelInline>(options); }

} // namespace brdf
