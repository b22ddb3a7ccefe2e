// One Compiler shared by 8 threads, each compiling the whole example
// corpus (every target, every output, reflection, evaluation, -O0 and -O2)
// at once: every thread's output must equal the single-threaded output
// byte for byte. Run under ThreadSanitizer it also finds data races.
#include "brdfc/Compiler.h"
#include <catch2/catch.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <thread>

using namespace brdfc;

static std::vector<std::string> corpus() {
  std::vector<std::string> files;
  for (const auto &entry : std::filesystem::recursive_directory_iterator(BRDF_SOURCE_DIR "/examples"))
    if (entry.path().extension() == ".brdf")
      files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

// Everything the API produces for every file, in one string.
static std::string compileCorpus(const Compiler &compiler, const std::vector<std::string> &files) {
  const std::vector<double> wi = {0, 0, 1, 0.48, 0.36, 0.8, -0.6, 0, 0.8};
  const std::vector<double> wo = {0, 0.6, 0.8, -0.48, -0.36, 0.8, 0, 0, 1};
  std::string out;
  for (const std::string &file : files) {
    for (const char *level : {"-O0", "-O2"}) {
      Result<Module> m = compiler.compileFile(file);
      out += file + " " + level + "\n" + m.diagnostics.format();
      if (!m)
        continue;
      out += compiler.optimize(*m, level).format() + m->ir();
      for (const RegistryEntry &target : compiler.targets()) {
        Result<std::vector<Output>> files = compiler.emitAll(*m, target.name);
        out += files.diagnostics.format();
        if (files)
          for (const Output &o : *files)
            out += o.name + "\n" + o.text;
        Result<Reflection> r = compiler.reflect(*m, target.name);
        out += r ? r->json : r.diagnostics.format();
      }
      Result<std::vector<double>> rgb = compiler.evaluate(*m, wi, wo);
      if (rgb)
        for (double v : *rgb) {
          char text[32];
          std::snprintf(text, sizeof text, "%.17g\n", v);
          out += text;
        }
    }
  }
  return out;
}

TEST_CASE("8 threads sharing one Compiler produce the single-threaded output byte for byte") {
  const Compiler compiler;
  const std::vector<std::string> files = corpus();
  REQUIRE(files.size() >= 15);
  const std::string expected = compileCorpus(compiler, files);
  REQUIRE(expected.size() > 100000);

  constexpr unsigned kThreads = 8;
  std::vector<std::string> results(kThreads);
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] { results[t] = compileCorpus(compiler, files); });
  for (std::thread &t : threads)
    t.join();
  for (unsigned t = 0; t < kThreads; ++t) {
    INFO("thread " << t);
    CHECK(results[t] == expected);
  }
}

TEST_CASE("8 threads with a Compiler each agree too") {
  const std::vector<std::string> files = corpus();
  const std::string expected = compileCorpus(Compiler(), files);
  std::vector<std::string> results(8);
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < 8; ++t)
    threads.emplace_back([&, t] { results[t] = compileCorpus(Compiler(), files); });
  for (std::thread &t : threads)
    t.join();
  for (const std::string &r : results)
    CHECK(r == expected);
}
