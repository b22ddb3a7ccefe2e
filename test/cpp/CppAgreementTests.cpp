// Cross-target agreement for the C++ target: every example's generated
// header, compiled into this binary at -O0 and -O2, against the reference
// interpreter over random directions and random parameters in range.
//   eval<double>          the double interpreter, 1e-12 relative
//   eval<float>, batch    the interpreter run in float on the same IR,
//                         1e-5 relative where the value exceeds 1e-4
// The float results against the double reference are measured and printed
// (docs/targets/cpp.md): over whole parameter ranges they are bounded by
// the formula's conditioning (pow(x, 1000) multiplies float's 6e-8 by
// 1000), not by the target; at the default parameters they are asserted
// to 1e-5.
#include "CppModel.h"
#include "brdf/Frontend.h"
#include "brdf/Interpreter.h"
#include "brdf/PassManager.h"
#include "brdf/StressSet.h"
#include "brdf/Sampler.h"
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

using namespace brdf;

namespace {

std::unique_ptr<Function> reference(const std::string &path, std::unique_ptr<SourceBuffer> &buffer,
                                    unsigned level = 0) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  buffer = std::make_unique<SourceBuffer>(path, text.str());
  DiagnosticEngine diags(buffer.get());
  auto f = compileSource(*buffer, diags, FrontendOptions{.defaultName = "x"});
  INFO(diags.str());
  REQUIRE(f);
  PassManager pm;
  if (level == 3) { // this test's "-O3 --max-rel-error=1e-3" (test/CMakeLists.txt)
    PassOptions options;
    options.maxRelativeError = 1e-3;
    pm.setPassOptions(options);
  }
  pm.addOptimizationLevel(level);
  REQUIRE(pm.run(*f).empty());
  return f;
}

// Parameter values drawn as floats (so the header and the interpreter see
// the same numbers), inside the declared ranges.
test::ParamValues randomParams(const Function &f, std::mt19937_64 &rng, std::vector<Vec3d> &asDouble) {
  std::uniform_real_distribution<double> unit(0, 1);
  test::ParamValues values;
  asDouble.clear();
  for (const Parameter &p : f.params) {
    std::array<float, 3> v{};
    for (int k = 0; k < 3; ++k) {
      double x;
      if (p.kind == ParamKind::Bool)
        x = unit(rng) < 0.5 ? 0 : 1;
      else if (p.range)
        x = p.range->first + (p.range->second - p.range->first) * unit(rng);
      else if (p.kind == ParamKind::Color)
        x = unit(rng);
      else
        x = p.defaultValue[0] == 0 ? unit(rng) : p.defaultValue[0] * (0.5 + unit(rng));
      v[size_t(k)] = float(x);
    }
    if (p.kind != ParamKind::Color)
      v[1] = v[2] = v[0];
    values.push_back({p.name, v});
    asDouble.push_back({double(v[0]), double(v[1]), double(v[2])});
  }
  return values;
}

// Not inlined: GCC 12.2 at -O3 (a Release build) otherwise forwards the
// double r * cos(phi) past its rounding to float into the caller's
// `double(wi[0])`, so the double reference was evaluated at a direction
// the float code never saw (1e-8 apart; kelemen's 1 / (I.H)^2 near grazing
// made that 1.7e-5 of the value). docs/testing.md has the reproducer.
[[gnu::noinline]] Vec3<float> randomDirection(std::mt19937_64 &rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  double z = unit(rng), phi = 2 * M_PI * unit(rng), r = std::sqrt(std::max(0.0, 1 - z * z));
  return {float(r * std::cos(phi)), float(r * std::sin(phi)), float(z)};
}

bool close(double a, double b, double tolerance) {
  if (!std::isfinite(b))
    return !std::isfinite(a);
  return std::fabs(a - b) <= tolerance * std::max(std::fabs(b), 1e-300);
}

} // namespace

