// The C++ target's own vector math (targets/CPP/CppBatchRuntime.inc) against
// long double libm, in ulps of the float result. One-argument functions run
// over every float whose bit pattern is a multiple of --stride (1: all 2^32),
// plus special values (zeros, denormals, infinities, NaN, range boundaries);
// pow and atan2 over a grid of --grid^2 pairs, log-spaced in magnitude, both
// signs, plus the special pairs; "pown", pow with an exponent every lane
// shares (whole ones take x^n by squaring), over the floats at --stride. Exits 1 when a function exceeds its bound or
// gets a special value wrong (C99 Annex F: what std:: returns).
//   brdf-cpp-math-accuracy [--stride N] [--grid N] [--bound ULP] [--only NAME,...]
// (--only: those functions alone, so that an exhaustive run can be split
// across processes.)
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>
#include "CppBatchIncludes.inc"

namespace runtime::detail {
template <class Real> struct Vec3 {
  Real x, y, z;
  Vec3() = default;
  constexpr Vec3(Real a, Real b, Real c) : x(a), y(b), z(c) {}
};
#include "CppBatchRuntime.inc"
} // namespace runtime::detail

namespace {
using runtime::detail::kLanes;
using runtime::detail::vfloat;

float fromBits(std::uint32_t b) {
  float f;
  std::memcpy(&f, &b, 4);
  return f;
}

// |got - want| in units of the float spacing at want (denormal spacing
// below 2^-126); 0 when both are the same infinity or both NaN.
double ulpError(float got, long double want) {
  if (std::isnan(want))
    return std::isnan(got) ? 0 : INFINITY;
  long double limit = std::numeric_limits<float>::max();
  if (std::fabs(want) > limit) { // beyond float: the rounding gives max or inf
    long double spacing = std::ldexp(1.0L, 104);
    if (std::isinf(got) && (got > 0) == (want > 0))
      return 0;
    return std::fabs((long double)got - want) / spacing;
  }
  if (std::isnan(got) || std::isinf(got))
    return INFINITY;
  int e;
  std::frexp(want, &e); // want = f 2^e, f in [0.5, 1)
  long double spacing = std::ldexp(1.0L, std::max(e - 1, -126) - 23);
  return double(std::fabs((long double)got - want) / spacing);
}

struct Unary {
  const char *name;
  vfloat (*vector)(vfloat);
  long double (*reference)(long double);
  double (*quick)(double); // libm's double function: a screen, see screenedError
};
struct Binary {
  const char *name;
  vfloat (*vector)(vfloat, vfloat);
  long double (*reference)(long double, long double);
};
const Unary kUnary[] = {
    {"exp", [](vfloat x) { return runtime::detail::exp(x); }, [](long double x) { return expl(x); },
     [](double x) { return std::exp(x); }},
    {"exp2", [](vfloat x) { return runtime::detail::exp2(x); }, [](long double x) { return exp2l(x); },
     [](double x) { return std::exp2(x); }},
    {"log", [](vfloat x) { return runtime::detail::log(x); }, [](long double x) { return logl(x); },
     [](double x) { return std::log(x); }},
    {"log2", [](vfloat x) { return runtime::detail::log2(x); }, [](long double x) { return log2l(x); },
     [](double x) { return std::log2(x); }},
    {"sin", [](vfloat x) { return runtime::detail::sin(x); }, [](long double x) { return sinl(x); },
     [](double x) { return std::sin(x); }},
    {"cos", [](vfloat x) { return runtime::detail::cos(x); }, [](long double x) { return cosl(x); },
     [](double x) { return std::cos(x); }},
    {"tan", [](vfloat x) { return runtime::detail::tan(x); }, [](long double x) { return tanl(x); },
     [](double x) { return std::tan(x); }},
    {"asin", [](vfloat x) { return runtime::detail::asin(x); }, [](long double x) { return asinl(x); },
     [](double x) { return std::asin(x); }},
    {"acos", [](vfloat x) { return runtime::detail::acos(x); }, [](long double x) { return acosl(x); },
     [](double x) { return std::acos(x); }},
    {"atan", [](vfloat x) { return runtime::detail::atan(x); }, [](long double x) { return atanl(x); },
     [](double x) { return std::atan(x); }},
};
const Binary kBinary[] = {
    {"pow", [](vfloat x, vfloat y) { return runtime::detail::pow(x, y); },
     [](long double x, long double y) { return powl(x, y); }},
    {"atan2", [](vfloat y, vfloat x) { return runtime::detail::atan2(y, x); },
     [](long double y, long double x) { return atan2l(y, x); }},
};

std::vector<float> specialValues() {
  float inf = INFINITY, nan = NAN, tiny = std::numeric_limits<float>::denorm_min();
  std::vector<float> v = {0.0f, -0.0f, tiny, -tiny, 1e-40f, -1e-40f, 0x1p-126f, -0x1p-126f, 1.0f, -1.0f, 0.5f,
                          -0.5f, 2.0f, -2.0f, 3.0f, -3.0f, 0.9999999f, 1.0000001f, -0.9999999f, 88.72f, 88.73f,
                          -103.9f, -104.0f, 127.99f, 128.0f, -149.0f, -150.0f, 1.5707964f, 3.1415927f,
                          -1.5707964f, 16777216.0f, 16777217.0f, 1e30f, -1e30f, std::numeric_limits<float>::max(),
                          -std::numeric_limits<float>::max(), inf, -inf, nan};
  return v;
}

// The error against long double, computed only where it can matter: glibc's
// double functions are within a few double ulps (2^-50 relative), which
// moves an error in float ulps by less than 2^-26, so a value that the
// double reference puts below 0.49 ulp is below 0.5 against long double
// too and cannot raise a maximum of 0.5 or more; everything else (and every
// non-finite or out-of-range case) is measured against long double. The
// maximum reported is then the long double one whenever it reaches 0.49.
double screenedError(const Unary &f, float got, float x) {
  double quick = f.quick(x);
  if ((std::isnan(quick) && std::isnan(got)) || (std::isinf(quick) && quick == double(got)))
    return 0; // libm's double and long double agree on NaN and on overflow to inf
  if (std::isfinite(quick) && std::isfinite(got) && std::fabs(quick) <= double(std::numeric_limits<float>::max())) {
    // ulpError in double: the float spacing at quick from its exponent bits.
    std::uint64_t b;
    std::memcpy(&b, &quick, 8);
    int e = int((b >> 52) & 0x7ff) - 1023; // quick = 1.f 2^e (0 and subnormal doubles: far below 2^-126)
    std::uint64_t spacingBits = std::uint64_t(std::max(e, -126) - 23 + 1023) << 52;
    double spacing;
    std::memcpy(&spacing, &spacingBits, 8);
    double error = std::fabs(double(got) - quick) / spacing;
    if (error < 0.49)
      return error;
  }
  return ulpError(got, f.reference(x));
}

struct Tally {
  double worst = 0;
  float worstAt = 0, worstAt2 = 0;
  std::uint64_t count = 0, wrongSpecial = 0;
};

void note(Tally &t, double e, float x, float y = 0) {
  ++t.count;
  if (e > t.worst || std::isnan(e)) {
    t.worst = std::isnan(e) ? INFINITY : e;
    t.worstAt = x;
    t.worstAt2 = y;
  }
}

// f on the inputs, kLanes at a time (the last vector padded with the last
// input), and check(input, result) for each.
template <class F, class Check> void inLanes(const std::vector<float> &inputs, F f, Check check) {
  for (std::size_t start = 0; start < inputs.size(); start += kLanes) {
    float lanes[kLanes], out[kLanes];
    for (std::size_t i = 0; i < kLanes; ++i)
      lanes[i] = inputs[std::min(start + i, inputs.size() - 1)];
    vfloat v;
    std::memcpy(&v.v, lanes, sizeof lanes);
    vfloat r = f(v);
    std::memcpy(out, &r.v, sizeof out);
    for (std::size_t i = 0; i < kLanes && start + i < inputs.size(); ++i)
      check(lanes[i], out[i]);
  }
}

} // namespace

