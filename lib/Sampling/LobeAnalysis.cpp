#include "brdf/LobeAnalysis.h"
#include "brdf/IRBuilder.h"
#include "brdf/ValueCloner.h"
#include "brdf/InstructionMap.h"
#include "brdf/Interpreter.h"
#include "brdf/PassManager.h"
#include "brdf/SamplingCheck.h"
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <functional>

namespace brdf {

const char *lobeKindName(LobeKind kind) {
  switch (kind) {
  case LobeKind::Cosine: return "cosine";
  case LobeKind::GGX: return "ggx";
  case LobeKind::Beckmann: return "beckmann";
  case LobeKind::BlinnPhong: return "blinn-phong";
  case LobeKind::Phong: return "phong";
  }
  return "cosine";
}

const char *lobeRoutine(LobeKind kind) {
  switch (kind) {
  case LobeKind::Cosine: return "cosine-weighted hemisphere (Malley)";
  case LobeKind::GGX: return "GGX visible normals (Heitz 2018)";
  case LobeKind::Beckmann: return "Beckmann normals, D cos theta_h (Walter et al. 2007)";
  case LobeKind::BlinnPhong: return "Blinn-Phong normals, cos^(n+1) theta_h";
  case LobeKind::Phong: return "Phong lobe around the mirror direction, cos^n";
  }
  return "";
}

std::string SamplingPlan::strategy() const {
  std::string out;
  for (const SamplingLobe &lobe : lobes)
    out += (out.empty() ? "" : "+") + std::string(lobeKindName(lobe.kind));
  return out;
}

namespace {

// What a value depends on among the directions.
enum Dependence : unsigned {
  kOnNH = 1,    // through N.H only (or |N x H|^2 = 1 - N.H^2)
  kOnRO = 2,    // through R.O only
  kOnOther = 4, // on a direction some other way
};

// The atoms a lobe's shape is a function of.
enum class Atom { None, NdotH, SinSquaredH, RdotO };

// Which float values of f are N.H, 1 - (N.H)^2 or R.O, found by value, not
// by spelling: a value that reads no parameter and equals one of them at a
// handful of fixed direction pairs in the upper hemisphere is that atom,
// whether the formula wrote dot(N, H), H.z, dot(normalize(I + O), N),
// max(N.H, 0), |N x H|^2 or the mirror vector 2 (N.I) N - I spelled out.
class AtomTable {
public:
  explicit AtomTable(const Function &f) : atoms_(f.instructionLimit(), Atom::None) {
    std::vector<char> readsParameter(f.instructionLimit(), 0), readsDirection(f.instructionLimit(), 0);
    for (const Instruction *x : f.body) {
      readsParameter[x->id] = x->op == Opcode::Param;
      readsDirection[x->id] = x->op == Opcode::Input;
      for (unsigned k = 0; k < x->numOperands; ++k) {
        readsParameter[x->id] |= readsParameter[x->operand(k)->id];
        readsDirection[x->id] |= readsDirection[x->operand(k)->id];
      }
    }
    // Directions no formula singles out: neither axis-aligned nor symmetric.
    const double pairs[][6] = {{0.3, 0.2, 0.9327379053}, {-0.41, 0.1, 0.9066}, {0.7, -0.5, 0.5099019514},
                               {-0.2, -0.6, 0.7745966692}};
    std::vector<Vec3d> params = defaultParamValues(f);
    Interpreter<double> interp(f);
    std::vector<std::vector<Vec3d>> values;
    std::vector<std::array<double, 3>> atomValues;
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        if (a == b)
          continue;
        Vec3d wi = unit(pairs[a]), wo = unit(pairs[b]);
        interp.evaluate(wi, wo, params);
        values.push_back(interp.values());
        Vec3d h = unit({wi[0] + wo[0], wi[1] + wo[1], wi[2] + wo[2]});
        double nh = h[2], ro = -wi[0] * wo[0] - wi[1] * wo[1] + wi[2] * wo[2];
        atomValues.push_back({nh, 1 - nh * nh, ro});
      }
    for (size_t i = 0; i < f.body.size(); ++i) {
      const Instruction *x = f.body[i];
      if (x->type != Type::Float || readsParameter[x->id] || !readsDirection[x->id])
        continue;
      for (Atom atom : {Atom::NdotH, Atom::SinSquaredH, Atom::RdotO}) {
        bool all = true;
        for (size_t n = 0; n < values.size() && all; ++n) {
          double want = atomValues[n][size_t(atom) - 1], got = values[n][i][0];
          all = std::fabs(got - want) <= 1e-9 * std::max(1.0, std::fabs(want));
        }
        if (all) {
          atoms_[x->id] = atom;
          break;
        }
      }
    }
  }
  Atom operator()(const Instruction *x) const { return atoms_[x->id]; }

private:
  static Vec3d unit(const double (&v)[6]) { return unit(Vec3d{v[0], v[1], v[2]}); }
  static Vec3d unit(Vec3d v) {
    double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return {v[0] / l, v[1] / l, v[2] / l};
  }
  std::vector<Atom> atoms_;
};

// A factor of a summand's product and its exponent (+1 or -1).
struct Factor {
  const Instruction *value;
  int exponent;
};

bool isGuardedDivisor(const Instruction *x) {
  const Instruction *c = x->operand(0), *eps = x->operand(1), *v = x->operand(2);
  return c->op == Opcode::Lt && c->operand(0)->op == Opcode::Abs && c->operand(0)->operand(0) == v &&
         c->operand(1) == eps && eps->op == Opcode::Const;
}

void collectFactors(const Instruction *x, int exponent, std::vector<Factor> &out) {
  switch (x->op) {
  case Opcode::Mul:
    collectFactors(x->operand(0), exponent, out);
    collectFactors(x->operand(1), exponent, out);
    return;
  case Opcode::Div:
    collectFactors(x->operand(0), exponent, out);
    collectFactors(x->operand(1), -exponent, out);
    return;
  case Opcode::Neg:
  case Opcode::Splat:
    collectFactors(x->operand(0), exponent, out);
    return;
  case Opcode::Select:
    // The guard's divisor, select(|v| < eps, eps, v): v wherever it matters.
    if (isGuardedDivisor(x)) {
      collectFactors(x->operand(2), exponent, out);
      return;
    }
    out.push_back({x, exponent});
    return;
  default:
    out.push_back({x, exponent});
  }
}

// The summands of the result: through sums, differences, splats and the
// hemisphere mask.
void collectTerms(const Instruction *x, std::vector<const Instruction *> &out) {
  switch (x->op) {
  case Opcode::Add:
  case Opcode::Sub:
    collectTerms(x->operand(0), out);
    collectTerms(x->operand(1), out);
    return;
  case Opcode::Splat:
  case Opcode::Hemisphere:
    collectTerms(x->operand(0), out);
    return;
  default:
    out.push_back(x);
  }
}

// Copies the values a root needs into `g` (whose parameters are f's), with
// each atom replaced by what `substitute` builds for it while one is set,
// and the approx pass's polynomials by the exact functions they stand for:
// a lobe is recognised, and its parameter read, from the formula itself.
class Cloner {
public:
  Cloner(const Function &f, const AtomTable &atoms, Function &g) : b_(g), cloner_(f, b_) {
    cloner_.replaces = [this, &atoms](const Instruction *x) { return substitute && atoms(x) != Atom::None; };
    cloner_.replacement = [this, &atoms](const Instruction *x, IRBuilder &b) { return substitute(atoms(x), b); };
    cloner_.opcodeOf = [](const Instruction *x) {
      return x->op == Opcode::ApproxExp2 ? Opcode::Exp2 : x->op == Opcode::ApproxLog2 ? Opcode::Log2 : x->op;
    };
  }
  std::function<Instruction *(Atom, IRBuilder &)> substitute;