TEST_CASE("cpp: every generated header agrees with the interpreter", "[cpp][agreement]") {
  REQUIRE(!test::cppModels().empty());
  for (const test::CppModel &model : test::cppModels()) {
    std::unique_ptr<SourceBuffer> buffer, sameBuffer;
    auto f = reference(model.source, buffer);
    auto same = reference(model.source, sameBuffer, model.level); // the IR the header was printed from
    Interpreter<double> interpreter(*f), sameInterpreter(*same);
    Interpreter<float> floatInterpreter(*same);
    std::mt19937_64 rng(1234 + model.level);
    const unsigned samples = 4000;
    double worstDouble = 0, worstFloat = 0, worstFloatVsDouble = 0;
    unsigned badDouble = 0, badFloat = 0, badBatch = 0;
    std::vector<Vec3d> params, sameParams;
    for (unsigned s = 0; s < samples; ++s) {
      test::ParamValues values = randomParams(*f, rng, params);
      sameParams.clear();
      for (const Parameter &p : same->params)
        sameParams.push_back(params.at(size_t(f->findParam(p.name))));
      Vec3<float> wi = randomDirection(rng), wo = randomDirection(rng);
      double wid[3] = {wi[0], wi[1], wi[2]}, wod[3] = {wo[0], wo[1], wo[2]};
      // The source in double; with approximations (level 3) eval<double>
      // is held to the interpreter on the same approximated IR instead.
      Vec3d expected = model.level == 3
                           ? sameInterpreter.evaluate({wid[0], wid[1], wid[2]}, {wod[0], wod[1], wod[2]}, sameParams)
                           : interpreter.evaluate({wid[0], wid[1], wid[2]}, {wod[0], wod[1], wod[2]}, params);
      Vec3<float> expectedFloat = floatInterpreter.evaluate(wi, wo, sameParams);
      double d[3];
      float fl[3], batch[3];
      model.evalDouble(values, wid, wod, d);
      model.evalFloat(values, wi.data(), wo.data(), fl);
      model.evalBatch(values, 1, wi.data(), wo.data(), batch);
      for (int k = 0; k < 3; ++k) {
        double e = expected[size_t(k)], ef = expectedFloat[size_t(k)];
        badDouble += !close(d[k], e, 1e-12);
        if (std::isfinite(e) && std::fabs(e) > 0)
          worstDouble = std::max(worstDouble, std::fabs(d[k] - e) / std::fabs(e));
        if (std::isfinite(ef) && std::fabs(ef) > 1e-4) {
          double rf = std::fabs(fl[k] - ef) / std::fabs(ef), rb = std::fabs(batch[k] - ef) / std::fabs(ef);
          worstFloat = std::max({worstFloat, rf, rb});
          badFloat += !(rf <= 1e-5);
          badBatch += !(rb <= 1e-5);
        }
        if (std::isfinite(e) && std::fabs(e) > 1e-4)
          worstFloatVsDouble = std::max(worstFloatVsDouble, std::fabs(fl[k] - e) / std::fabs(e));
      }
    }
    INFO(model.source << " -O" << model.level);
    CHECK(badDouble == 0);
    CHECK(badFloat == 0);
    CHECK(badBatch == 0);
    WARN(model.source << " -O" << model.level << ": eval<double> vs interpreter " << worstDouble
                      << "; eval<float> vs float interpreter " << worstFloat << "; eval<float> vs double reference "
                      << worstFloatVsDouble << " (random parameters)");
  }
}

