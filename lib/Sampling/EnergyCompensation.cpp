#include "brdf/EnergyCompensation.h"
#include "brdf/IRBuilder.h"
#include "brdf/ValueCloner.h"
#include "brdf/LobeAnalysis.h"
#include "brdf/Furnace.h"
#include "brdf/Sampler.h"
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace brdf {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr unsigned kMuSamples = 32, kParameterSamples = 14, kGridSide = 48;
constexpr unsigned kMuDegree = 8, kParameterDegree = 6;

// Copies `root`'s values into `g` (whose parameters are f's), with each
// fresnel() replaced by white (1).
Instruction *cloneWhite(const Function &f, Function &g, const Instruction *root) {
  IRBuilder b(g);
  ValueCloner cloner(f, b);
  cloner.replaces = [](const Instruction *x) { return x->op == Opcode::Fresnel; };
  cloner.replacement = [](const Instruction *x, IRBuilder &into) {
    return x->type == Type::Float ? into.constFloat(1) : into.constVec3(1, 1, 1);
  };
  return cloner.clone(root);
}

// Which values of g read a direction.
std::vector<char> readsDirection(const Function &g) {
  std::vector<char> out(g.instructionLimit(), 0);
  for (const Instruction *x : g.body) {
    out[x->id] = x->op == Opcode::Input;
    for (unsigned k = 0; k < x->numOperands; ++k)
      out[x->id] |= out[x->operand(k)->id];
  }
  return out;
}

// The parameters each value of g reads.
std::vector<std::vector<unsigned>> parametersRead(const Function &g) {
  std::vector<std::vector<unsigned>> out(g.instructionLimit());
  for (const Instruction *x : g.body) {
    std::vector<unsigned> &mine = out[x->id];
    if (x->op == Opcode::Param)
      mine.push_back(x->index);
    for (unsigned k = 0; k < x->numOperands; ++k)
      for (unsigned p : out[x->operand(k)->id])
        if (std::find(mine.begin(), mine.end(), p) == mine.end())
          mine.push_back(p);
  }
  return out;
}

// Least squares by the normal equations, solved by Gaussian elimination
// with partial pivoting (a few dozen unknowns).
std::vector<double> leastSquares(const std::vector<std::vector<double>> &rows, const std::vector<double> &values) {
  const size_t n = rows.front().size();
  std::vector<std::vector<double>> a(n, std::vector<double>(n + 1, 0));
  for (size_t r = 0; r < rows.size(); ++r)
    for (size_t i = 0; i < n; ++i) {
      for (size_t j = 0; j < n; ++j)
        a[i][j] += rows[r][i] * rows[r][j];
      a[i][n] += rows[r][i] * values[r];
    }
  for (size_t c = 0; c < n; ++c) {
    size_t pivot = c;
    for (size_t r = c + 1; r < n; ++r)
      if (std::fabs(a[r][c]) > std::fabs(a[pivot][c]))
        pivot = r;
    std::swap(a[c], a[pivot]);
    for (size_t r = 0; r < n; ++r) {
      if (r == c || a[c][c] == 0)
        continue;
      double k = a[r][c] / a[c][c];
      for (size_t j = c; j <= n; ++j)
        a[r][j] -= k * a[c][j];
    }
  }
  std::vector<double> x(n);
  for (size_t i = 0; i < n; ++i)
    x[i] = a[i][i] != 0 ? a[i][n] / a[i][i] : 0;
  return x;
}

// Chebyshev polynomials T_0..T_n at y: the fit's basis, whose
// coefficients stay of the size of E itself, so that float evaluates it
// to a few ulps (the power basis on [0, 1] cancelled to 10% in float).
std::vector<double> chebyshev(double y, unsigned n) {
  std::vector<double> t{1, y};
  while (t.size() <= n)
    t.push_back(2 * y * t[t.size() - 1] - t[t.size() - 2]);
  t.resize(n + 1);
  return t;
}

// The basis: T_i(2 mu - 1) T_j(s), i <= kMuDegree, j <= the parameter's
// degree (j = 0 alone for a fixed lobe).
std::vector<double> basis(double mu, double s, unsigned parameterDegree) {
  std::vector<double> out, tm = chebyshev(2 * mu - 1, kMuDegree), ts = chebyshev(s, parameterDegree);
  for (unsigned i = 0; i <= kMuDegree; ++i)
    for (unsigned j = 0; j <= parameterDegree; ++j)
      out.push_back(tm[i] * ts[j]);
  return out;
}

// sum_k d_k T_k(y) in IR by Clenshaw's recurrence.
Instruction *clenshaw(IRBuilder &b, const std::vector<Instruction *> &d, Instruction *y) {
  Instruction *two = b.create(Opcode::Mul, Type::Float, {b.constFloat(2), y});
  Instruction *b1 = b.constFloat(0), *b2 = b.constFloat(0);
  for (size_t k = d.size() - 1; k >= 1; --k) {
    Instruction *bk = b.create(Opcode::Sub, Type::Float,
                               {b.create(Opcode::Add, Type::Float, {d[k], b.create(Opcode::Mul, Type::Float, {two, b1})}), b2});
    b2 = b1;
    b1 = bk;
  }
  return b.create(Opcode::Sub, Type::Float,
                  {b.create(Opcode::Add, Type::Float, {d[0], b.create(Opcode::Mul, Type::Float, {y, b1})}), b2});
}
Instruction *clenshaw(IRBuilder &b, const std::vector<double> &d, Instruction *y) {
  std::vector<Instruction *> constants;
  for (double c : d)
    constants.push_back(b.constFloat(c));
  return clenshaw(b, constants, y);
}

// sum c_ij T_i(2 mu - 1) T_j(s): each inner sum in s, then the outer in mu.
Instruction *polynomial(IRBuilder &b, const std::vector<double> &c, Instruction *mu, Instruction *s,
                        unsigned parameterDegree) {
  std::vector<Instruction *> inner;
  for (unsigned i = 0; i <= kMuDegree; ++i)
    inner.push_back(clenshaw(
        b, std::vector<double>(c.begin() + i * (parameterDegree + 1), c.begin() + (i + 1) * (parameterDegree + 1)), s));
  Instruction *x = b.create(Opcode::Sub, Type::Float, {b.create(Opcode::Mul, Type::Float, {b.constFloat(2), mu}),
                                                       b.constFloat(1)});
  return clenshaw(b, inner, x);
}

// m_i = 2 integral over [0, 1] of T_i(2 mu - 1) mu dmu (Gauss-Legendre, 16
// points: exact for these degrees).
std::vector<double> cosineMoments() {
  static const double x[8] = {0.0950125098376374, 0.2816035507792589, 0.4580167776572274, 0.6178762444026438,
                              0.7554044083550030, 0.8656312023878318, 0.9445750230732326, 0.9894009349916499};
  static const double w[8] = {0.1894506104550685, 0.1826034150449236, 0.1691565193950025, 0.1495959888165767,
                              0.1246289712555339, 0.0951585116824928, 0.0622535239386479, 0.0271524594117541};
  std::vector<double> m(kMuDegree + 1, 0);
  for (int k = 0; k < 8; ++k)
    for (double y : {-x[k], x[k]}) {
      double mu = (y + 1) / 2;
      std::vector<double> t = chebyshev(y, kMuDegree);
      for (unsigned i = 0; i <= kMuDegree; ++i)
        m[i] += w[k] / 2 * 2 * t[i] * mu;
    }
  return m;
}

} // namespace

