// The derivative transform (docs/derivatives.md): for every example and for
// BRDFs not in examples/ (test/Derivative/Inputs, test/Sampling/Inputs),
// at random points inside each parameter's range, the interpreter's
// gradient in long double against central finite differences in long
// double; the gradient at -O2 against -O0's; the partials' order and
// names at every -O level; and the textual IR's round trip.
#include "TestHelpers.h"
#include "brdf/Derivative.h"
#include "brdf/IRParser.h"
#include "brdf/IRPrinter.h"
#include "brdf/Pipeline.h"
#include <random>

using namespace brdf;
using namespace brdf::test;

namespace {

std::vector<std::string> derivativeCorpus() {
  std::vector<std::string> files = exampleFiles();
  for (const char *dir : {BRDF_SOURCE_DIR "/test/Derivative/Inputs", BRDF_SOURCE_DIR "/test/Sampling/Inputs"})
    for (const auto &entry : std::filesystem::directory_iterator(dir))
      if (entry.path().extension() == ".brdf")
        files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

std::unique_ptr<Function> differentiated(const std::string &path, std::optional<unsigned> level) {
  Compiled c = compile(readFile(path), std::filesystem::path(path).filename().string());
  INFO(path << ": " << c.messages);
  REQUIRE(c.function);
  Pipeline pipeline;
  pipeline.level = level;
  pipeline.gradient.emplace();
  Status ran = runPipeline(*c.function, pipeline);
  INFO(ran.error());
  REQUIRE(ran);
  return std::move(c.function);
}

// A value inside the parameter's range, away from its ends by `margin`
// of its width; a parameter without a range stays within half of its
// default.
double randomValue(const Parameter &p, unsigned component, std::mt19937_64 &rng) {
  std::uniform_real_distribution<double> u(0.05, 0.95);
  if (p.range)
    return p.range->first + u(rng) * (p.range->second - p.range->first);
  double d = p.defaultValue[component];
  return d == 0 ? u(rng) : d * (0.5 + u(rng));
}

Vec3<long double> randomDirection(std::mt19937_64 &rng) {
  std::uniform_real_distribution<double> u(0, 1);
  double cosTheta = 0.1 + 0.85 * u(rng), phi = 2 * 3.14159265358979323846 * u(rng);
  double s = std::sqrt(1 - cosTheta * cosTheta);
  return {s * std::cos(phi), s * std::sin(phi), cosTheta};
}

} // namespace

TEST_CASE("derivatives: gradients match central differences in long double", "[derivative]") {
  std::mt19937_64 rng(20261225);
  double worst = 0;
  std::string worstWhere;
  unsigned compared = 0, kinks = 0;
  for (const std::string &path : derivativeCorpus()) {
    std::unique_ptr<Function> f = differentiated(path, std::nullopt);
    if (f->partials.empty())
      continue;
    Interpreter<long double> interpreter(*f);
    for (int trial = 0; trial < 12; ++trial) {
      std::vector<Vec3d> params = defaultParamValues(*f);
      for (size_t i = 0; i < f->params.size(); ++i)
        for (unsigned k = 0; k < (f->params[i].kind == ParamKind::Color ? 3u : 1u); ++k)
          if (f->params[i].kind != ParamKind::Bool)
            params[i][k] = randomValue(f->params[i], k, rng);
      Vec3<long double> wi = randomDirection(rng), wo = randomDirection(rng);
      Vec3<long double> value = interpreter.evaluate(wi, wo, params);
      std::vector<Vec3<long double>> gradient = interpreter.partials();
      for (size_t d = 0; d < f->partials.size(); ++d) {
        const Partial &partial = f->partials[d];
        // The central difference at step h, and at h/2 to tell a kink: where
        // the two disagree, the step straddles one.
        auto central = [&](double h) {
          std::vector<Vec3d> up = params, down = params;
          up[partial.param][partial.component] += h;
          down[partial.param][partial.component] -= h;
          long double width = (long double)up[partial.param][partial.component] - down[partial.param][partial.component];
          Vec3<long double> hi = interpreter.evaluate(wi, wo, up), lo = interpreter.evaluate(wi, wo, down);
          return Vec3<long double>{(hi[0] - lo[0]) / width, (hi[1] - lo[1]) / width, (hi[2] - lo[2]) / width};
        };
        double h = 1e-5 * std::max(1.0, std::fabs(params[partial.param][partial.component]));
        Vec3<long double> fd = central(h), fdHalf = central(h / 2);
        for (unsigned ch = 0; ch < 3; ++ch) {
          long double scale = std::max({std::fabs(fd[ch]), std::fabs(gradient[d][ch]), 1e-9L * std::max(1.0L, std::fabs(value[ch]))});
          if (std::fabs(fd[ch] - fdHalf[ch]) > 1e-8L * scale) {
            ++kinks;
            continue;
          }
          double error = double(std::fabs(gradient[d][ch] - fd[ch]) / scale);
          ++compared;
          if (error > worst) {
            worst = error;
            worstWhere = path + " d/d " + partialName(*f, partial);
          }
          INFO(path << ": d/d " << partialName(*f, partial) << " channel " << ch << ": gradient "
                    << double(gradient[d][ch]) << ", central difference " << double(fd[ch]));
          CHECK(error <= 1e-6);
        }
      }
    }
  }
  WARN("derivatives: " << compared << " partials compared, " << kinks << " at a kink skipped; worst relative error "
                       << worst << " (" << worstWhere << ")");
  CHECK(compared > 1000);
  CHECK(kinks < compared / 10);
}

TEST_CASE("derivatives: every -O level gives -O0's gradient and the same partials", "[derivative]") {
  std::mt19937_64 rng(7);
  for (const std::string &path : derivativeCorpus()) {
    std::unique_ptr<Function> reference = differentiated(path, std::nullopt);
    for (unsigned level : {1u, 2u, 3u}) {
      std::unique_ptr<Function> optimised = differentiated(path, level);
      REQUIRE(optimised->partials.size() == reference->partials.size());
      for (size_t d = 0; d < reference->partials.size(); ++d) {
        CHECK(optimised->partials[d].param == reference->partials[d].param);
        CHECK(optimised->partials[d].component == reference->partials[d].component);
      }
      Interpreter<double> a(*reference), b(*optimised);
      std::vector<Vec3d> params = defaultParamValues(*reference);
      for (int trial = 0; trial < 20; ++trial) {
        Vec3<long double> wl = randomDirection(rng), ol = randomDirection(rng);
        Vec3d wi{double(wl[0]), double(wl[1]), double(wl[2])}, wo{double(ol[0]), double(ol[1]), double(ol[2])};
        a.evaluate(wi, wo, params);
        b.evaluate(wi, wo, params);
        std::vector<Vec3d> ga = a.partials(), gb = b.partials();
        for (size_t d = 0; d < ga.size(); ++d)
          for (unsigned ch = 0; ch < 3; ++ch) {
            INFO(path << " -O" << level << " d/d " << partialName(*reference, reference->partials[d]));
            CHECK(std::fabs(ga[d][ch] - gb[d][ch]) <= 1e-9 * std::max({1e-6, std::fabs(ga[d][ch])}));
          }
      }
    }
  }
}

TEST_CASE("derivatives: parameters chosen by name; errors", "[derivative]") {
  Compiled c = compile("param alpha = 0.3 in [0.01, 1]\nparam kd: color = rgb(0.5, 0.5, 0.5)\nparam on: bool = true\n"
                       "kd / pi + alpha * N.H");
  REQUIRE(c.function);
  Expected<std::vector<unsigned>> all = gradientParameters(*c.function, {});
  REQUIRE(all);
  CHECK(*all == std::vector<unsigned>{0, 1}); // the bool has no derivative
  CHECK(gradientParameters(*c.function, {"alpah"}).error() ==
        "'test' has no parameter 'alpah' (did you mean 'alpha'?)");
  CHECK(gradientParameters(*c.function, {"on"}).error() == "parameter 'on' is a bool: it has no derivative");
  CHECK(gradientParameters(*c.function, {"kd", "kd"}).error() == "parameter 'kd' is named twice");
  REQUIRE(differentiate(*c.function, {"kd"}));
  REQUIRE(c.function->partials.size() == 3);
  CHECK(partialName(*c.function, c.function->partials[1]) == "kd.g");
  // The textual IR keeps the partials.
  std::string text = printFunction(*c.function);
  CHECK(text.find("partial %") != std::string::npos);
  SourceBuffer buffer("round-trip.bir", text);
  DiagnosticEngine diags(&buffer);
  std::unique_ptr<Function> parsed = parseIR(buffer, diags);
  INFO(diags.str());
  REQUIRE(parsed);
  CHECK(printFunction(*parsed) == text);
}