TEST_CASE("cpp: at the default parameters eval<float> is within 1e-5 of the double reference",
          "[cpp][agreement]") {
  for (const test::CppModel &model : test::cppModels()) {
    std::unique_ptr<SourceBuffer> buffer;
    auto f = reference(model.source, buffer);
    Interpreter<double> interpreter(*f);
    std::vector<Vec3d> params;
    test::ParamValues values;
    for (const Parameter &p : f->params) {
      std::array<float, 3> v = {float(p.defaultValue[0]), float(p.defaultValue[1]), float(p.defaultValue[2])};
      values.push_back({p.name, v});
      params.push_back({double(v[0]), double(v[1]), double(v[2])});
    }
    std::mt19937_64 rng(5678 + model.level);
    double worst = 0;
    std::string where;
    for (unsigned s = 0; s < 4000; ++s) {
      Vec3<float> wi = randomDirection(rng), wo = randomDirection(rng);
      Vec3d e = interpreter.evaluate({wi[0], wi[1], wi[2]}, {wo[0], wo[1], wo[2]}, params);
      float fl[3];
      model.evalFloat(values, wi.data(), wo.data(), fl);
      for (int k = 0; k < 3; ++k)
        if (std::isfinite(e[size_t(k)]) && std::fabs(e[size_t(k)]) > 1e-4) {
          double r = std::fabs(fl[k] - e[size_t(k)]) / std::fabs(e[size_t(k)]);
          if (r > worst) {
            worst = r;
            char text[200];
            std::snprintf(text, sizeof text, "I = %a %a %a, O = %a %a %a: float %.9g, double %.17g", wi[0], wi[1],
                          wi[2], wo[0], wo[1], wo[2], fl[k], e[size_t(k)]);
            where = text;
          }
        }
    }
    INFO(model.source << " -O" << model.level << ": worst " << worst << " at " << where);
    // Ashikhmin-Shirley raises N.H to n = 100 at its defaults, which
    // multiplies float's rounding of N.H by 100: no float program of it
    // meets 1e-5 (measured 8.2e-5; docs/targets/cpp.md). It is held to the
    // float-interpreter agreement above and to this looser regression bound.
    bool illConditioned = model.source.find("ashikhmin-shirley") != std::string::npos;
    // Level 3 spends up to 1e-3 on the approx pass's polynomials.
    CHECK(worst <= (model.level == 3 ? 1e-3 : illConditioned ? 1e-4 : 1e-5));
    WARN(model.source << " -O" << model.level << ": eval<float> vs double reference at the defaults " << worst);
  }
}

// Params hold doubles (language.md v1.2's contract item 6): eval<double>
// at parameter values no float holds (the defaults, 0.3 and the like, and
// random doubles in range) reproduces brdf-eval to 1e-12, as
// docs/targets/cpp.md promises. With float members it was 2.5e-7 off.
TEST_CASE("cpp: eval<double> with double parameters agrees with the interpreter to 1e-12", "[cpp][agreement]") {
  REQUIRE(!test::cppModels().empty());
  for (const test::CppModel &model : test::cppModels()) {
    std::unique_ptr<SourceBuffer> buffer, sameBuffer;
    auto f = reference(model.source, buffer);
    auto same = reference(model.source, sameBuffer, model.level);
    const Function &ir = model.level == 3 ? *same : *f; // level 3's approximations: the same IR
    Interpreter<double> interpreter(ir);
    std::mt19937_64 rng(9012 + model.level);
    std::uniform_real_distribution<double> unit(0, 1);
    unsigned bad = 0, compared = 0;
    double worst = 0;
    for (unsigned s = 0; s < 2000; ++s) {
      std::vector<Vec3d> params;
      test::DoubleParamValues values;
      for (const Parameter &p : ir.params) {
        std::array<double, 3> v = p.defaultValue;
        if (s > 0 && p.kind != ParamKind::Bool)
          for (double &x : v)
            x = p.range ? p.range->first + (p.range->second - p.range->first) * unit(rng)
                        : p.defaultValue[0] * (0.5 + unit(rng));
        if (p.kind != ParamKind::Color)
          v[1] = v[2] = v[0];
        values.push_back({p.name, v});
        params.push_back({v[0], v[1], v[2]});
      }
      Vec3<float> wi = randomDirection(rng), wo = randomDirection(rng);
      double wid[3] = {wi[0], wi[1], wi[2]}, wod[3] = {wo[0], wo[1], wo[2]}, d[3];
      Vec3d expected = interpreter.evaluate({wid[0], wid[1], wid[2]}, {wod[0], wod[1], wod[2]}, params);
      model.evalDoubleParams(values, wid, wod, d);
      for (int k = 0; k < 3; ++k) {
        double e = expected[size_t(k)];
        bad += !close(d[k], e, 1e-12);
        ++compared;
        if (std::isfinite(e) && e != 0)
          worst = std::max(worst, std::fabs(d[k] - e) / std::fabs(e));
      }
    }
    INFO(model.source << " -O" << model.level << ": worst relative difference " << worst);
    CHECK(compared > 0);
    CHECK(bad == 0);
  }
}