  Instruction *clone(const Instruction *root) { return cloner_.clone(root); }
  IRBuilder &builder() { return b_; }

private:
  IRBuilder b_;
  ValueCloner cloner_;
};

Function emptyLike(const Function &f, const std::string &what) {
  Function g;
  g.name = f.name + " " + what;
  g.sourceFile = f.sourceFile;
  g.tangentFrame = f.tangentFrame;
  g.params = f.params;
  g.cosineIncluded = f.cosineIncluded;
  return g;
}

// The families a shape s(x) = D(x) / D(1) is matched against, x = N.H (or
// R.O for Phong), and the parameter each reads from s.
constexpr double kFitPoint = 0.999;     // where the exponents and Beckmann's alpha are read
constexpr double kShapeTolerance = 2e-3; // |log s - log family| allowed at every test point
const double kTestPoints[] = {0.05, 0.2, 0.4, 0.6, 0.75, 0.9, 0.97, 0.995};

struct Family {
  LobeKind kind;
  int power = 0; // Beckmann: the shape is exp(-tan^2 / alpha^2) x^power
};

// log(D(x) / D(1)) of a family, the quantity compared.
double familyLogShape(const Family &fam, double parameter, double x) {
  if (fam.kind == LobeKind::GGX) {
    double a2 = parameter * parameter, d = x * x * (a2 - 1) + 1;
    return std::log(a2 * a2 / (d * d)); // D(1) = 1 / (pi a2), D(x) = a2 / (pi d^2)
  }
  if (fam.kind == LobeKind::Beckmann)
    return (x * x - 1) / (parameter * parameter * x * x) + fam.power * std::log(x);
  return parameter * std::log(x);
}

// One summand's analysis.
struct TermShape {
  Atom variable = Atom::None; // NdotH or RdotO
  std::vector<Factor> shapeFactors;
};

class Planner {
public:
  explicit Planner(const Function &f) : f_(f), atoms_(f), dependence_(f.instructionLimit(), 0) {
    for (const Instruction *x : f.body) {
      unsigned d = 0;
      Atom atom = atoms_(x);
      if (atom == Atom::NdotH || atom == Atom::SinSquaredH)
        d = kOnNH;
      else if (atom == Atom::RdotO)
        d = kOnRO;
      else if (x->op == Opcode::Input)
        d = kOnOther;
      else
        for (unsigned k = 0; k < x->numOperands; ++k)
          d |= dependence_[x->operand(k)->id];
      dependence_[x->id] = d;
    }
    parameterSets_ = samplingParameterSets(f, defaultParamValues(f));
  }

