#include "brdf/NumericCheck.h"
#include "brdf/GpuPrecision.h"
#include "brdf/Albedo.h"
#include "brdf/ExpressionPrinter.h"
#include "brdf/NumberFormat.h"
#include "brdf/ReducedPrecision.h"
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <map>

namespace brdf {

namespace {

constexpr double kHuge = 1e8;          // "absurdly large" for a reflectance
constexpr double kPeakFloor = kPeakFloorFraction;

template <class V> bool finite3(const V &v) {
  return std::isfinite(double(v[0])) && std::isfinite(double(v[1])) && std::isfinite(double(v[2]));
}

std::string inputText(const DirectionPair &p, const std::string &config) {
  return "I " + describeDirection(p.wi) + ", O " + describeDirection(p.wo) + ", " + config;
}

// The cause of a non-finite value at an instruction whose operands are finite.
template <class Real>
std::string causeAt(const Function &f, const Instruction &inst, const Vec3<Real> *operand, const Vec3<Real> &value,
                    std::string &detail) {
  auto desc = [&](unsigned k) { return "`" + describeExpression(f, inst.operands[k]) + "`"; };
  auto num = [](Real x) { return formatShortest(double(x)); };
  unsigned lane = 0;
  for (unsigned k = 0; k < 3; ++k)
    if (!std::isfinite(double(value[k]))) {
      lane = k;
      break;
    }
  Real a = inst.numOperands > 0 ? operand[0][lane] : 0, b = inst.numOperands > 1 ? operand[1][lane] : 0;
  switch (inst.op) {
  case Opcode::Input:
    return "H = normalize(I + O) is undefined when I = -O";
  case Opcode::Div:
    if (b == 0)
      return "division by zero when " + desc(1) + " = 0";
    detail = desc(0) + " = " + num(a) + ", " + desc(1) + " = " + num(b);
    return "division overflows: " + desc(0) + " / " + desc(1);
  case Opcode::Sqrt:
  case Opcode::InverseSqrt:
  case Opcode::Log:
  case Opcode::Log2:
    detail = desc(0) + " = " + num(a);
    return std::string(opcodeName(inst.op)) + " of " + desc(0) + (a < 0 ? ", negative" : a == 0 ? ", zero" : ", overflow");
  case Opcode::Pow:
    detail = desc(0) + " = " + num(a) + ", " + desc(1) + " = " + num(b);
    if (a < 0)
      return "pow of a negative base " + desc(0) + " to a fractional power";
    if (a == 0)
      return "pow(0, negative): " + desc(0) + " = 0";
    return "pow overflows: " + desc(0) + "^" + desc(1);
  case Opcode::Acos:
  case Opcode::Asin:
    detail = desc(0) + " = " + num(a);
    return std::string(opcodeName(inst.op)) + " of " + desc(0) + " outside [-1, 1]";
  case Opcode::Normalize:
    return "normalize of a zero vector " + desc(0);
  case Opcode::Exp:
  case Opcode::Exp2:
    detail = desc(0) + " = " + num(a);
    return std::string(opcodeName(inst.op)) + " overflows: " + desc(0);
  default:
    return std::string(opcodeName(inst.op)) + " overflows: `" + describeExpression(f, &inst) + "`";
  }
}

// Follows a non-finite result back to the instruction where it began.
template <class Real, class Values, class OperandIndex>
size_t originOf(const Function &f, const Values &values, OperandIndex operandIndex, size_t result, unsigned lane) {
  size_t at = result;
  while (true) {
    const Instruction &inst = *f.body[at];
    if (inst.op == Opcode::Select) {
      size_t chosen = operandIndex(at, values[operandIndex(at, 0)][0] != 0 ? 1 : 2);
      if (finite3(values[chosen]))
        return at;
      at = chosen;
      continue;
    }
    bool perLane = inst.type == Type::Vec3 && opcodeKind(inst.op) == OpcodeKind::Elementwise;
    size_t next = at;
    for (unsigned k = 0; k < inst.numOperands && next == at; ++k) {
      const auto &v = values[operandIndex(at, k)];
      if (perLane ? !std::isfinite(double(v[lane])) : !finite3(v))
        next = operandIndex(at, k);
    }
    if (next == at)
      return at;
    at = next;
  }
}

class OriginTable {
public:
  void add(unsigned line, const std::string &cause, const std::string &example) {
    auto [it, fresh] = index_.try_emplace({line, cause}, origins_.size());
    if (fresh)
      origins_.push_back({line, cause, 0, example});
    ++origins_[it->second].count;
  }
  std::vector<ProblemOrigin> sorted() const {
    std::vector<ProblemOrigin> out = origins_;
    std::stable_sort(out.begin(), out.end(), [](auto &a, auto &b) { return a.line < b.line; });
    return out;
  }

private:
  std::map<std::pair<unsigned, std::string>, size_t> index_;
  std::vector<ProblemOrigin> origins_;
};

template <class Real, class Interp>
void recordOrigin(const Function &f, Interp &interp, size_t resultIndex, const Vec3<Real> &value, OriginTable &table,
                  const std::string &example) {
  unsigned lane = 0;
  while (lane < 2 && std::isfinite(double(value[lane])))
    ++lane;
  const auto &values = interp.values();
  auto operandIndex = [&](size_t i, unsigned k) -> size_t { return interp.operandIndex(i, k); };
  size_t origin = originOf<Real>(f, values, operandIndex, resultIndex, lane);
  const Instruction &inst = *f.body[origin];
  Vec3<Real> operands[3];
  for (unsigned k = 0; k < inst.numOperands; ++k)
    operands[k] = values[operandIndex(origin, k)];
  std::string detail;
  std::string cause = causeAt<Real>(f, inst, operands, values[origin], detail);
  table.add(inst.loc.line, cause, example + (detail.empty() ? "" : ": " + detail));
}

size_t resultIndexOf(const Function &f) {
  for (size_t i = 0; i < f.body.size(); ++i)
    if (f.body[i] == f.result)
      return i;
  return 0;
}

double ulpDistance(double value, double reference) {
  // Saturated, so a value beyond float's range is a finite count from the
  // largest float rather than inf / inf.
  auto saturated = [](double x) { return float(std::clamp(x, -double(FLT_MAX), double(FLT_MAX))); };
  float a = saturated(value), b = saturated(reference);
  if (a == b)
    return 0;
  double ulp = std::fabs(double(std::nextafter(b, a)) - double(b));
  return std::fabs(double(a) - double(b)) / ulp;
}

class ErrorAccumulator {
public:
  void add(double value, double reference, double floor, const std::string &where) {
    if (!std::isfinite(reference))
      return;
    if (!std::isfinite(value)) {
      ++stats_.nonFinite;
      return;
    }
    double rel = relativeErrorWithFloor(value, reference, floor);
    double ulps = ulpDistance(value, reference);
    ++stats_.compared;
    sumRel_ += rel;
    sumUlps_ += ulps;
    if (rel > stats_.maxRelative || stats_.worst.empty()) {
      if (rel > stats_.maxRelative || stats_.worst.empty())
        stats_.worst = where + ": " + formatShortest(value) + " against " + formatShortest(reference);
      stats_.maxRelative = std::max(stats_.maxRelative, rel);
    }
    stats_.maxUlps = std::max(stats_.maxUlps, ulps);
  }
  ErrorStats result() const {
    ErrorStats s = stats_;
    if (s.compared) {
      s.meanRelative = sumRel_ / double(s.compared);
      s.meanUlps = sumUlps_ / double(s.compared);
    }
    return s;
  }

private:
  ErrorStats stats_;
  double sumRel_ = 0, sumUlps_ = 0;
};

Vec3<float> toFloat(const Vec3d &v) { return {float(v[0]), float(v[1]), float(v[2])}; }
Vec3<long double> toLong(const Vec3d &v) { return {v[0], v[1], v[2]}; }

// f itself: an @cosine program's value divided by its cos(theta_i).
double reflectance(const Function &f, double value, const Vec3d &wi) {
  return f.cosineIncluded ? value / wi[2] : value;
}

PhysicsReport physics(const Function &f, const StressSet &set, const std::vector<Vec3d> &params,
                      const CheckOptions &options) {
  PhysicsReport r;
  Interpreter<double> interp(f);
  for (const DirectionPair &p : set.pairs) {
    if (!isAboveHorizon(p.wi, p.wo))
      continue;
    ++r.pointsAboveHorizon;
    Vec3d forward = interp.evaluate(p.wi, p.wo, params);
    if (forward[0] < 0 || forward[1] < 0 || forward[2] < 0)
      ++r.negative;
    if (f.cosineIncluded && (p.wi[2] <= 1e-6 || p.wo[2] <= 1e-6))
      continue;
    Vec3d backward = interp.evaluate(p.wo, p.wi, params);
    for (int k = 0; k < 3; ++k) {
      double a = reflectance(f, forward[k], p.wi), b = reflectance(f, backward[k], p.wo);
      if (!std::isfinite(a) || !std::isfinite(b))
        continue;
      double d = std::fabs(a - b), scale = std::max(std::fabs(a), std::fabs(b));
      if (d > r.reciprocityMax) {
        r.reciprocityMax = d;
        r.reciprocityWorst = "I " + describeDirection(p.wi) + ", O " + describeDirection(p.wo) + ": " +
                             formatShortest(a) + " against " + formatShortest(b);
      }
      if (scale > 0)
        r.reciprocityRelative = std::max(r.reciprocityRelative, d / scale);
    }
  }
  // Directional albedo (brdf/Albedo.h), on a grid of about --samples cells.
  unsigned side = std::max(1u, unsigned(std::lround(std::sqrt(double(options.albedoSamples)))));
  for (size_t a = 0; a < options.albedoAnglesDegrees.size(); ++a) {
    AlbedoEstimate est = directionalAlbedo(f, interp, params, options.albedoAnglesDegrees[a], side);
    if (est.defined())
      for (int k = 0; k < 3; ++k) {
        r.maxAlbedo = r.albedoDefined ? std::max(r.maxAlbedo, est.albedo[k]) : est.albedo[k];
        r.albedoDefined = true;
        if (est.albedo[k] > 1 + 3 * est.sigma[k])
          r.energyGain = true;
      }
    r.albedo.push_back(est);
    if (options.progress)
      options.progress(double(a + 1) / double(options.albedoAnglesDegrees.size()), "albedo");
  }
  return r;
}

HalfReport halfPrecision(const Function &f, const StressSet &set, const std::vector<Vec3d> &refs,
                         const std::vector<double> &peaks, const std::vector<Vec3d> &params) {
  HalfReport r;
  HalfInterpreter half(f);
  Interpreter<double> exact(f);
  OriginTable breaks;
  ErrorAccumulator error;
  size_t resultIndex = resultIndexOf(f);
  std::vector<size_t> operandIndex(3 * f.body.size());
  for (size_t i = 0; i < f.body.size(); ++i)
    for (unsigned k = 0; k < f.body[i]->numOperands; ++k)
      operandIndex[3 * i + k] = exact.operandIndex(i, k);
  std::vector<bool> cancelled(f.body.size(), false);
  for (size_t c = 0; c < set.configurations.size(); ++c) {
    const ParameterConfiguration &config = set.configurations[c];
    for (size_t p = 0; p < set.pairs.size(); ++p) {
      const DirectionPair &pair = set.pairs[p];
      Vec3<float> v = half.evaluate(pair.wi, pair.wo, config.values);
      ++r.evaluations;
      const Vec3d &ref = refs[c * set.pairs.size() + p];
      if (!finite3(v)) {
        if (finite3(ref)) {
          ++r.nonFinite;
          recordOrigin<float>(f, half, resultIndex, v, breaks, inputText(pair, config.label));
        }
        continue;
      }
      if (!isNonDegenerate(pair.wi, pair.wo) || !finite3(ref))
        continue;
      for (int k = 0; k < 3; ++k)
        error.add(v[k], ref[k], kPeakFloor * peaks[c], inputText(pair, config.label));
      // Cancellation: an add or sub that loses its precision while its
      // operands keep theirs (1 - N.H^2 near N.H = 1).
      exact.evaluate(pair.wi, pair.wo, config.values);
      const auto &hv = half.values();
      const auto &dv = exact.values();
      for (size_t i = 0; i < f.body.size(); ++i) {
        const Instruction &inst = *f.body[i];
        if ((inst.op != Opcode::Sub && inst.op != Opcode::Add) || cancelled[i])
          continue;
        double scale = std::max(std::fabs(dv[operandIndex[3 * i]][0]), std::fabs(dv[operandIndex[3 * i + 1]][0]));
        double floor = std::max(1e-3 * scale, 1e-4);
        if (relativeErrorWithFloor(hv[i][0], dv[i][0], floor) < 0.05)
          continue;
        bool operandsGood = true;
        for (unsigned k = 0; k < 2; ++k) {
          size_t o = operandIndex[3 * i + k];
          operandsGood &= relativeErrorWithFloor(hv[o][0], dv[o][0], 1e-4) < 0.01;
        }
        if (operandsGood) {
          cancelled[i] = true;
          breaks.add(inst.loc.line, "cancellation in `" + describeExpression(f, &inst) + "`",
                     inputText(pair, config.label) + ": fp16 " + formatShortest(hv[i][0]) + ", exact " +
                         formatShortest(dv[i][0]));
        }
      }
    }
  }
  r.error = error.result();
  r.breaks = breaks.sorted();
  // Parameter floors: the smallest value (others at their defaults) at
  // which fp16 stays finite at every non-degenerate stress point.
  auto finiteAt = [&](size_t index, double value) {
    std::vector<Vec3d> values = params;
    values[index] = {value, value, value};
    for (const DirectionPair &pair : set.pairs)
      if (isNonDegenerate(pair.wi, pair.wo) && !finite3(half.evaluate(pair.wi, pair.wo, values)) &&
          finite3(exact.evaluate(pair.wi, pair.wo, values)))
        return false;
    return true;
  };
  for (size_t i = 0; i < f.params.size(); ++i) {
    const Parameter &p = f.params[i];
    if (p.kind != ParamKind::Float || !p.range || finiteAt(i, p.range->first) || !finiteAt(i, params[i][0]))
      continue;
    double lo = p.range->first, hi = params[i][0];
    for (int step = 0; step < 30; ++step) {
      double mid = lo > 0 ? std::sqrt(lo * hi) : (lo + hi) / 2;
      (finiteAt(i, mid) ? hi : lo) = mid;
    }
    r.parameterFloors.push_back("fp16 overflows for " + p.name + " < " + formatShortest(std::ceil(hi * 1e4) / 1e4) +
                                " (its range starts at " + formatShortest(p.range->first) + "): floor it there");
  }
  return r;
}

} // namespace

// The compiled program against the source, both at the source's
// configurations mapped by parameter name. The floor is 1e-6 of the larger
// of the configuration's peak and the checked configuration's (the first):
// a configuration whose BRDF is 0 (f0 = 0 under the exact Fresnel) has only
// rounding residue to compare, 9e-26 against 8e-33, which is no difference.
ErrorStats compareWithSource(const Function &f, const Function &source, const StressSet &set) {
  Interpreter<double> compiled(f);
  Interpreter<long double> exact(source);
  ErrorAccumulator acc;
  size_t pairs = set.pairs.size();
  std::vector<Vec3<long double>> refs(set.size());
  std::vector<double> peaks(set.configurations.size(), 0);
  for (size_t c = 0; c < set.configurations.size(); ++c) {
    std::vector<Vec3d> sourceValues = defaultParamValues(source);
    for (size_t i = 0; i < f.params.size(); ++i) {
      int j = source.findParam(f.params[i].name);
      if (j >= 0)
        sourceValues[size_t(j)] = set.configurations[c].values[i];
    }
    for (size_t p = 0; p < pairs; ++p) {
      const DirectionPair &pair = set.pairs[p];
      if (!isNonDegenerate(pair.wi, pair.wo))
        continue;
      refs[c * pairs + p] = exact.evaluate(toLong(pair.wi), toLong(pair.wo), sourceValues);
      for (long double x : refs[c * pairs + p])
        if (std::isfinite(double(x)))
          peaks[c] = std::max(peaks[c], std::fabs(double(x)));
    }
  }
  for (size_t c = 0; c < set.configurations.size(); ++c) {
    const ParameterConfiguration &config = set.configurations[c];
    double floor = kPeakFloor * std::max(peaks[c], peaks[0]);
    for (size_t p = 0; p < pairs; ++p) {
      const DirectionPair &pair = set.pairs[p];
      if (!isNonDegenerate(pair.wi, pair.wo))
        continue;
      Vec3d v = compiled.evaluate(pair.wi, pair.wo, config.values);
      for (int k = 0; k < 3; ++k)
        acc.add(v[k], double(refs[c * pairs + p][k]), floor, inputText(pair, config.label));
    }
  }
  return acc.result();
}

double relativeErrorWithFloor(double value, double reference, double floor) {
  if (value == reference)
    return 0; // also where both are 0 and so is the floor (a configuration whose peak is 0)
  return std::fabs(value - reference) / std::max(std::fabs(reference), floor);
}

CheckReport runNumericCheck(const Function &f, const std::vector<Vec3d> &params, const CheckOptions &options,
                            const Function *source) {
  CheckReport report;
  StressSet set = buildStressSet(f, params);
  report.stress.pairs = set.pairs.size();
  report.stress.configurations = set.configurations.size();
  Interpreter<float> single(f);
  Interpreter<double> dbl(f);
  Interpreter<long double> ext(f);
  OriginTable origins;
  size_t resultIndex = resultIndexOf(f);
  std::vector<Vec3d> doubles(set.size());
  std::vector<Vec3<float>> floats(set.size());
  std::vector<Vec3<long double>> longs(set.size());
  std::vector<double> peaks(set.configurations.size(), 0);
  for (size_t c = 0; c < set.configurations.size(); ++c) {
    const ParameterConfiguration &config = set.configurations[c];
    for (size_t p = 0; p < set.pairs.size(); ++p) {
      const DirectionPair &pair = set.pairs[p];
      size_t n = c * set.pairs.size() + p;
      Vec3d v = dbl.evaluate(pair.wi, pair.wo, config.values);
      doubles[n] = v;
      ++report.stress.evaluations;
      bool nan = false, pinf = false, ninf = false, neg = false, huge = false;
      for (double x : v) {
        nan |= std::isnan(x);
        pinf |= x == INFINITY;
        ninf |= x == -INFINITY;
        neg |= x < 0;
        huge |= std::isfinite(x) && std::fabs(x) > kHuge;
      }
      report.stress.nan += nan;
      report.stress.positiveInf += pinf;
      report.stress.negativeInf += ninf;
      report.stress.negative += neg;
      report.stress.huge += huge;
      if (!finite3(v))
        recordOrigin<double>(f, dbl, resultIndex, v, origins, inputText(pair, config.label));
      floats[n] = single.evaluate(toFloat(pair.wi), toFloat(pair.wo), config.values);
      longs[n] = ext.evaluate(toLong(pair.wi), toLong(pair.wo), config.values);
      // The peak is taken where the BRDF is defined, so a degenerate
      // point's huge value does not raise the floor for the rest.
      if (isNonDegenerate(pair.wi, pair.wo))
        for (long double x : longs[n])
          if (std::isfinite(double(x)))
            peaks[c] = std::max(peaks[c], std::fabs(double(x)));
    }
    if (options.progress)
      options.progress(double(c + 1) / double(set.configurations.size()), "stress set");
  }
  report.stress.origins = origins.sorted();
  ErrorAccumulator fd, fl, dl, fdDefined;
  for (size_t c = 0; c < set.configurations.size(); ++c)
    for (size_t p = 0; p < set.pairs.size(); ++p) {
      size_t n = c * set.pairs.size() + p;
      std::string where = inputText(set.pairs[p], set.configurations[c].label);
      double floor = kPeakFloor * peaks[c];
      for (int k = 0; k < 3; ++k) {
        if (!std::isfinite(doubles[n][k]) && !std::isfinite(double(longs[n][k])))
          continue;
        fd.add(floats[n][k], doubles[n][k], floor, where);
        if (isNonDegenerate(set.pairs[p].wi, set.pairs[p].wo))
          fdDefined.add(floats[n][k], doubles[n][k], floor, where);
        fl.add(floats[n][k], double(longs[n][k]), floor, where);
        dl.add(doubles[n][k], double(longs[n][k]), floor, where);
      }
    }
  report.floatVsDouble = fd.result();
  report.floatVsDoubleNonDegenerate = fdDefined.result();
  report.floatVsLongDouble = fl.result();
  report.doubleVsLongDouble = dl.result();
  if (source) {
    report.againstSource = compareWithSource(f, *source, set);
    report.comparedWithSource = true;
    report.againstSourceBound = options.sourceBound;
  }
  report.physics = physics(f, set, params, options);
  if (options.halfPrecision)
    report.half = halfPrecision(f, set, doubles, peaks, params);
  if (options.gpuPrecision) {
    GpuErrorSimulator gpu(f);
    ErrorAccumulator acc;
    for (size_t c = 0; c < set.configurations.size(); ++c)
      for (size_t p = 0; p < set.pairs.size(); ++p) {
        const DirectionPair &pair = set.pairs[p];
        if (!isNonDegenerate(pair.wi, pair.wo))
          continue;
        size_t n = c * set.pairs.size() + p;
        double floor = kPeakFloor * peaks[c];
        for (int k = 0; k < 3; ++k) {
          if (!std::isfinite(doubles[n][k]))
            continue;
          double worst = doubles[n][k], worstError = -1;
          for (uint32_t t = 0; t < options.gpuTrials; ++t) {
            double v = gpu.evaluate(pair.wi, pair.wo, set.configurations[c].values, t)[k];
            double e = std::isfinite(v) ? relativeErrorWithFloor(v, doubles[n][k], floor) : INFINITY;
            if (e > worstError)
              worst = v, worstError = e;
          }
          acc.add(worst, doubles[n][k], floor, inputText(pair, set.configurations[c].label));
        }
      }
    report.gpu = acc.result();
    report.gpuChecked = true;
    report.gpuCoarseBuiltins = usesCoarseGpuBuiltins(f);
  }
  return report;
}

} // namespace brdf
