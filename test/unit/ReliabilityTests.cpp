// The pieces that keep the tools from crashing or clobbering: the banded
// edit distance, UTF-8 checking, the exception barrier of every tool main,
// NaN through the exp2 polynomial, and all-or-nothing output folders.
#include "brdf/Approximations.h"
#include "brdf/OutputFile.h"
#include "brdf/Spelling.h"
#include "brdf/Target.h"
#include "brdf/ToolSupport.h"
#include "brdf/Utf8.h"
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <unistd.h>

using namespace brdf;

// The textbook full-matrix optimal string alignment distance.
static unsigned fullDistance(const std::string &a, const std::string &b) {
  std::vector<std::vector<unsigned>> d(a.size() + 1, std::vector<unsigned>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i)
    d[i][0] = unsigned(i);
  for (size_t j = 0; j <= b.size(); ++j)
    d[0][j] = unsigned(j);
  for (size_t i = 1; i <= a.size(); ++i)
    for (size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0u : 1u)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

TEST_CASE("spelling: the banded distance equals the full one up to its cut-off", "[reliability]") {
  std::mt19937 rng(15);
  std::uniform_int_distribution<int> letter(0, 2), length(0, 9);
  for (int trial = 0; trial < 3000; ++trial) {
    std::string a, b;
    for (int k = length(rng); k > 0; --k)
      a += char('a' + letter(rng));
    for (int k = length(rng); k > 0; --k)
      b += char('a' + letter(rng));
    unsigned full = fullDistance(a, b);
    for (unsigned cut : {0u, 1u, 2u, 3u, 5u, 20u}) {
      INFO(a << " / " << b << " cut-off " << cut);
      CHECK(editDistance(a, b, cut) == std::min(full, cut + 1));
    }
    CHECK(editDistance(a, b) == full);
  }
  CHECK(editDistance("alpah", "alpha", 3) == 1);
}

TEST_CASE("spelling: suggestions for very long names", "[reliability]") {
  std::string name(100000, 'a'), typo = name;
  typo[50000] = 'b';
  CHECK(closestMatch(typo, {"alpha", name}) == name);
  // Six edits is beyond any name's cut-off.
  std::string far = name;
  for (int k = 0; k < 6; ++k)
    far[size_t(k) * 1000] = 'c';
  CHECK(closestMatch(far, {name}).empty());
}

TEST_CASE("utf-8: well-formed text and the first bad byte", "[reliability]") {
  CHECK(isValidUtf8("plain"));
  CHECK(isValidUtf8("Caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80"));
  CHECK(findInvalidUtf8("Caf\xe9") == 3);           // Latin-1
  CHECK(findInvalidUtf8("\xcd") == 0);              // truncated
  CHECK(findInvalidUtf8("a\xc0\x80") == 1);         // overlong NUL
  CHECK(findInvalidUtf8("ab\xed\xa0\x80") == 2);    // a surrogate
  CHECK(findInvalidUtf8("\xf4\x90\x80\x80") == 0);  // beyond U+10FFFF
  CHECK(findInvalidUtf8("ok\xe2\x82") == 2);        // cut short
  CHECK(invalidUtf8Message("Caf\xe9", 3) == "byte 0xE9, which is not UTF-8");
}

static int throwsOutOfMemory(int, char **) { throw std::bad_alloc(); }
static int throwsLogicError(int, char **) { throw std::logic_error("a defect"); }
static int throwsInteger(int, char **) { throw 42; }
static int returnsThree(int, char **) { return 3; }

TEST_CASE("tools: no exception leaves a tool's main", "[reliability]") {
  char name[] = "tool";
  char *argv[] = {name, nullptr};
  CHECK(runTool("tool", 1, argv, throwsOutOfMemory) == 1);
  CHECK(runTool("tool", 1, argv, throwsLogicError) == 1);
  CHECK(runTool("tool", 1, argv, throwsInteger) == 1);
  CHECK(runTool("tool", 1, argv, returnsThree) == 3);
}

TEST_CASE("approximations: NaN through the exp2 polynomial is NaN", "[reliability]") {
  for (const PolynomialApproximation &a : kExp2Approximations) {
    CHECK(std::isnan(approxExp2(std::nan(""), a)));
    CHECK(std::isnan(approxExp2(std::nanf(""), a)));
    CHECK(approxExp2(1e9, a) == approxExp2(127.0, a));
    CHECK(approxExp2(-double(INFINITY), a) == approxExp2(-126.0, a)); // one type on both sides
  }
}

TEST_CASE("output: a folder of files is written all or nothing", "[reliability]") {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("brdf-all-or-nothing-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  // A name that cannot be created (a missing subfolder) fails the set: no
  // folder is left behind.
  CHECK_FALSE(writeFilesAtomically(dir.string(), {{"a.txt", "a"}, {"missing/b.txt", "b"}}).ok());
  CHECK_FALSE(fs::exists(dir));
  CHECK(writeFilesAtomically(dir.string(), {{"a.txt", "a"}, {"manifest.json", "{}"}}).ok());
  CHECK(fs::exists(dir / "a.txt"));
  CHECK(fs::exists(dir / "manifest.json"));
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 2); // no temporary left
  fs::remove_all(dir);
}

TEST_CASE("errors: Expected and Status carry a value or the message, never both", "[errors]") {
  Expected<std::string> value = std::string("text");
  REQUIRE(value);
  CHECK(*value == "text");
  CHECK(value.error().empty());
  Expected<std::string> failed = failure("cannot read 'x': No such file or directory");
  CHECK_FALSE(failed);
  CHECK(failed.error() == "cannot read 'x': No such file or directory");
  Status passed = forward(failed);
  CHECK_FALSE(passed);
  CHECK(passed.error() == failed.error());
  CHECK(Status());
  // A target's refusal and a failed read come back this way, not as "".
  Function f;
  TargetOptions options;
  options.profile = "no-such-profile";
  Expected<std::string> shader = createTarget("glsl")->emit(f, options);
  CHECK_FALSE(shader);
  CHECK(shader.error().find("unknown GLSL profile 'no-such-profile'") != std::string::npos);
  Expected<std::string> missing = readWholeFile("/nonexistent/brdf/file");
  CHECK_FALSE(missing);
  CHECK(missing.error().find("cannot open '/nonexistent/brdf/file'") == 0);
}