  SamplingPlan plan() {
    SamplingPlan out;
    std::vector<const Instruction *> terms;
    collectTerms(f_.result, terms);
    std::vector<const Instruction *> cosineTerms;
    for (const Instruction *term : terms) {
      Remark remark{"sampling", term->loc, ""};
      std::string reason;
      std::optional<SamplingLobe> lobe = recognise(term, reason);
      if (lobe && out.lobes.size() + 1 >= kMaxSamplingLobes) {
        lobe.reset();
        reason = fmt::format("the plan holds {} lobes already, the most it takes", kMaxSamplingLobes);
      }
      if (!lobe) {
        cosineTerms.push_back(term);
        remark.message = "summand sampled by the cosine: " + reason;
      } else {
        remark.message = fmt::format("summand is a {} lobe, sampled by {}", lobeKindName(lobe->kind),
                                     lobeRoutine(lobe->kind));
        out.lobes.push_back(std::move(*lobe));
      }
      out.remarks.push_back(std::move(remark));
    }
    // The cosine lobe comes first in every plan: it samples the summands
    // no lobe matched, and takes the glossy lobes' defensive shares.
    SamplingLobe cosine;
    cosine.weight = weightOf(cosineTerms, out.lobes.empty() ? 1.0 : 0.0);
    out.lobes.insert(out.lobes.begin(), std::move(cosine));
    return out;
  }

private:
  std::optional<SamplingLobe> recognise(const Instruction *term, std::string &reason) {
    unsigned d = dependence_[term->id];
    if (d == 0) {
      reason = "it does not depend on the directions (Lambertian; the cosine is its exact density)";
      return std::nullopt;
    }
    std::vector<Factor> factors;
    collectFactors(term, 1, factors);
    TermShape shape;
    for (const Factor &factor : factors) {
      unsigned fd = dependence_[factor.value->id];
      if (fd == kOnNH)
        shape.shapeFactors.push_back(factor);
    }
    shape.variable = Atom::NdotH;
    if (shape.shapeFactors.empty()) {
      for (const Factor &factor : factors)
        if (dependence_[factor.value->id] == kOnRO)
          shape.shapeFactors.push_back(factor);
      shape.variable = Atom::RdotO;
    }
    if (shape.shapeFactors.empty()) {
      reason = "no factor of its product depends on the directions through N.H or R.O alone";
      return std::nullopt;
    }
    const std::vector<Family> families =
        shape.variable == Atom::RdotO
            ? std::vector<Family>{{LobeKind::Phong}}
            : std::vector<Family>{{LobeKind::GGX}, {LobeKind::Beckmann, -4}, {LobeKind::Beckmann, 0},
                                  {LobeKind::Beckmann, -3}, {LobeKind::BlinnPhong}};
    for (const Family &fam : families) {
      std::optional<Function> parameter = parameterFunction(shape, fam);
      if (parameter && matches(shape, fam, *parameter)) {
        SamplingLobe lobe;
        lobe.kind = fam.kind;
        lobe.weight = weightOf({term});
        lobe.parameter = std::move(parameter);
        return lobe;
      }
    }
    reason = std::string("its factor in ") + (shape.variable == Atom::RdotO ? "R.O" : "N.H") +
             " matches none of GGX, Beckmann or a power within " + fmt::format("{}", kShapeTolerance) +
             " in log at the test points";
    return std::nullopt;
  }

