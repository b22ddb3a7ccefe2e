// approx: spends the error budget of --max-rel-error on cheaper forms.
//
// Catalogue (include/brdf/Approximations.h has the polynomials and their
// measured errors):
//   exp2(x)    -> approx_exp2(x, d)                  rel. error e_d
//   exp(x)     -> approx_exp2(x * log2(e), d)        rel. error e_d (+ |x| 2^-53)
//   pow(x, y)  -> approx_exp2(y * approx_log2(x, l), d), x >= 0
//                                                    rel. error e_d + ln 2 |y|max a_l
//              (under select(x > 0, ..., 0) when x can be 0: pow(0, y > 0) = 0)
// Everything else stays exact: sqrt and division are single instructions
// already, and the GPU targets map both approximations to their hardware
// exp2 and log2.
//
// Propagation: a backward pass gives each instruction's sensitivity, the
// factor by which a relative error in it reaches the result: 1 through
// products, quotients, sums, min/max and selects (sums are assumed not to
// cancel: where they do, brdf-check's measurement, which a test asserts,
// is the judge), |y|max through pow's base, |x|max through exp, ln 2 |x|max
// through exp2, 1/2 through sqrt; anything else (logs, trigonometry, the
// exponent of pow) stops it: what feeds them is left exact. The pass then
// starts every candidate at its cheapest form and upgrades the one with the
// largest share of the predicted error until the prediction is within half
// the budget (the other half is margin for what the model leaves out).
#include "brdf/Approximations.h"
#include "brdf/ExpressionPrinter.h"
#include "brdf/NumberFormat.h"
#include "brdf/Pass.h"
#include "brdf/RangeAnalysis.h"
#include "brdf/Rewriter.h"
#include <algorithm>
#include <numbers>
#include <optional>
#include <utility>

namespace brdf {

namespace {

// Rough costs in scalar operations, for choosing among forms.
constexpr double kPowCost = 40, kExpCost = 20, kPolynomialOverhead = 6;

struct Option {
  unsigned expDegree = 0, logDegree = 0; // 0: exact
  double error = 0, cost = 0;
};

struct Candidate {
  Instruction *inst;
  double sensitivity;
  std::vector<Option> options; // cheapest first, the exact form last
  size_t chosen = 0;
  double contribution() const { return sensitivity * options[chosen].error; }
};

double magnitude(const ValueRange &r) { return r.value.maxMagnitude(); }

InstructionMap<double> sensitivities(const Function &f, const InstructionMap<ValueRange> &ranges) {
  InstructionMap<double> s(f, 0);
  if (!f.result)
    return s;
  s[f.result] = 1;
  for (size_t i = f.body.size(); i-- > 0;) {
    const Instruction &inst = *f.body[i];
    double mine = std::as_const(s)[&inst];
    if (mine == 0)
      continue;
    auto add = [&](unsigned k, double factor) {
      double v = std::isfinite(factor) ? mine * factor : INFINITY;
      s[inst.operands[k]] += v;
    };
    switch (inst.op) {
    case Opcode::Mul: case Opcode::Div: case Opcode::Add: case Opcode::Sub: case Opcode::Min: case Opcode::Max:
    case Opcode::Neg: case Opcode::Abs: case Opcode::Splat: case Opcode::Extract: case Opcode::MakeVec3:
    case Opcode::Clamp: case Opcode::Saturate:
      for (unsigned k = 0; k < inst.numOperands; ++k)
        add(k, 1);
      break;
    case Opcode::Select:
      add(1, 1);
      add(2, 1);
      break;
    case Opcode::Sqrt: case Opcode::InverseSqrt: add(0, 0.5); break;
    case Opcode::Pow:
      add(0, magnitude(ranges.at(inst.operands[1])));
      add(1, INFINITY);
      break;
    case Opcode::Exp: add(0, magnitude(ranges.at(inst.operands[0]))); break;
    case Opcode::Exp2: add(0, std::numbers::ln2 * magnitude(ranges.at(inst.operands[0]))); break;
    default:
      if (opcodeKind(inst.op) != OpcodeKind::Logic)
        for (unsigned k = 0; k < inst.numOperands; ++k)
          add(k, INFINITY);
      break;
    }
  }
  return s;
}

std::vector<Option> optionsFor(const Instruction &inst, const InstructionMap<ValueRange> &ranges) {
  std::vector<Option> options;
  if (inst.op == Opcode::Exp || inst.op == Opcode::Exp2) {
    // Rounding x * log2(e) costs |x| 2^-53 relative; past |x| = 745 the
    // value is 0 or overflows either way, so larger |x| cost no more.
    double argument = std::min(magnitude(ranges.at(inst.operands[0])), 745.0);
    for (const PolynomialApproximation &e : kExp2Approximations)
      options.push_back({e.degree, 0, e.maxError + argument * 0x1p-52, e.degree + kPolynomialOverhead});
    options.push_back({0, 0, 0, kExpCost});
  } else if (inst.op == Opcode::Pow) {
    double exponent = magnitude(ranges.at(inst.operands[1]));
    if (!std::isfinite(exponent) || ranges.at(inst.operands[0]).value.lo < 0)
      return {};
    std::vector<Option> all;
    for (const PolynomialApproximation &e : kExp2Approximations)
      for (const PolynomialApproximation &l : kLog2Approximations)
        all.push_back({e.degree, l.degree, e.maxError + std::numbers::ln2 * exponent * l.maxError,
                       e.degree + l.degree + 2 * kPolynomialOverhead + 1});
    std::sort(all.begin(), all.end(), [](auto &a, auto &b) { return a.cost < b.cost || (a.cost == b.cost && a.error < b.error); });
    // Keep the Pareto front: each option more accurate than every cheaper one.
    for (const Option &o : all)
      if (options.empty() || o.error < options.back().error)
        options.push_back(o);
    options.push_back({0, 0, 0, kPowCost});
  }
  return options;
}

class Approximation final : public Pass {
public:
  explicit Approximation(const PassOptions &options) : options_(options) {}
  std::string_view name() const override { return "approx"; }