Status compensateEnergy(Function &f, std::vector<Remark> *remarks, std::vector<EnergyCompensationReport> *reports) {
  SamplingPlan plan = planSampling(f);
  struct Term {
    Instruction *value;
    EnergyCompensationReport report;
    SourceLocation loc;
  };
  std::vector<Term> terms;
  for (const SamplingLobe &lobe : plan.lobes) {
    if (lobe.kind != LobeKind::GGX && lobe.kind != LobeKind::Beckmann && lobe.kind != LobeKind::BlinnPhong)
      continue;
    // The lobe with white Fresnel, split into its weight and the unit lobe
    // whose albedo the table holds.
    Function white;
    white.params = f.params;
    white.cosineIncluded = f.cosineIncluded;
    white.result = cloneWhite(lobe.weight, white, lobe.weight.result);
    std::vector<char> directional = readsDirection(white);
    std::vector<std::pair<const Instruction *, int>> factors = productFactors(white.result);
    // A direction-free factor is the lobe's weight (ks), which scales the
    // compensation as it scales the lobe, when it reads parameters and none
    // that the directional factors read; the others (alpha^2 in D, pi, 4)
    // are the lobe's normalisation, and part of the albedo tabulated.
    std::vector<std::vector<unsigned>> readsParams = parametersRead(white);
    std::vector<unsigned> directionalParams;
    for (auto [factor, exponent] : factors)
      if (directional[factor->id])
        for (unsigned p : readsParams[factor->id])
          directionalParams.push_back(p);
    std::vector<char> isWeight(white.instructionLimit(), 0);
    for (auto [factor, exponent] : factors) {
      if (directional[factor->id] || readsParams[factor->id].empty())
        continue;
      bool shared = false;
      for (unsigned p : readsParams[factor->id])
        shared |= std::find(directionalParams.begin(), directionalParams.end(), p) != directionalParams.end();
      isWeight[factor->id] = !shared;
    }
    Function unit;
    unit.params = f.params;
    unit.cosineIncluded = f.cosineIncluded;
    {
      IRBuilder b(unit);
      Instruction *product = nullptr;
      for (auto [factor, exponent] : factors) {
        if (isWeight[factor->id])
          continue;
        Instruction *v = cloneWhite(white, unit, factor);
        if (v->type != Type::Float)
          v = b.extract(v, 1);
        if (exponent < 0)
          v = b.create(Opcode::Div, Type::Float, {b.constFloat(1), v});
        product = product ? b.create(Opcode::Mul, Type::Float, {product, v}) : v;
      }
      if (!product)
        continue;
      unit.result = product;
      unit.removeDeadInstructions();
    }
    std::vector<unsigned> read;
    for (const Instruction *x : unit.body)
      if (x->op == Opcode::Param && std::find(read.begin(), read.end(), x->index) == read.end())
        read.push_back(x->index);
    if (read.size() > 1)
      return failure(fmt::format("--energy-compensation: the {} lobe at {}:{}:{} depends on {} parameters besides "
                                 "fresnel() ({} and {}): its albedo table can run over one; bind the others",
                                 lobeKindName(lobe.kind), f.sourceFile.empty() ? f.name : f.sourceFile,
                                 lobe.weight.result->loc.line, lobe.weight.result->loc.column, read.size(),
                                 f.params[read[0]].name, f.params[read[1]].name));
    std::optional<unsigned> driver;
    if (!read.empty()) {
      const Parameter &p = f.params[read[0]];
      if (p.kind != ParamKind::Float || !p.range)
        return failure(fmt::format("--energy-compensation: {}:{}:{}: the lobe's parameter '{}' needs a declared range "
                                   "(param {} = ... in [lo, hi]) to tabulate over",
                                   f.sourceFile.empty() ? f.name : f.sourceFile, p.loc.line, p.loc.column, p.name,
                                   p.name));
      driver = read[0];
    }
    // The table: E(mu, p) by the lobe's own sampler, stratified.
    SamplingPlan unitPlan = planSampling(unit);
    Sampler sampler(unit, unitPlan);
    Interpreter<double> eval(unit);
    const unsigned np = driver ? kParameterSamples : 1, degree = driver ? kParameterDegree : 0;
    const double lo = driver ? f.params[*driver].range->first : 0, hi = driver ? f.params[*driver].range->second : 0;
    // A range over a decade or more (alpha in [0.01, 1]) is tabulated and
    // fitted in log: the albedo changes fastest at the smooth end.
    const bool logScale = driver && lo > 0 && hi >= 10 * lo;
    std::vector<std::vector<double>> rows;
    std::vector<double> table;
    std::vector<Vec3d> params = defaultParamValues(f);
    for (unsigned k = 0; k < np; ++k) {
      // Chebyshev nodes over the range: the fit is best where it is judged.
      double s = np > 1 ? -std::cos(kPi * (k + 0.5) / np) : 0;
      if (driver) {
        double v = logScale ? std::exp(std::log(lo) + (s + 1) / 2 * (std::log(hi) - std::log(lo)))
                            : lo + (s + 1) / 2 * (hi - lo);
        params[*driver] = {v, v, v};
      }
      for (unsigned m = 0; m < kMuSamples; ++m) {
        double mu = (m + 0.5) / kMuSamples;
        Vec3d wo{std::sqrt(1 - mu * mu), 0, mu};
        SampledAlbedo albedo = sampledAlbedo(unit, sampler, eval, wo, params, kGridSide, 7919 * k + m);
        table.push_back(std::isfinite(albedo.albedo) ? std::min(1.0, albedo.albedo) : 0.0);
        rows.push_back(basis(mu, s, degree));
      }
    }
    std::vector<double> c = leastSquares(rows, table);
    EnergyCompensationReport report;
    report.muSamples = kMuSamples;
    report.parameterSamples = np;
    report.directionsPerEntry = kGridSide * kGridSide;
    report.drivenBy = driver ? f.params[*driver].name : "";
    for (size_t r = 0; r < rows.size(); ++r) {
      double fit = 0;
      for (size_t i = 0; i < c.size(); ++i)
        fit += c[i] * rows[r][i];
      report.maxFitError = std::max(report.maxFitError, std::fabs(fit - table[r]));
    }
    // E_avg(s) = 2 integral of E(mu, s) mu dmu = sum_j (sum_i c_ij m_i) T_j(s).
    std::vector<double> avg(degree + 1, 0), moments = cosineMoments();
    for (unsigned i = 0; i <= kMuDegree; ++i)
      for (unsigned j = 0; j <= degree; ++j)
        avg[j] += c[i * (degree + 1) + j] * moments[i];

    // The term, in f: the lobe's weight times (1 - E(mu_i)) (1 - E(mu_o))
    // / (pi (1 - E_avg)).
    IRBuilder b(f);
    b.setLocation(lobe.weight.result->loc);
    Instruction *s = b.constFloat(0);
    if (driver) {
      Instruction *p = b.param(*driver);
      double a = lo, z = hi;
      if (logScale) {
        p = b.create(Opcode::Log, Type::Float, {b.create(Opcode::Max, Type::Float, {p, b.constFloat(lo)})});
        a = std::log(lo), z = std::log(hi);
      }
      s = b.create(Opcode::Sub, Type::Float,
                   {b.create(Opcode::Mul, Type::Float, {p, b.constFloat(2 / (z - a))}), b.constFloat(1 + 2 * a / (z - a))});
      s = b.create(Opcode::Clamp, Type::Float, {s, b.constFloat(-1), b.constFloat(1)});
    }
    Instruction *n = b.input(Builtin::N);
    auto mu = [&](Builtin dir) {
      return b.create(Opcode::Saturate, Type::Float, {b.create(Opcode::Dot, Type::Float, {n, b.input(dir)})});
    };
    auto oneMinusE = [&](Instruction *m) {
      Instruction *e = b.create(Opcode::Saturate, Type::Float, {polynomial(b, c, m, s, degree)});
      return b.create(Opcode::Sub, Type::Float, {b.constFloat(1), e});
    };
    Instruction *eavg = b.create(Opcode::Saturate, Type::Float, {clenshaw(b, avg, s)});
    Instruction *denominator = b.create(
        Opcode::Mul, Type::Float,
        {b.constFloat(kPi), b.create(Opcode::Max, Type::Float,
                                     {b.create(Opcode::Sub, Type::Float, {b.constFloat(1), eavg}), b.constFloat(1e-4)})});
    Instruction *term = b.create(Opcode::Div, Type::Float,
                                 {b.create(Opcode::Mul, Type::Float, {oneMinusE(mu(Builtin::I)), oneMinusE(mu(Builtin::O))}),
                                  denominator});
    if (f.cosineIncluded)
      term = b.create(Opcode::Mul, Type::Float, {term, mu(Builtin::I)});
    // The lobe's fresnel(f0, c), if it has one, through its hemispherical
    // average F_avg = f0 + (1 - f0) / 21 (Schlick's): Kulla & Conty's
    // F_avg^2 E_avg / (1 - F_avg (1 - E_avg)), which is 1 for white f0.
    const Instruction *fresnel = nullptr;
    for (const Instruction *x : lobe.weight.body)
      if (x->op == Opcode::Fresnel) {
        fresnel = x;
        break;
      }
    if (fresnel) {
      ValueCloner cloner(lobe.weight, b);
      Instruction *f0 = cloner.clone(fresnel->operand(0));
      Instruction *favg = b.elementwise(
          Opcode::Add, {f0, b.elementwise(Opcode::Div, {b.elementwise(Opcode::Sub, {b.constFloat(1), f0}), b.constFloat(21)})});
      Instruction *numerator = b.elementwise(Opcode::Mul, {b.elementwise(Opcode::Mul, {favg, favg}), eavg});
      Instruction *below = b.elementwise(
          Opcode::Sub, {b.constFloat(1), b.elementwise(Opcode::Mul, {favg, b.elementwise(Opcode::Sub, {b.constFloat(1), eavg})})});
      Instruction *colour = b.elementwise(
          Opcode::Div, {numerator, b.elementwise(Opcode::Max, {below, b.constFloat(1e-4)})});
      term = b.elementwise(Opcode::Mul, {term, colour});
    }
    // The lobe's weight, cloned into f.
    Instruction *scaled = term;
    for (auto [factor, exponent] : factors) {
      if (!isWeight[factor->id])
        continue;
      Instruction *v = cloneWhite(white, f, factor);
      if (v->type == Type::Vec3 && scaled->type == Type::Float)
        scaled = b.splat(scaled);
      if (v->type == Type::Float && scaled->type == Type::Vec3)
        v = b.splat(v);
      scaled = b.create(exponent < 0 ? Opcode::Div : Opcode::Mul, scaled->type, {scaled, v});
    }
    terms.push_back({scaled, report, lobe.weight.result->loc});
  }
  if (terms.empty()) {
    bool phong = std::any_of(plan.lobes.begin(), plan.lobes.end(),
                             [](const SamplingLobe &l) { return l.kind == LobeKind::Phong; });
    return failure("--energy-compensation: no GGX, Beckmann or Blinn-Phong lobe recognised in '" + f.name + "' (" +
                   (phong ? "its Phong lobe is not a microfacet lobe, and is not compensated; " : "") +
                   "--remarks=sampling says what each summand is)");
  }
  IRBuilder b(f);
  for (const Term &t : terms) {
    Instruction *v = t.value;
    if (f.result->type == Type::Vec3 && v->type == Type::Float)
      v = b.splat(v);
    Instruction *r = f.result;
    if (r->type == Type::Float && v->type == Type::Vec3)
      r = b.splat(r);
    b.setLocation(f.resultLoc);
    f.result = b.create(Opcode::Add, r->type, {r, v});
    if (remarks)
      remarks->push_back(
          {"energy-compensation", t.loc,
           fmt::format("multiple scattering restored (Kulla-Conty): E(mu{}) tabulated at {} x {} entries of {} "
                       "directions each, fitted by a degree ({}, {}) polynomial within {:.2g}",
                       t.report.drivenBy.empty() ? "" : ", " + t.report.drivenBy, t.report.muSamples,
                       t.report.parameterSamples, t.report.directionsPerEntry, kMuDegree,
                       t.report.drivenBy.empty() ? 0 : kParameterDegree, t.report.maxFitError)});
    if (reports)
      reports->push_back(t.report);
  }
  return {};
}

} // namespace brdf