  // The product of the shape factors, cloned into the cloner's function,
  // with the variable (N.H or R.O) replaced by `variable`'s value.
  Instruction *shapeOf(Cloner &cloner, const TermShape &shape, const std::function<Instruction *(IRBuilder &)> &variable) {
    cloner.substitute = [&](Atom atom, IRBuilder &b) -> Instruction * {
      if (atom == Atom::NdotH || atom == Atom::RdotO)
        return variable(b);
      if (atom == Atom::SinSquaredH) {
        Instruction *x = variable(b);
        return b.create(Opcode::Sub, Type::Float, {b.constFloat(1), b.create(Opcode::Mul, Type::Float, {x, x})});
      }
      return nullptr;
    };
    IRBuilder &b = cloner.builder();
    Instruction *product = nullptr;
    for (const Factor &factor : shape.shapeFactors) {
      Instruction *v = cloner.clone(factor.value);
      if (v->type != Type::Float)
        v = b.extract(v, 1); // a colour-valued shape: its green channel carries the shape
      if (factor.exponent < 0)
        v = b.create(Opcode::Div, Type::Float, {b.constFloat(1), v});
      product = product ? b.create(Opcode::Mul, Type::Float, {product, v}) : v;
    }
    cloner.substitute = nullptr; // it refers to `variable`
    return product;
  }
  Instruction *shapeAt(Cloner &cloner, const TermShape &shape, double x) {
    return shapeOf(cloner, shape, [x](IRBuilder &b) { return b.constFloat(x); });
  }
  // The shape as a function of I.z: evaluated at wi = (sqrt(1 - x^2), 0, x)
  // it is s(x).
  Function shapeFunction(const TermShape &shape) {
    Function g = emptyLike(f_, "lobe shape");
    Cloner cloner(f_, atoms_, g);
    g.result = shapeOf(cloner, shape, [](IRBuilder &b) { return b.extract(b.input(Builtin::I), 2); });
    g.removeDeadInstructions();
    return g;
  }

  // The family's parameter as a function of the BRDF's parameters, read
  // from the shape: GGX from s(1/2) / s(1) (below); Beckmann alpha^2 =
  // -(1 - x0^2) / (x0^2 log(s(x0) / (s(1) x0^p))); a power n = log(s(x0) /
  // s(1)) / log(x0).
  std::optional<Function> parameterFunction(const TermShape &shape, const Family &fam) {
    Function g = emptyLike(f_, std::string(lobeKindName(fam.kind)) + " parameter");
    Cloner cloner(f_, atoms_, g);
    IRBuilder &b = cloner.builder();
    Instruction *atOne = shapeAt(cloner, shape, 1.0);
    Instruction *result = nullptr;
    if (fam.kind == LobeKind::GGX) {
      // r = sqrt(s(x1) / s(1)) = a^2 / (x1^2 (a^2 - 1) + 1), so a^2 = r (1 - x1^2) / (1 - r x1^2): read
      // at x1 = 1/2, where no way of writing D is singular (the tan form is at 0).
      const double x1 = 0.5;
      Instruction *r = b.create(Opcode::Sqrt, Type::Float,
                                {b.create(Opcode::Div, Type::Float, {shapeAt(cloner, shape, x1), atOne})});
      Instruction *num = b.create(Opcode::Mul, Type::Float, {r, b.constFloat(1 - x1 * x1)});
      Instruction *den = b.create(Opcode::Sub, Type::Float,
                                  {b.constFloat(1), b.create(Opcode::Mul, Type::Float, {r, b.constFloat(x1 * x1)})});
      result = b.create(Opcode::Sqrt, Type::Float, {b.create(Opcode::Div, Type::Float, {num, den})});
    } else {
      const double x0 = kFitPoint;
      Instruction *ratio = b.create(Opcode::Div, Type::Float, {shapeAt(cloner, shape, x0), atOne});
      Instruction *logRatio = b.create(Opcode::Log, Type::Float, {ratio});
      if (fam.kind == LobeKind::Beckmann) {
        logRatio = b.create(Opcode::Sub, Type::Float, {logRatio, b.constFloat(fam.power * std::log(x0))});
        Instruction *alpha2 = b.create(Opcode::Div, Type::Float,
                                       {b.constFloat(-(1 - x0 * x0) / (x0 * x0)), logRatio});
        result = b.create(Opcode::Sqrt, Type::Float, {alpha2});
      } else {
        result = b.create(Opcode::Div, Type::Float, {logRatio, b.constFloat(std::log(x0))});
      }
    }
    g.result = result;
    g.removeDeadInstructions();
    return g;
  }