// eval_batch runs the same body as eval<float> on vector lanes; sqrt,
// division and the arithmetic are IEEE in both, so a program without
// transcendental functions agrees bit for bit. pow, exp, sin and the rest
// are the header's own in eval_batch (within 0.5 ulp) and libm's in
// eval<float> (glibc: within 1 ulp): there the two are held to the bound
// that eval<float> meets against the float interpreter, 1e-5 relative.
// 61 pairs: a short last block exercises the padded tail.
TEST_CASE("cpp: eval_batch and eval_batch_soa agree with eval<float>", "[cpp]") {
  for (const test::CppModel &model : test::cppModels()) {
    std::unique_ptr<SourceBuffer> buffer;
    auto f = reference(model.source, buffer, model.level);
    bool transcendental = false;
    for (const auto &inst : f->body)
      switch (inst->op) {
      case Opcode::Pow: case Opcode::Exp: case Opcode::Exp2: case Opcode::Log: case Opcode::Log2: case Opcode::Sin:
      case Opcode::Cos: case Opcode::Tan: case Opcode::Asin: case Opcode::Acos: case Opcode::Atan:
      case Opcode::Atan2: case Opcode::Fresnel:
        transcendental = true;
        break;
      default:
        break;
      }
    std::mt19937_64 rng(99 + model.level);
    const std::size_t n = 61;
    std::vector<Vec3d> ignored;
    test::ParamValues values = randomParams(*f, rng, ignored);
    std::vector<float> wi, wo, soa[2][3], soaOut[3];
    for (std::size_t i = 0; i < n; ++i) {
      auto a = randomDirection(rng), b = randomDirection(rng);
      wi.insert(wi.end(), a.begin(), a.end());
      wo.insert(wo.end(), b.begin(), b.end());
      for (int c = 0; c < 3; ++c) {
        soa[0][c].push_back(a[size_t(c)]);
        soa[1][c].push_back(b[size_t(c)]);
      }
    }
    std::vector<float> batch(wi.size());
    model.evalBatch(values, n, wi.data(), wo.data(), batch.data());
    for (auto &channel : soaOut)
      channel.assign(n, 0.0f);
    const float *soaIn[2][3] = {{soa[0][0].data(), soa[0][1].data(), soa[0][2].data()},
                                {soa[1][0].data(), soa[1][1].data(), soa[1][2].data()}};
    float *soaResult[3] = {soaOut[0].data(), soaOut[1].data(), soaOut[2].data()};
    model.evalBatchSoa(values, n, soaIn[0], soaIn[1], soaResult);
    unsigned differentBits = 0, beyondBound = 0, soaDifferent = 0;
    double worst = 0;
    for (std::size_t i = 0; i < n; ++i) {
      float single[3];
      model.evalFloat(values, &wi[3 * i], &wo[3 * i], single);
      for (int k = 0; k < 3; ++k) {
        float b = batch[3 * i + size_t(k)], e = single[k];
        bool same = b == e || (std::isnan(b) && std::isnan(e));
        differentBits += !same;
        soaDifferent += !(soaOut[size_t(k)][i] == b || (std::isnan(b) && std::isnan(soaOut[size_t(k)][i])));
        if (!same && std::isfinite(e) && std::fabs(e) > 1e-4) {
          double r = std::fabs(double(b) - e) / std::fabs(e);
          worst = std::max(worst, r);
          beyondBound += !(r <= 1e-5);
        } else if (!same && !(std::fabs(e) <= 1e-4)) {
          ++beyondBound; // a non-finite value on one side only
        }
      }
    }
    INFO(model.source << " -O" << model.level << ": " << differentBits << " of " << 3 * n
                      << " values differ from eval<float>, worst " << worst);
    CHECK(soaDifferent == 0);
    CHECK(beyondBound == 0);
    if (!transcendental)
      CHECK(differentBits == 0);
    WARN(model.source << " -O" << model.level << ": eval_batch vs eval<float>: " << differentBits << "/" << 3 * n
                      << " differ, worst relative " << worst << (transcendental ? "" : " (bit-for-bit asserted)"));
  }
}