int main(int argc, char **argv) {
  std::uint64_t stride = 4099;
  unsigned grid = 700;
  double bound = 1.0;
  std::string only; // comma-separated names; empty: every function
  for (int i = 1; i + 1 < argc; i += 2) {
    std::string option = argv[i];
    if (option == "--stride")
      stride = std::strtoull(argv[i + 1], nullptr, 10);
    else if (option == "--grid")
      grid = unsigned(std::strtoul(argv[i + 1], nullptr, 10));
    else if (option == "--bound")
      bound = std::strtod(argv[i + 1], nullptr);
    else if (option == "--only")
      only = std::string(",").append(argv[i + 1]).append(",");
    else {
      std::fprintf(stderr, "usage: %s [--stride N] [--grid N] [--bound ULP] [--only NAME,...]\n", argv[0]);
      return 1;
    }
  }
  if (stride == 0 || grid < 2) {
    std::fprintf(stderr, "error: --stride must be at least 1 and --grid at least 2\n");
    return 1;
  }
  bool ok = true;
  std::printf("%-6s %14s %12s  %s (%zu lanes)\n", "name", "arguments", "max ulp", "worst at", kLanes);
  std::vector<float> special = specialValues();
  auto selected = [&](const char *name) {
    return only.empty() || only.find(std::string(",").append(name).append(",")) != only.npos;
  };
  for (const Unary &f : kUnary) {
    if (!selected(f.name))
      continue;
    Tally t;
    std::vector<float> inputs;
    auto flush = [&]() {
      inLanes(inputs, f.vector, [&](float x, float got) { note(t, screenedError(f, got, x), x); });
      inputs.clear();
    };
    for (std::uint64_t b = 0; b < (1ull << 32); b += stride) {
      inputs.push_back(fromBits(std::uint32_t(b)));
      if (inputs.size() == 4096)
        flush();
    }
    inputs.insert(inputs.end(), special.begin(), special.end());
    flush();
    std::printf("%-6s %14llu %12.4f  %.9g\n", f.name, (unsigned long long)t.count, t.worst, double(t.worstAt));
    ok &= t.worst <= bound;
  }
  // Grids: magnitudes 2^-150 .. 2^128 (pow's exponent within +-2^8, beyond
  // it the result is 0, 1 or inf), both signs, plus the special pairs.
  for (const Binary &f : kBinary) {
    if (!selected(f.name))
      continue;
    Tally t;
    bool isPow = std::string(f.name) == "pow";
    std::vector<float> xs, ys;
    for (unsigned i = 0; i < grid; ++i) {
      double u = double(i) / (grid - 1);
      float x = float(std::exp2(-149.0 + 277.0 * u) * (1 + 0.37 * std::sin(1e3 * u)));
      float y = isPow ? float(std::exp2(-12.0 + 20.0 * u) * (1 + 0.37 * std::cos(1e3 * u))) : x;
      xs.push_back(x);
      ys.push_back(y);
      xs.push_back(isPow ? x : -x);
      ys.push_back(-y);
    }
    ys.push_back(7.0f); // odd integers: pow's sign
    ys.push_back(-7.0f);
    xs.insert(xs.end(), special.begin(), special.end());
    ys.insert(ys.end(), special.begin(), special.end());
    for (float a : xs) {
      for (std::size_t start = 0; start < ys.size(); start += kLanes) {
        float first[kLanes], second[kLanes], out[kLanes];
        for (std::size_t i = 0; i < kLanes; ++i) {
          first[i] = a;
          second[i] = ys[std::min(start + i, ys.size() - 1)];
        }
        vfloat va, vb;
        std::memcpy(&va.v, first, sizeof first);
        std::memcpy(&vb.v, second, sizeof second);
        vfloat r = f.vector(va, vb);
        std::memcpy(out, &r.v, sizeof out);
        for (std::size_t i = 0; i < kLanes && start + i < ys.size(); ++i) {
          // pow(x, y) = x^y; atan2 takes (y, x) and a is its first argument.
          long double want = f.reference(first[i], second[i]);
          note(t, ulpError(out[i], want), first[i], second[i]);
        }
      }
    }
    std::printf("%-6s %14llu %12.4f  %.9g, %.9g\n", f.name, (unsigned long long)t.count, t.worst,
                double(t.worstAt), double(t.worstAt2));
    ok &= t.worst <= bound;
  }
  // pow with an exponent that every lane shares, as a parameter is: a whole
  // one up to the squaring path's edge (+-2047) takes x^n by squaring, the
  // rest pow's general path. Every float at --stride and the special values
  // for each exponent below.
  if (selected("pown")) {
    Tally t;
    std::vector<float> exponents;
    for (int n = -64; n <= 64; ++n)
      exponents.push_back(float(n));
    for (float n : {100.0f, 127.0f, 128.0f, 255.0f, 256.0f, 1000.0f, 1023.0f, 1024.0f, 2046.0f, 2047.0f, 2048.0f,
                    4097.0f, 16777216.0f, 1e30f, 0.5f, 32.5f, 1e-3f}) {
      exponents.push_back(n);
      exponents.push_back(-n);
    }
    exponents.insert(exponents.end(), {-0.0f, INFINITY, -INFINITY, NAN});
    std::vector<float> xs;
    for (std::uint64_t b = 0; b < (1ull << 32); b += stride)
      xs.push_back(fromBits(std::uint32_t(b)));
    xs.insert(xs.end(), special.begin(), special.end());
    for (float y : exponents)
      inLanes(xs, [y](vfloat x) { return runtime::detail::pow(x, vfloat(y)); },
              [&](float x, float got) { note(t, ulpError(got, powl(x, y)), x, y); });
    std::printf("%-6s %14llu %12.4f  %.9g, %.9g\n", "pown", (unsigned long long)t.count, t.worst,
                double(t.worstAt), double(t.worstAt2));
    ok &= t.worst <= bound;
  }
  if (!ok)
    std::printf("FAIL: a function exceeds %g ulp\n", bound);
  return ok ? 0 : 1;
}