  // Whether the shape is the family's at every parameter set and test point.
  bool matches(const TermShape &shape, const Family &fam, const Function &parameter) {
    Function shapeFn = shapeFunction(shape);
    Interpreter<double> paramInterp(parameter), shapeInterp(shapeFn);
    auto s = [&](const std::vector<Vec3d> &params, double x) {
      Vec3d w{std::sqrt(std::max(0.0, 1 - x * x)), 0, x};
      return shapeInterp.evaluate(w, {0, 0, 1}, params)[0];
    };
    for (const std::vector<Vec3d> &params : parameterSets_) {
      double p = paramInterp.evaluate({0, 0, 1}, {0, 0, 1}, params)[0];
      if (!std::isfinite(p) || p <= 0)
        return false;
      double atOne = s(params, 1.0);
      if (!std::isfinite(atOne) || atOne <= 0)
        return false;
      for (double x : kTestPoints) {
        double expected = familyLogShape(fam, p, x);
        if (!std::isfinite(expected) || expected < -600)
          continue; // the family is below double's range there: nothing to compare
        double value = s(params, x);
        if (!(value > 0) || !std::isfinite(value))
          return false;
        if (std::fabs(std::log(value / atOne) - expected) > kShapeTolerance)
          return false;
      }
    }
    return true;
  }

  // The sum of `terms` (a colour where one is), or `none` where there are none.
  Function weightOf(const std::vector<const Instruction *> &terms, double none = 1.0) {
    Function g = emptyLike(f_, "lobe weight");
    Cloner cloner(f_, atoms_, g);
    IRBuilder &b = cloner.builder();
    Instruction *sum = nullptr;
    for (const Instruction *term : terms) {
      Instruction *v = cloner.clone(term);
      sum = sum ? b.elementwise(Opcode::Add, {sum, v}) : v;
    }
    g.result = sum ? sum : b.constFloat(none);
    g.removeDeadInstructions();
    return g;
  }

  const Function &f_;
  AtomTable atoms_;
  std::vector<unsigned> dependence_;
  std::vector<std::vector<Vec3d>> parameterSets_;
};

} // namespace

std::vector<std::pair<const Instruction *, int>> productFactors(const Instruction *x) {
  std::vector<Factor> factors;
  collectFactors(x, 1, factors);
  std::vector<std::pair<const Instruction *, int>> out;
  for (const Factor &factor : factors)
    out.push_back({factor.value, factor.exponent});
  return out;
}

SamplingPlan planSampling(const Function &f) {
  SamplingPlan plan = Planner(f).plan();
  // The cut-out functions repeat the formula's subexpressions and hold the
  // constants the shape was read at: folded and shared, as -O1 would.
  PassManager cleanup;
  cleanup.addOptimizationLevel(1);
  for (SamplingLobe &lobe : plan.lobes) {
    cleanup.run(lobe.weight);
    if (lobe.parameter)
      cleanup.run(*lobe.parameter);
  }
  return plan;
}

} // namespace brdf