TEST_CASE("cpp: at -O2 (and with approx) every header is finite on the whole stress set, in float and double", "[cpp][stress]") {
  for (const test::CppModel &model : test::cppModels()) {
    if (model.level < 2)
      continue;
    std::unique_ptr<SourceBuffer> buffer;
    auto f = reference(model.source, buffer, model.level);
    StressSet set = buildStressSet(*f, defaultParamValues(*f));
    size_t nonFiniteFloat = 0, nonFiniteDouble = 0, evaluations = 0;
    for (const ParameterConfiguration &config : set.configurations) {
      test::ParamValues values;
      for (size_t i = 0; i < f->params.size(); ++i)
        values.push_back({f->params[i].name,
                          {float(config.values[i][0]), float(config.values[i][1]), float(config.values[i][2])}});
      for (const DirectionPair &pair : set.pairs) {
        float wi[3] = {float(pair.wi[0]), float(pair.wi[1]), float(pair.wi[2])};
        float wo[3] = {float(pair.wo[0]), float(pair.wo[1]), float(pair.wo[2])};
        float fl[3];
        double db[3];
        model.evalFloat(values, wi, wo, fl);
        model.evalDouble(values, pair.wi.data(), pair.wo.data(), db);
        ++evaluations;
        nonFiniteFloat += !(std::isfinite(fl[0]) && std::isfinite(fl[1]) && std::isfinite(fl[2]));
        nonFiniteDouble += !(std::isfinite(db[0]) && std::isfinite(db[1]) && std::isfinite(db[2]));
      }
    }
    INFO(model.source << " -O" << model.level << " on " << evaluations << " stress evaluations: " << nonFiniteFloat
                      << " non-finite in float, " << nonFiniteDouble << " in double");
    CHECK(evaluations == set.size());
    CHECK(nonFiniteFloat == 0);
    CHECK(nonFiniteDouble == 0);
  }
}

// sample() and pdf() of every header against the reference sampler
// (lib/Sampling) on the same IR, at the defaults: in double to 1e-9, in
// float the density of the double's direction to 1e-3 relative and the
// direction itself to 1e-4 where (u1, u2) is not within 1e-4 of the border
// between two lobes (float may pick the other lobe there).
TEST_CASE("cpp: sample and pdf agree with the reference sampler", "[cpp][sampling]") {
  REQUIRE(!test::cppModels().empty());
  for (const test::CppModel &m : test::cppModels()) {
    INFO(m.source << " at -O" << m.level);
    std::unique_ptr<SourceBuffer> buffer;
    auto f = reference(m.source, buffer, m.level);
    SamplingPlan plan = planSampling(*f);
    Sampler sampler(*f, plan);
    std::vector<Vec3d> params = defaultParamValues(*f);
    for (double theta : {5.0, 40.0, 80.0}) {
      const double t = theta * M_PI / 180;
      const double wo[3] = {std::sin(t) * std::cos(0.7), std::sin(t) * std::sin(0.7), std::cos(t)};
      std::vector<MixtureComponent> mixture = sampler.mixture({wo[0], wo[1], wo[2]}, params);
      for (double u1 : {0.03, 0.2, 0.45, 0.7, 0.96})
        for (double u2 : {0.1, 0.4, 0.85}) {
          INFO("theta_o " << theta << " u " << u1 << "," << u2);
          SampleResult want = sampler.sample(u1, u2, {wo[0], wo[1], wo[2]}, params);
          double wi[3], density, value[3];
          m.sampleDouble(u1, u2, wo, wi, density, value);
          for (int k = 0; k < 3; ++k) {
            CHECK(std::fabs(wi[k] - want.wi[k]) <= 1e-9);
            CHECK(std::fabs(value[k] - want.value[k]) <= 1e-9 * std::max(1.0, std::fabs(want.value[k])));
          }
          CHECK(std::fabs(density - want.pdf) <= 1e-9 * std::max(1.0, want.pdf));
          CHECK(std::fabs(m.pdfDouble(wi, wo) - density) <= 1e-9 * std::max(1.0, density));
          // float
          const float wof[3] = {float(wo[0]), float(wo[1]), float(wo[2])};
          const float wid[3] = {float(want.wi[0]), float(want.wi[1]), float(want.wi[2])};
          if (want.pdf > 1e-3) {
            float fp = m.pdfFloat(wid, wof);
            CHECK(std::fabs(fp - want.pdf) <= 1e-3 * want.pdf);
          }
          double border = 0, nearest = 1;
          for (const MixtureComponent &c : mixture) {
            border += c.probability;
            nearest = std::min(nearest, std::fabs(u1 - border));
          }
          if (nearest > 1e-4) {
            float wif[3], df, vf[3];
            m.sampleFloat(float(u1), float(u2), wof, wif, df, vf);
            for (int k = 0; k < 3; ++k)
              CHECK(std::fabs(wif[k] - want.wi[k]) <= 1e-4);
          }
        }
    }
  }
}