  bool run(Function &f) override {
    if (options_.maxRelativeError <= 0)
      return false;
    auto ranges = computeRanges(f);
    auto sens = sensitivities(f, ranges);
    std::vector<Candidate> candidates;
    for (const auto &inst : f.body) {
      double sensitivity = std::as_const(sens)[inst];
      if (!std::isfinite(sensitivity) || sensitivity == 0)
        continue;
      std::vector<Option> options = optionsFor(*inst, ranges);
      if (options.size() > 1)
        candidates.push_back({inst, sensitivity, std::move(options)});
    }
    if (candidates.empty())
      return false;
    double budget = options_.maxRelativeError / 2, predicted = 0;
    while (true) {
      predicted = 0;
      for (const Candidate &c : candidates)
        predicted += c.contribution();
      if (predicted <= budget)
        break;
      auto worst = std::max_element(candidates.begin(), candidates.end(),
                                    [](auto &a, auto &b) { return a.contribution() < b.contribution(); });
      ++worst->chosen; // the exact form, last, contributes 0: this ends
    }
    InstructionMap<std::optional<Option>> chosen(f);
    bool anyChosen = false;
    for (const Candidate &c : candidates) {
      const Option &o = c.options[c.chosen];
      if (o.expDegree == 0) {
        remark(*c.inst, std::string(opcodeName(c.inst->op)) + " of `" + describeExpression(f, c.inst->operands[0]) +
                            "` stays exact: no cheaper form fits the budget");
        continue;
      }
      chosen[c.inst] = o;
      anyChosen = true;
      std::string form = o.logDegree ? "approx_exp2(degree " + std::to_string(o.expDegree) + ") of y * approx_log2(degree " +
                                           std::to_string(o.logDegree) + ")"
                                     : "approx_exp2(degree " + std::to_string(o.expDegree) + ")";
      remark(*c.inst, std::string(opcodeName(c.inst->op)) + " `" + describeExpression(f, c.inst) + "` -> " + form +
                          ": error " + formatShortest(o.error) + " x sensitivity " + formatShortest(c.sensitivity));
    }
    remark(*f.result, "predicted relative error " + formatShortest(predicted) + " (budget " +
                          formatShortest(options_.maxRelativeError) + ", half kept as margin)");
    if (!anyChosen)
      return false;
    Rewriter r(f);
    return r.run([&](Instruction &inst) -> Instruction * {
      const std::optional<Option> &choice = std::as_const(chosen)[&inst];
      if (!choice)
        return nullptr;
      const Option &o = *choice;
      Type t = inst.type;
      auto approx = [&](Opcode op, Instruction *x, unsigned degree) { return r.create(op, t, {x}, degree); };
      if (inst.op == Opcode::Exp2)
        return approx(Opcode::ApproxExp2, inst.operands[0], o.expDegree);
      if (inst.op == Opcode::Exp) {
        Instruction *scaled = r.create(Opcode::Mul, t, {inst.operands[0], r.broadcast(r.constFloat(std::numbers::log2e), t)});
        return approx(Opcode::ApproxExp2, scaled, o.expDegree);
      }
      Instruction *x = inst.operands[0], *y = inst.operands[1];
      Instruction *logarithm = approx(Opcode::ApproxLog2, x, o.logDegree);
      Instruction *product = r.create(Opcode::Mul, t, {y, logarithm});
      Instruction *value = approx(Opcode::ApproxExp2, product, o.expDegree);
      // x may be an earlier replacement, which the analysis never saw: its
      // range reads as unknown.
      if (std::as_const(ranges)[x].value.lo > 0)
        return value;
      // pow(0, y) is 0 for the y > 0 guard leaves here; the polynomial's is
      // 2^-126. A vec3 takes the same select in each lane.
      auto zeroAtZero = [&](Instruction *base, Instruction *power) {
        Instruction *positive = r.create(Opcode::Gt, Type::Float, {base, r.constFloat(0)});
        return r.create(Opcode::Select, Type::Float, {positive, power, r.constFloat(0)});
      };
      if (t == Type::Float)
        return zeroAtZero(x, value);
      Instruction *lanes[3];
      for (unsigned k = 0; k < 3; ++k) {
        Instruction *baseLane = r.extract(x, k);
        Instruction *valueLane = r.extract(value, k);
        lanes[k] = zeroAtZero(baseLane, valueLane);
      }
      return r.create(Opcode::MakeVec3, Type::Vec3, {lanes[0], lanes[1], lanes[2]});
    });
  }

private:
  PassOptions options_;
  void remark(const Instruction &at, std::string message) {
    if (options_.remarks)
      options_.remarks->push_back({"approx", at.loc, std::move(message)});
  }
};

} // namespace

std::unique_ptr<Pass> createApproximation(const PassOptions &options) { return std::make_unique<Approximation>(options); }

} // namespace brdf
