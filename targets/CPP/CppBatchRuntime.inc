// The vector half of the support code: a float type of BRDF_DETAIL_LANES
// lanes (vfloat) with its mask (vmask), the language's functions on it,
// and the drivers of eval_batch and eval_batch_soa. GCC and Clang vector
// extensions carry the arithmetic; the square root is the hardware's, and
// pow, exp, exp2, log, log2, sin, cos, tan, asin, acos, atan and atan2 are
// this file's own: branch-free, computed in double and rounded once, each
// within 1 ulp (0.5 ulp plus the double interior's error; measured bounds:
// docs/targets/cpp.md). The double interiors run on half of the float
// lanes at a time, so that a double vector is one register of the ISA:
// GCC lowers the comparisons and selects of a vector wider than that to
// scalar code, lane by lane (16-lane doubles under AVX-512 made eval_batch
// many times slower than the scalar loop). Where the compiler has no
// vector extensions, or BRDF_SCALAR_BATCH is defined, a lane is a plain
// float and the same code runs one evaluation at a time. Valid without
// -ffast-math only: the rounding and the argument reductions count on
// IEEE evaluation order.
#if BRDF_DETAIL_LANES > 1
typedef float vf_t __attribute__((vector_size(4 * BRDF_DETAIL_LANES)));
typedef std::int32_t vi_t __attribute__((vector_size(4 * BRDF_DETAIL_LANES)));
typedef float hf_t __attribute__((vector_size(2 * BRDF_DETAIL_LANES)));
typedef double vd_t __attribute__((vector_size(4 * BRDF_DETAIL_LANES)));
typedef std::int64_t vl_t __attribute__((vector_size(4 * BRDF_DETAIL_LANES)));
#define BRDF_DETAIL_CONVERT(x, T) __builtin_convertvector(x, T)
#else
typedef float vf_t;
typedef std::int32_t vi_t;
typedef double vd_t;
typedef std::int64_t vl_t;
#define BRDF_DETAIL_CONVERT(x, T) T(x)
#endif
#if defined(__GNUC__)
#define BRDF_DETAIL_INLINE inline __attribute__((always_inline))
#define BRDF_DETAIL_LAMBDA_INLINE __attribute__((always_inline))
#define BRDF_DETAIL_NOINLINE __attribute__((noinline))
#elif defined(_MSC_VER)
#define BRDF_DETAIL_INLINE inline
#define BRDF_DETAIL_LAMBDA_INLINE
#define BRDF_DETAIL_NOINLINE __declspec(noinline)
#else
#define BRDF_DETAIL_INLINE inline
#define BRDF_DETAIL_LAMBDA_INLINE
#define BRDF_DETAIL_NOINLINE
#endif
inline constexpr std::size_t kLanes = BRDF_DETAIL_LANES;
inline constexpr std::size_t kDoubleLanes = BRDF_DETAIL_LANES > 1 ? BRDF_DETAIL_LANES / 2 : 1;

// A comparison's lanes as all-ones or zero: vector comparisons give that
// already, a scalar one gives a bool.
#if BRDF_DETAIL_LANES > 1
#define BRDF_DETAIL_MASK(T, e) (e)
#else
#define BRDF_DETAIL_MASK(T, e) T(-T(e))
#endif

// Every lane type is a struct: a vector wider than the ISA's registers
// then crosses no function boundary by value (GCC and Clang warn, -Wpsabi).
// The integer lanes double as the masks of comparisons (all ones or zero).
#define BRDF_DETAIL_INTEGER_LANES(NAME, STORAGE, SCALAR)                                                    \
  struct NAME {                                                                                           \
    STORAGE v;                                                                                            \
    NAME() = default;                                                                                     \
    BRDF_DETAIL_INLINE NAME(STORAGE s, int) : v(s) {}                                                     \
    BRDF_DETAIL_INLINE NAME(SCALAR s) : v(s - STORAGE{}) {}                                               \
  };                                                                                                      \
  BRDF_DETAIL_INLINE NAME operator+(NAME a, NAME b) { return {STORAGE(a.v + b.v), 0}; }                  \
  BRDF_DETAIL_INLINE NAME operator-(NAME a, NAME b) { return {STORAGE(a.v - b.v), 0}; }                  \
  BRDF_DETAIL_INLINE NAME operator&(NAME a, NAME b) { return {STORAGE(a.v & b.v), 0}; }                  \
  BRDF_DETAIL_INLINE NAME operator|(NAME a, NAME b) { return {STORAGE(a.v | b.v), 0}; }                  \
  BRDF_DETAIL_INLINE NAME operator<<(NAME a, int s) { return {STORAGE(a.v << s), 0}; }                   \
  BRDF_DETAIL_INLINE NAME operator>>(NAME a, int s) { return {STORAGE(a.v >> s), 0}; }                   \
  BRDF_DETAIL_INLINE NAME operator<(NAME a, NAME b) { return {BRDF_DETAIL_MASK(STORAGE, a.v < b.v), 0}; } \
  BRDF_DETAIL_INLINE NAME operator>(NAME a, NAME b) { return {BRDF_DETAIL_MASK(STORAGE, a.v > b.v), 0}; } \
  BRDF_DETAIL_INLINE NAME operator!=(NAME a, NAME b) { return {BRDF_DETAIL_MASK(STORAGE, a.v != b.v), 0}; } \
  BRDF_DETAIL_INLINE NAME operator&&(NAME a, NAME b) { return a & b; }                                   \
  BRDF_DETAIL_INLINE NAME operator||(NAME a, NAME b) { return a | b; }                                   \
  BRDF_DETAIL_INLINE NAME operator!(NAME a) { return {STORAGE(a.v ^ (STORAGE{} - 1)), 0}; }              \
  BRDF_DETAIL_INLINE NAME select(NAME m, NAME a, NAME b) { return {m.v ? a.v : b.v, 0}; }
BRDF_DETAIL_INTEGER_LANES(vmask, vi_t, std::int32_t)
BRDF_DETAIL_INTEGER_LANES(vlong, vl_t, std::int64_t)
#undef BRDF_DETAIL_INTEGER_LANES
using vdmask = vlong;
#define BRDF_DETAIL_FLOAT_LANES(NAME, MASK, STORAGE, SCALAR)                                                \
  struct NAME {                                                                                           \
    STORAGE v;                                                                                            \
    NAME() = default;                                                                                     \
    BRDF_DETAIL_INLINE NAME(STORAGE s, int) : v(s) {}                                                     \
    BRDF_DETAIL_INLINE NAME(SCALAR s) : v(s - STORAGE{}) {}                                               \
    BRDF_DETAIL_INLINE explicit NAME(MASK m) : v(m.v ? SCALAR(1) - STORAGE{} : STORAGE{}) {}              \
  };                                                                                                      \
  BRDF_DETAIL_INLINE NAME operator+(NAME a, NAME b) { return {a.v + b.v, 0}; }                           \
  BRDF_DETAIL_INLINE NAME operator-(NAME a, NAME b) { return {a.v - b.v, 0}; }                           \
  BRDF_DETAIL_INLINE NAME operator*(NAME a, NAME b) { return {a.v * b.v, 0}; }                           \
  BRDF_DETAIL_INLINE NAME operator/(NAME a, NAME b) { return {a.v / b.v, 0}; }                           \
  BRDF_DETAIL_INLINE NAME operator-(NAME a) { return {-a.v, 0}; }                                        \
  BRDF_DETAIL_INLINE MASK operator<(NAME a, NAME b) { return {BRDF_DETAIL_MASK(decltype(MASK::v), a.v < b.v), 0}; }   \
  BRDF_DETAIL_INLINE MASK operator<=(NAME a, NAME b) { return {BRDF_DETAIL_MASK(decltype(MASK::v), a.v <= b.v), 0}; } \
  BRDF_DETAIL_INLINE MASK operator>(NAME a, NAME b) { return {BRDF_DETAIL_MASK(decltype(MASK::v), a.v > b.v), 0}; }   \
  BRDF_DETAIL_INLINE MASK operator>=(NAME a, NAME b) { return {BRDF_DETAIL_MASK(decltype(MASK::v), a.v >= b.v), 0}; } \
  BRDF_DETAIL_INLINE MASK operator==(NAME a, NAME b) { return {BRDF_DETAIL_MASK(decltype(MASK::v), a.v == b.v), 0}; } \
  BRDF_DETAIL_INLINE MASK operator!=(NAME a, NAME b) { return {BRDF_DETAIL_MASK(decltype(MASK::v), a.v != b.v), 0}; } \
  BRDF_DETAIL_INLINE NAME select(MASK m, NAME a, NAME b) { return {m.v ? a.v : b.v, 0}; }
BRDF_DETAIL_FLOAT_LANES(vfloat, vmask, vf_t, float)
BRDF_DETAIL_FLOAT_LANES(vdouble, vdmask, vd_t, double)
#undef BRDF_DETAIL_FLOAT_LANES

// f(x) in double, rounded to float once: f runs on each half of the
// lanes (the whole of the one lane of the scalar path), the two calls
// written out so that the compiler interleaves the two dependency chains.
#if BRDF_DETAIL_LANES > 1
// Halves and their join by shuffles, in registers: a join through memory
// (two half-width stores, one full-width load) defeats store forwarding.
template <std::size_t Offset, std::size_t... I> constexpr auto offset_by(std::index_sequence<I...>) {
  return std::index_sequence<Offset + I...>{};
}
template <class V, std::size_t... I> BRDF_DETAIL_INLINE auto shuffled(V v, std::index_sequence<I...>) {
  return __builtin_shufflevector(v, v, I...);
}
template <bool High> using HalfLanes = decltype(offset_by<High ? kDoubleLanes : 0>(std::make_index_sequence<kDoubleLanes>{}));
// The low (High false) or the high half of x's lanes, as To's lane type.
#if BRDF_DETAIL_LANES == 16
// GCC lowers a converting shuffle of 512-bit lanes to 128-bit pieces, five
// instructions a half; the intrinsics take one or two (their masked forms:
// the unmasked ones trip GCC 12's -Wuninitialized).
template <class To, bool High, class From> BRDF_DETAIL_INLINE To half_of(From x, std::bool_constant<High>) {
  __m256i h = (__m256i)shuffled(x.v, HalfLanes<High>{});
  if constexpr (std::is_same_v<From, vfloat>)
    return {(vd_t)_mm512_maskz_cvtps_pd(0xff, (__m256)h), 0};
  else if constexpr (std::is_same_v<To, vdouble>)
    return {(vd_t)_mm512_maskz_cvtepi32_pd(0xff, h), 0};
  else
    return {(vl_t)_mm512_maskz_cvtepi32_epi64(0xff, h), 0};
}
#else
template <class To, bool High, class From> BRDF_DETAIL_INLINE To half_of(From x, std::bool_constant<High>) {
  return {__builtin_convertvector(shuffled(x.v, HalfLanes<High>{}), decltype(To::v)), 0};
}
#endif
template <std::size_t... I> BRDF_DETAIL_INLINE vfloat join(vdouble low, vdouble high, std::index_sequence<I...>) {
  hf_t l = __builtin_convertvector(low.v, hf_t), h = __builtin_convertvector(high.v, hf_t);
  return {__builtin_shufflevector(l, h, I...), 0};
}
// f(half) for the low and the high half, joined; f reads the halves of its
// operands with half_of.
template <class F> BRDF_DETAIL_INLINE vfloat by_halves(F f) {
  return join(f(std::false_type{}), f(std::true_type{}), std::make_index_sequence<kLanes>{});
}
#else
template <class To, bool High, class From> BRDF_DETAIL_INLINE To half_of(From x, std::bool_constant<High>) {
  return {decltype(To::v)(x.v), 0};
}
template <class F> BRDF_DETAIL_INLINE vfloat by_halves(F f) { return {float(f(std::false_type{}).v), 0}; }
#endif
template <class F> BRDF_DETAIL_INLINE vfloat by_halves(F f, vfloat x) {
  return by_halves([&](auto h) BRDF_DETAIL_LAMBDA_INLINE { return f(half_of<vdouble>(x, h)); });
}
template <class F> BRDF_DETAIL_INLINE vfloat by_halves(F f, vfloat x, vfloat y) {
  return by_halves([&](auto h) BRDF_DETAIL_LAMBDA_INLINE { return f(half_of<vdouble>(x, h), half_of<vdouble>(y, h)); });
}
#define BRDF_DETAIL_BIT_CAST(NAME, FROM, TO)                                                                \
  BRDF_DETAIL_INLINE TO NAME(FROM x) {                                                                    \
    TO r;                                                                                                 \
    std::memcpy(&r.v, &x.v, sizeof r.v);                                                                  \
    return r;                                                                                             \
  }
BRDF_DETAIL_BIT_CAST(bits, vdouble, vlong)
BRDF_DETAIL_BIT_CAST(from_bits, vlong, vdouble)
BRDF_DETAIL_BIT_CAST(bits, vfloat, vmask)
BRDF_DETAIL_BIT_CAST(from_bits, vmask, vfloat)
#undef BRDF_DETAIL_BIT_CAST
BRDF_DETAIL_INLINE vdmask sign_bit_set(vdouble x) { return bits(x) < std::int64_t(0); }
BRDF_DETAIL_INLINE vdouble abs(vdouble x) { return from_bits(bits(x) & std::int64_t(0x7fffffffffffffffLL)); }
BRDF_DETAIL_INLINE vdouble copysign(vdouble magnitude, vdouble sign) {
  return from_bits(bits(abs(magnitude)) | (bits(sign) & std::int64_t(-0x7fffffffffffffffLL - 1)));
}
BRDF_DETAIL_INLINE vdmask is_nan(vdouble x) { return x != x; }
// Round to nearest for |x| < 2^51 by the 1.5 * 2^52 shift; `integer`
// receives the same value as an integer.
BRDF_DETAIL_INLINE vdouble round_to_integer(vdouble x, vlong &integer) {
  vdouble shifted = x + 0x1.8p52;
  integer = bits(shifted) - bits(vdouble(0x1.8p52));
  return shifted - 0x1.8p52;
}
// a b + c, fused where the ISA has it: Clang contracts a * b + c only
// within one expression, not across these inline operators.
BRDF_DETAIL_INLINE vdouble mul_add(vdouble a, vdouble b, vdouble c) {
#if BRDF_DETAIL_LANES == 16
  return {(vd_t)_mm512_fmadd_pd((__m512d)a.v, (__m512d)b.v, (__m512d)c.v), 0};
#elif BRDF_DETAIL_LANES == 8 && defined(__FMA__)
  return {(vd_t)_mm256_fmadd_pd((__m256d)a.v, (__m256d)b.v, (__m256d)c.v), 0};
#elif BRDF_DETAIL_LANES == 4 && defined(__FMA__)
  return {(vd_t)_mm_fmadd_pd((__m128d)a.v, (__m128d)b.v, (__m128d)c.v), 0};
#elif BRDF_DETAIL_LANES == 4 && defined(__aarch64__)
  return {(vd_t)vfmaq_f64((float64x2_t)c.v, (float64x2_t)a.v, (float64x2_t)b.v), 0};
#else
  return a * b + c;
#endif
}
// c[0] + c[1] x + ... + c[N-1] x^(N-1) by Estrin's scheme: the low
// half (the largest power of two below N coefficients) plus the rest
// times x^that, recursively; a dependency chain of log2 N steps rather
// than Horner's N (the interiors are latency-bound). `powers` holds x,
// x^2, x^4, ...; the recursion is resolved at compile time, so the
// whole tree is straight-line code in registers.
constexpr std::size_t largest_power_of_two_below(std::size_t n, std::size_t p = 1) {
  return 2 * p < n ? largest_power_of_two_below(n, 2 * p) : p;
}
constexpr std::size_t log2_of_power_of_two(std::size_t p) { return p > 1 ? 1 + log2_of_power_of_two(p / 2) : 0; }
template <std::size_t N> BRDF_DETAIL_INLINE vdouble estrin(const vdouble *powers, const double *c) {
  if constexpr (N == 1) {
    return vdouble(c[0]);
  } else if constexpr (N == 2) {
    return mul_add(vdouble(c[1]), powers[0], vdouble(c[0]));
  } else {
    constexpr std::size_t low = largest_power_of_two_below(N), level = log2_of_power_of_two(low);
    return mul_add(estrin<N - low>(powers, c + low), powers[level], estrin<low>(powers, c));
  }
}
template <std::size_t N> BRDF_DETAIL_INLINE vdouble polynomial(vdouble x, const double (&c)[N]) {
  vdouble powers[4] = {x, x * x};
  powers[2] = powers[1] * powers[1];
  powers[3] = powers[2] * powers[2];
  static_assert(N <= 16, "powers up to x^8");
  return estrin<N>(powers, c);
}

// The hardware square root, through the intrinsic of the lane width.
BRDF_DETAIL_INLINE vfloat sqrt(vfloat x) {
#if BRDF_DETAIL_LANES == 16
  __m512 r = (__m512)x.v;
  return {(vf_t)_mm512_mask_sqrt_ps(r, 0xffff, r), 0}; // the unmasked form trips GCC 12's -Wuninitialized
#elif BRDF_DETAIL_LANES == 8
  return {(vf_t)_mm256_sqrt_ps((__m256)x.v), 0};
#elif BRDF_DETAIL_LANES == 4 && defined(__SSE__)
  return {(vf_t)_mm_sqrt_ps((__m128)x.v), 0};
#elif BRDF_DETAIL_LANES == 4 && defined(__aarch64__)
  return {(vf_t)vsqrtq_f32((float32x4_t)x.v), 0};
#elif BRDF_DETAIL_LANES == 1
  return {std::sqrt(x.v), 0};
#else
  for (std::size_t i = 0; i < kLanes; ++i)
    x.v[i] = __builtin_sqrtf(x.v[i]);
  return x;
#endif
}
BRDF_DETAIL_INLINE vdouble sqrt(vdouble x) {
#if BRDF_DETAIL_LANES == 16
  __m512d r = (__m512d)x.v;
  return {(vd_t)_mm512_mask_sqrt_pd(r, 0xff, r), 0};
#elif BRDF_DETAIL_LANES == 8
  return {(vd_t)_mm256_sqrt_pd((__m256d)x.v), 0};
#elif BRDF_DETAIL_LANES == 4 && defined(__SSE2__)
  return {(vd_t)_mm_sqrt_pd((__m128d)x.v), 0};
#elif BRDF_DETAIL_LANES == 4 && defined(__aarch64__)
  return {(vd_t)vsqrtq_f64((float64x2_t)x.v), 0};
#elif BRDF_DETAIL_LANES == 1
  return {std::sqrt(x.v), 0};
#else
  for (std::size_t i = 0; i < kDoubleLanes; ++i)
    x.v[i] = __builtin_sqrt(x.v[i]);
  return x;
#endif
}

// ---- The language's other functions on lanes, with the scalar
// definitions of the prelude above (min by comparison, and so on).
BRDF_DETAIL_INLINE vfloat abs(vfloat x) { return from_bits(bits(x) & 0x7fffffff); }
// For |x| < 2^23 through the integers (the sign of zero kept); above it x
// is whole already.
BRDF_DETAIL_INLINE vfloat floor(vfloat x) {
  vmask small = abs(x) < vfloat(0x1p23f);
  vfloat t = {BRDF_DETAIL_CONVERT(BRDF_DETAIL_CONVERT(select(small, x, vfloat(0.0f)).v, vi_t), vf_t), 0};
  t = select(t > x, t - 1.0f, t);
  t = from_bits(bits(t) | (bits(x) & std::int32_t(-0x7fffffff - 1)));
  return select(small, t, x);
}
BRDF_DETAIL_INLINE vfloat ceil(vfloat x) { return -floor(-x); }
BRDF_DETAIL_INLINE vfloat fract(vfloat x) { return x - floor(x); }
BRDF_DETAIL_INLINE vfloat inversesqrt(vfloat x) { return vfloat(1.0f) / sqrt(x); }
BRDF_DETAIL_INLINE vfloat min(vfloat a, vfloat b) { return select(b < a, b, a); }
BRDF_DETAIL_INLINE vfloat max(vfloat a, vfloat b) { return select(a < b, b, a); }
BRDF_DETAIL_INLINE vfloat clamp(vfloat x, vfloat lo, vfloat hi) {
  vfloat t = select(x < lo, lo, x);
  return select(hi < t, hi, t);
}
BRDF_DETAIL_INLINE vfloat saturate(vfloat x) { return select(x < 0.0f, vfloat(0.0f), select(x > 1.0f, vfloat(1.0f), x)); }
BRDF_DETAIL_INLINE vfloat mix(vfloat a, vfloat b, vfloat t) { return a * (1.0f - t) + b * t; }
BRDF_DETAIL_INLINE vfloat step(vfloat edge, vfloat x) { return select(x < edge, vfloat(0.0f), vfloat(1.0f)); }
BRDF_DETAIL_INLINE vfloat smoothstep(vfloat e0, vfloat e1, vfloat x) {
  vfloat t = saturate((x - e0) / (e1 - e0));
  return t * t * (3.0f - 2.0f * t);
}
BRDF_DETAIL_INLINE vfloat sign(vfloat x) {
  return select(x > 0.0f, vfloat(1.0f), select(x < 0.0f, vfloat(-1.0f), vfloat(0.0f)));
}
template <class R> BRDF_DETAIL_INLINE Vec3<R> select(vmask m, Vec3<R> a, Vec3<R> b) {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}
// The approximation helpers' bit operations (approx_exp2_N, approx_log2_N).
BRDF_DETAIL_INLINE vfloat pow2i(vfloat n) { return from_bits((vmask{BRDF_DETAIL_CONVERT(n.v, vi_t), 0} + 127) << 23); }
BRDF_DETAIL_INLINE vfloat split_exponent(vfloat x, vfloat &m) {
  vmask b = bits(x);
  m = from_bits((b & 0x7fffff) | 0x3f800000);
  return {BRDF_DETAIL_CONVERT(((b >> 23) - 127).v, vf_t), 0};
}

// ---- pow, exp, exp2, log, log2: double interiors, one rounding at the end.
// The tables and polynomials come from utils/make-pow-tables.py, which
// prints them with their error bounds: log2's q 2^-50.7 relative, exp2's
// p 2^-43.3 (fits at Chebyshev nodes, coefficients rounded to double).
inline constexpr double kLog2e = 0x1.71547652b82fep+0, kLn2 = 0x1.62e42fefa39efp-1;
inline constexpr double kInfinity = __builtin_huge_val(), kNaN = __builtin_nan("");
inline constexpr float kInfinityF = __builtin_huge_valf(), kNaNF = __builtin_nanf("");
// 2^x for any double x (NaN passes): x = n + f, |f| <= 1/2, 2^f = 1 + f p(f),
// 2^n through the bits.
BRDF_DETAIL_INLINE vdouble exp2_interior(vdouble x) {
  static constexpr double p[] = {
      0x1.62e42fefa39efp-1, 0x1.ebfbdff823cedp-3, 0x1.c6b08d7047e52p-5, 0x1.3b2ab7181b755p-7, 0x1.5d87fe86fe88ep-10,
      0x1.4308ac85aa947p-13, 0x1.ffcb9515a8016p-17, 0x1.63d136366db24p-20, 0x1.b63880a30e9ffp-24};
#if BRDF_DETAIL_LANES == 16
  // The clamp by vmaxpd/vminpd (NaN is their second operand's: it passes),
  // the rounding by vrndscalepd and 2^n by vscalefpd: a shorter dependency
  // chain than compares, blends, the rounding shift and the exponent bits.
  __m512d t = _mm512_mask_min_pd(_mm512_set1_pd(200.0), 0xff, _mm512_set1_pd(200.0),
                                 _mm512_mask_max_pd(_mm512_set1_pd(-200.0), 0xff, _mm512_set1_pd(-200.0), (__m512d)x.v));
  __m512d n = _mm512_maskz_roundscale_pd(0xff, t, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  vdouble f = {(vd_t)_mm512_sub_pd(t, n), 0};
  vdouble q = mul_add(f, polynomial(f, p), vdouble(1.0));
  return {(vd_t)_mm512_maskz_scalef_pd(0xff, (__m512d)q.v, n), 0};
#else
  x = select(x < -200.0, vdouble(-200.0), select(x > 200.0, vdouble(200.0), x)); // beyond float's range either way
  vlong n;
  vdouble f = x - round_to_integer(x, n);
  return mul_add(f, polynomial(f, p), vdouble(1.0)) * from_bits((n + 1023) << 52);
#endif
}
// log2 by a table of 16: a positive float x = 2^k z, z in [OFF, 2 OFF) with
// OFF = 0x3f330000 (about 0.699), found in the float's bits; the top four
// bits of z's mantissa above OFF pick the subinterval and its centre c,
// whose reciprocal has 24 bits, so r = z/c - 1 = z invc - 1 is exact with
// or without a fused multiply-add; the subinterval holding 1 has c = 1, so
// that log2 is exact at 1 and relative near it. |r| < 0.0297.
inline constexpr double kLog2InverseCentre[16] = {
    0x1.661ec80000000p+0, 0x1.571ed40000000p+0, 0x1.4953a00000000p+0, 0x1.3c995c0000000p+0, 0x1.30d1900000000p+0,
    0x1.25e2280000000p+0, 0x1.1bb4a40000000p+0, 0x1.1235900000000p+0, 0x1.0953f40000000p+0, 0x1.0000000000000p+0,
    0x1.e573ae0000000p-1, 0x1.ca4b320000000p-1, 0x1.b203660000000p-1, 0x1.9c2d160000000p-1, 0x1.886e600000000p-1,
    0x1.767dd00000000p-1};
inline constexpr double kLog2Centre[16] = {
    -0x1.efec674739402p-2, -0x1.b0b6804d30924p-2, -0x1.7418b4db0f9e4p-2, -0x1.39de961bbfc39p-2,
    -0x1.01d9bb7350ffbp-2, -0x1.97c1d4d0c206ap-3, -0x1.2f9e32a7954e4p-3, -0x1.960cd0c952063p-4,
    -0x1.a6f9d6f1d16afp-5, 0x0.0p+0, 0x1.3aa2ec545f082p-4, 0x1.476a94dd5b49dp-3, 0x1.e840b105841ecp-3,
    0x1.40645fdca7eb9p-2, 0x1.88e9c392b7fbbp-2, 0x1.ce0a42495459dp-2};
// table[index] in each lane, 0 <= index < 16: a two-register permute under
// AVX-512, a gather under AVX2, lane by lane elsewhere.
BRDF_DETAIL_INLINE vdouble lookup16(const double (&table)[16], vlong index) {
#if BRDF_DETAIL_LANES == 16
  return {(vd_t)_mm512_permutex2var_pd(_mm512_loadu_pd(table), (__m512i)index.v, _mm512_loadu_pd(table + 8)), 0};
#elif BRDF_DETAIL_LANES == 8 && defined(__AVX2__)
  return {(vd_t)_mm256_i64gather_pd(table, (__m256i)index.v, 8), 0};
#elif BRDF_DETAIL_LANES == 1
  return {table[index.v], 0};
#else
  vdouble r;
  for (std::size_t i = 0; i < kDoubleLanes; ++i)
    r.v[i] = table[index.v[i]];
  return r;
#endif
}
// x = 2^k z in float lanes, for x = abs(anything): a positive finite x,
// a denormal too (scaled by 2^23, its exponent taken 23 lower), gives the
// reduction above; 0, inf and NaN give finite values the callers replace.
struct Log2Reduction {
  vfloat z;
  vmask k, index;
};
BRDF_DETAIL_INLINE Log2Reduction log2_reduce(vfloat ax) {
  vmask ix = bits(ax);
  ix = select(ix < 0x00800000, bits(ax * 0x1p23f) - (23 << 23), ix);
  vmask t = ix - 0x3f330000;
  return {from_bits(ix - (t & ~std::int32_t(0x7fffff))), t >> 23, (t >> 19) & 15};
}
// log2 2^k z = k + log2 c + r q(r), on one half of the lanes.
template <bool High> BRDF_DETAIL_INLINE vdouble log2_interior(const Log2Reduction &x, std::bool_constant<High> h) {
  static constexpr double q[] = {
      0x1.71547652b82fbp+0, -0x1.71547652b82f8p-1, 0x1.ec709dc417acep-2, -0x1.7154765323b44p-2, 0x1.2776baae61918p-2,
      -0x1.ec708b14fb703p-3, 0x1.a6ab189652e04p-3, -0x1.71d96970bcaacp-3};
  vlong index = half_of<vlong>(x.index, h);
  vdouble r = mul_add(half_of<vdouble>(x.z, h), lookup16(kLog2InverseCentre, index), vdouble(-1.0));
  return (half_of<vdouble>(x.k, h) + lookup16(kLog2Centre, index)) + r * polynomial(r, q);
}
// log2 or ln, with C's special values: log 0 = -inf, log of a negative = NaN, log inf = inf.
BRDF_DETAIL_INLINE vfloat log_any(vfloat x, double scale) {
  Log2Reduction reduced = log2_reduce(abs(x));
  vfloat l = by_halves([&](auto h) BRDF_DETAIL_LAMBDA_INLINE { return log2_interior(reduced, h) * scale; });
  l = select(x == 0.0f, vfloat(-kInfinityF), l);
  l = select(x < 0.0f, vfloat(kNaNF), l);
  return select(x == kInfinityF || x != x, x, l);
}
BRDF_DETAIL_INLINE vfloat log2(vfloat x) { return log_any(x, 1.0); }
BRDF_DETAIL_INLINE vfloat log(vfloat x) { return log_any(x, kLn2); }
BRDF_DETAIL_INLINE vfloat exp2(vfloat x) {
  return by_halves([](vdouble d) BRDF_DETAIL_LAMBDA_INLINE { return exp2_interior(d); }, x);
}
BRDF_DETAIL_INLINE vfloat exp(vfloat x) {
  return by_halves([](vdouble d) BRDF_DETAIL_LAMBDA_INLINE { return exp2_interior(d * kLog2e); }, x);
}
// std::pow's values (C99 Annex F): 2^(y log2 abs(x)) in double where x is
// finite and non-zero, 0 or inf by the signs where x is 0 or inf (y log2
// abs(x) is +-inf or NaN and rounds away otherwise), then in float lanes:
// the sign of x for an odd integer y, NaN for a negative finite x and a
// non-integer y or for a NaN operand, and pow(x, 0) = pow(1, y) =
// pow(-1, +-inf) = 1.
//
// A whole exponent n that every lane shares (mostly a parameter: Blinn-Phong's
// c, Phong's shininess; constant exponents fold) takes x^n by squaring in
// double instead: at most 2 log2|n| + 1 roundings of 2^-53, and x^n's
// relative error grows n times a relative error in x, so the double value is
// within (|n| + 2 log2|n| + 2) 2^-53 of x^n, 2^-41 for |n| < 2^11, and the
// float within 0.5 + 2^-17 ulp; zeros, infinities, signs and NaN come out of
// the products as C99 gives them. A branch on a value that is the same in
// every lane and every block, so it predicts; the lanes stay branch-free.
inline constexpr float kLargestSquaredExponent = 2047.0f;
BRDF_DETAIL_INLINE bool shared_whole_exponent(vfloat y, int &n) {
#if BRDF_DETAIL_LANES == 1
  float first = y.v;
#else
  float first = y.v[0];
#if BRDF_DETAIL_LANES == 16
  if (_mm512_cmpneq_ps_mask((__m512)y.v, _mm512_set1_ps(first)) != 0)
    return false;
#else
  vmask same = y == vfloat(first);
  for (std::size_t i = 1; i < kLanes; ++i)
    if (same.v[i] == 0)
      return false;
#endif
#endif
  if (!(first >= -kLargestSquaredExponent && first <= kLargestSquaredExponent) || float(int(first)) != first)
    return false;
  n = int(first);
  return true;
}
BRDF_DETAIL_INLINE vfloat pow_by_squaring(vfloat x, int n) {
  return by_halves([n](vdouble base) BRDF_DETAIL_LAMBDA_INLINE {
    vdouble product(1.0);
    for (unsigned m = unsigned(n < 0 ? -n : n); m != 0; m >>= 1) {
      if (m & 1)
        product = product * base;
      if (m > 1)
        base = base * base;
    }
    return n < 0 ? vdouble(1.0) / product : product;
  }, x);
}
BRDF_DETAIL_INLINE vfloat pow(vfloat x, vfloat y) {
  int n;
  if (shared_whole_exponent(y, n))
    return pow_by_squaring(x, n);
  vfloat ax = abs(x), ay = abs(y);
  Log2Reduction reduced = log2_reduce(ax);
  vfloat magnitude = by_halves([&](auto h) BRDF_DETAIL_LAMBDA_INLINE {
    return exp2_interior(half_of<vdouble>(y, h) * log2_interior(reduced, h));
  });
  vmask infinite = ax == kInfinityF;
  magnitude = select(ax == 0.0f || infinite, select(infinite != (y < 0.0f), vfloat(kInfinityF), vfloat(0.0f)), magnitude);
  vmask small = ay < 0x1p24f; // floats from 2^24 on are even integers
  vmask whole = {BRDF_DETAIL_CONVERT(select(small, y, vfloat(0.0f)).v, vi_t), 0};
  vmask integral = !small || vfloat{BRDF_DETAIL_CONVERT(whole.v, vf_t), 0} == y;
  vmask odd = small && integral && ((whole & 1) != 0);
  magnitude = select(bits(x) < 0 && odd, -magnitude, magnitude); // x's sign bit: -0 and -inf too
  magnitude = select((x < 0.0f && x > -kInfinityF && !integral) || x != x || y != y, vfloat(kNaNF), magnitude);
  return select((ax == 1.0f && (x == 1.0f || ay == kInfinityF)) || y == 0.0f, vfloat(1.0f), magnitude);
}

// ---- sin, cos, tan: Payne-Hanek reduction by a table, double interiors.
// Row E - 1 holds (2^(E-150) 2/pi) mod 4 as hi + mid + lo, hi and mid of 29
// bits so that their products with a 24-bit mantissa are exact
// (utils/make-trig-reduction-table.py prints it).
inline constexpr double kTwoOverPiByExponent[254][3] = {
{0x1.45f306d000000p-150, 0x1.9391054000000p-179, 0x1.4fe13abe8fa9ap-208},
{0x1.45f306d000000p-149, 0x1.9391054000000p-178, 0x1.4fe13abe8fa9ap-207},
{0x1.45f306d000000p-148, 0x1.9391054000000p-177, 0x1.4fe13abe8fa9ap-206},
{0x1.45f306d000000p-147, 0x1.9391054000000p-176, 0x1.4fe13abe8fa9ap-205},
{0x1.45f306d000000p-146, 0x1.9391054000000p-175, 0x1.4fe13abe8fa9ap-204},
{0x1.45f306d000000p-145, 0x1.9391054000000p-174, 0x1.4fe13abe8fa9ap-203},
{0x1.45f306d000000p-144, 0x1.9391054000000p-173, 0x1.4fe13abe8fa9ap-202},
{0x1.45f306d000000p-143, 0x1.9391054000000p-172, 0x1.4fe13abe8fa9ap-201},
{0x1.45f306d000000p-142, 0x1.9391054000000p-171, 0x1.4fe13abe8fa9ap-200},
{0x1.45f306d000000p-141, 0x1.9391054000000p-170, 0x1.4fe13abe8fa9ap-199},
{0x1.45f306d000000p-140, 0x1.9391054000000p-169, 0x1.4fe13abe8fa9ap-198},
{0x1.45f306d000000p-139, 0x1.9391054000000p-168, 0x1.4fe13abe8fa9ap-197},
{0x1.45f306d000000p-138, 0x1.9391054000000p-167, 0x1.4fe13abe8fa9ap-196},
{0x1.45f306d000000p-137, 0x1.9391054000000p-166, 0x1.4fe13abe8fa9ap-195},
{0x1.45f306d000000p-136, 0x1.9391054000000p-165, 0x1.4fe13abe8fa9ap-194},
{0x1.45f306d000000p-135, 0x1.9391054000000p-164, 0x1.4fe13abe8fa9ap-193},
{0x1.45f306d000000p-134, 0x1.9391054000000p-163, 0x1.4fe13abe8fa9ap-192},
{0x1.45f306d000000p-133, 0x1.9391054000000p-162, 0x1.4fe13abe8fa9ap-191},
{0x1.45f306d000000p-132, 0x1.9391054000000p-161, 0x1.4fe13abe8fa9ap-190},
{0x1.45f306d000000p-131, 0x1.9391054000000p-160, 0x1.4fe13abe8fa9ap-189},
{0x1.45f306d000000p-130, 0x1.9391054000000p-159, 0x1.4fe13abe8fa9ap-188},
{0x1.45f306d000000p-129, 0x1.9391054000000p-158, 0x1.4fe13abe8fa9ap-187},
{0x1.45f306d000000p-128, 0x1.9391054000000p-157, 0x1.4fe13abe8fa9ap-186},
{0x1.45f306d000000p-127, 0x1.9391054000000p-156, 0x1.4fe13abe8fa9ap-185},
{0x1.45f306d000000p-126, 0x1.9391054000000p-155, 0x1.4fe13abe8fa9ap-184},
{0x1.45f306d000000p-125, 0x1.9391054000000p-154, 0x1.4fe13abe8fa9ap-183},
{0x1.45f306d000000p-124, 0x1.9391054000000p-153, 0x1.4fe13abe8fa9ap-182},
{0x1.45f306d000000p-123, 0x1.9391054000000p-152, 0x1.4fe13abe8fa9ap-181},
{0x1.45f306d000000p-122, 0x1.9391054000000p-151, 0x1.4fe13abe8fa9ap-180},
{0x1.45f306d000000p-121, 0x1.9391054000000p-150, 0x1.4fe13abe8fa9ap-179},
{0x1.45f306d000000p-120, 0x1.9391054000000p-149, 0x1.4fe13abe8fa9ap-178},
{0x1.45f306d000000p-119, 0x1.9391054000000p-148, 0x1.4fe13abe8fa9ap-177},
{0x1.45f306d000000p-118, 0x1.9391054000000p-147, 0x1.4fe13abe8fa9ap-176},
{0x1.45f306d000000p-117, 0x1.9391054000000p-146, 0x1.4fe13abe8fa9ap-175},
{0x1.45f306d000000p-116, 0x1.9391054000000p-145, 0x1.4fe13abe8fa9ap-174},
{0x1.45f306d000000p-115, 0x1.9391054000000p-144, 0x1.4fe13abe8fa9ap-173},
{0x1.45f306d000000p-114, 0x1.9391054000000p-143, 0x1.4fe13abe8fa9ap-172},
{0x1.45f306d000000p-113, 0x1.9391054000000p-142, 0x1.4fe13abe8fa9ap-171},
{0x1.45f306d000000p-112, 0x1.9391054000000p-141, 0x1.4fe13abe8fa9ap-170},
{0x1.45f306d000000p-111, 0x1.9391054000000p-140, 0x1.4fe13abe8fa9ap-169},
{0x1.45f306d000000p-110, 0x1.9391054000000p-139, 0x1.4fe13abe8fa9ap-168},
{0x1.45f306d000000p-109, 0x1.9391054000000p-138, 0x1.4fe13abe8fa9ap-167},
{0x1.45f306d000000p-108, 0x1.9391054000000p-137, 0x1.4fe13abe8fa9ap-166},
{0x1.45f306d000000p-107, 0x1.9391054000000p-136, 0x1.4fe13abe8fa9ap-165},
{0x1.45f306d000000p-106, 0x1.9391054000000p-135, 0x1.4fe13abe8fa9ap-164},
{0x1.45f306d000000p-105, 0x1.9391054000000p-134, 0x1.4fe13abe8fa9ap-163},
{0x1.45f306d000000p-104, 0x1.9391054000000p-133, 0x1.4fe13abe8fa9ap-162},
{0x1.45f306d000000p-103, 0x1.9391054000000p-132, 0x1.4fe13abe8fa9ap-161},
{0x1.45f306d000000p-102, 0x1.9391054000000p-131, 0x1.4fe13abe8fa9ap-160},
{0x1.45f306d000000p-101, 0x1.9391054000000p-130, 0x1.4fe13abe8fa9ap-159},
{0x1.45f306d000000p-100, 0x1.9391054000000p-129, 0x1.4fe13abe8fa9ap-158},
{0x1.45f306d000000p-99, 0x1.9391054000000p-128, 0x1.4fe13abe8fa9ap-157},
{0x1.45f306d000000p-98, 0x1.9391054000000p-127, 0x1.4fe13abe8fa9ap-156},
{0x1.45f306d000000p-97, 0x1.9391054000000p-126, 0x1.4fe13abe8fa9ap-155},
{0x1.45f306d000000p-96, 0x1.9391054000000p-125, 0x1.4fe13abe8fa9ap-154},
{0x1.45f306d000000p-95, 0x1.9391054000000p-124, 0x1.4fe13abe8fa9ap-153},
{0x1.45f306d000000p-94, 0x1.9391054000000p-123, 0x1.4fe13abe8fa9ap-152},
{0x1.45f306d000000p-93, 0x1.9391054000000p-122, 0x1.4fe13abe8fa9ap-151},
{0x1.45f306d000000p-92, 0x1.9391054000000p-121, 0x1.4fe13abe8fa9ap-150},
{0x1.45f306d000000p-91, 0x1.9391054000000p-120, 0x1.4fe13abe8fa9ap-149},
{0x1.45f306d000000p-90, 0x1.9391054000000p-119, 0x1.4fe13abe8fa9ap-148},
{0x1.45f306d000000p-89, 0x1.9391054000000p-118, 0x1.4fe13abe8fa9ap-147},
{0x1.45f306d000000p-88, 0x1.9391054000000p-117, 0x1.4fe13abe8fa9ap-146},
{0x1.45f306d000000p-87, 0x1.9391054000000p-116, 0x1.4fe13abe8fa9ap-145},
{0x1.45f306d000000p-86, 0x1.9391054000000p-115, 0x1.4fe13abe8fa9ap-144},
{0x1.45f306d000000p-85, 0x1.9391054000000p-114, 0x1.4fe13abe8fa9ap-143},
{0x1.45f306d000000p-84, 0x1.9391054000000p-113, 0x1.4fe13abe8fa9ap-142},
{0x1.45f306d000000p-83, 0x1.9391054000000p-112, 0x1.4fe13abe8fa9ap-141},
{0x1.45f306d000000p-82, 0x1.9391054000000p-111, 0x1.4fe13abe8fa9ap-140},
{0x1.45f306d000000p-81, 0x1.9391054000000p-110, 0x1.4fe13abe8fa9ap-139},
{0x1.45f306d000000p-80, 0x1.9391054000000p-109, 0x1.4fe13abe8fa9ap-138},
{0x1.45f306d000000p-79, 0x1.9391054000000p-108, 0x1.4fe13abe8fa9ap-137},
{0x1.45f306d000000p-78, 0x1.9391054000000p-107, 0x1.4fe13abe8fa9ap-136},
{0x1.45f306d000000p-77, 0x1.9391054000000p-106, 0x1.4fe13abe8fa9ap-135},
{0x1.45f306d000000p-76, 0x1.9391054000000p-105, 0x1.4fe13abe8fa9ap-134},
{0x1.45f306d000000p-75, 0x1.9391054000000p-104, 0x1.4fe13abe8fa9ap-133},
{0x1.45f306d000000p-74, 0x1.9391054000000p-103, 0x1.4fe13abe8fa9ap-132},
{0x1.45f306d000000p-73, 0x1.9391054000000p-102, 0x1.4fe13abe8fa9ap-131},
{0x1.45f306d000000p-72, 0x1.9391054000000p-101, 0x1.4fe13abe8fa9ap-130},
{0x1.45f306d000000p-71, 0x1.9391054000000p-100, 0x1.4fe13abe8fa9ap-129},
{0x1.45f306d000000p-70, 0x1.9391054000000p-99, 0x1.4fe13abe8fa9ap-128},
{0x1.45f306d000000p-69, 0x1.9391054000000p-98, 0x1.4fe13abe8fa9ap-127},
{0x1.45f306d000000p-68, 0x1.9391054000000p-97, 0x1.4fe13abe8fa9ap-126},
{0x1.45f306d000000p-67, 0x1.9391054000000p-96, 0x1.4fe13abe8fa9ap-125},
{0x1.45f306d000000p-66, 0x1.9391054000000p-95, 0x1.4fe13abe8fa9ap-124},
{0x1.45f306d000000p-65, 0x1.9391054000000p-94, 0x1.4fe13abe8fa9ap-123},
{0x1.45f306d000000p-64, 0x1.9391054000000p-93, 0x1.4fe13abe8fa9ap-122},
{0x1.45f306d000000p-63, 0x1.9391054000000p-92, 0x1.4fe13abe8fa9ap-121},
{0x1.45f306d000000p-62, 0x1.9391054000000p-91, 0x1.4fe13abe8fa9ap-120},
{0x1.45f306d000000p-61, 0x1.9391054000000p-90, 0x1.4fe13abe8fa9ap-119},
{0x1.45f306d000000p-60, 0x1.9391054000000p-89, 0x1.4fe13abe8fa9ap-118},
{0x1.45f306d000000p-59, 0x1.9391054000000p-88, 0x1.4fe13abe8fa9ap-117},
{0x1.45f306d000000p-58, 0x1.9391054000000p-87, 0x1.4fe13abe8fa9ap-116},
{0x1.45f306d000000p-57, 0x1.9391054000000p-86, 0x1.4fe13abe8fa9ap-115},
{0x1.45f306d000000p-56, 0x1.9391054000000p-85, 0x1.4fe13abe8fa9ap-114},
{0x1.45f306d000000p-55, 0x1.9391054000000p-84, 0x1.4fe13abe8fa9ap-113},
{0x1.45f306d000000p-54, 0x1.9391054000000p-83, 0x1.4fe13abe8fa9ap-112},
{0x1.45f306d000000p-53, 0x1.9391054000000p-82, 0x1.4fe13abe8fa9ap-111},
{0x1.45f306d000000p-52, 0x1.9391054000000p-81, 0x1.4fe13abe8fa9ap-110},
{0x1.45f306d000000p-51, 0x1.9391054000000p-80, 0x1.4fe13abe8fa9ap-109},
{0x1.45f306d000000p-50, 0x1.9391054000000p-79, 0x1.4fe13abe8fa9ap-108},
{0x1.45f306d000000p-49, 0x1.9391054000000p-78, 0x1.4fe13abe8fa9ap-107},
{0x1.45f306d000000p-48, 0x1.9391054000000p-77, 0x1.4fe13abe8fa9ap-106},
{0x1.45f306d000000p-47, 0x1.9391054000000p-76, 0x1.4fe13abe8fa9ap-105},
{0x1.45f306d000000p-46, 0x1.9391054000000p-75, 0x1.4fe13abe8fa9ap-104},
{0x1.45f306d000000p-45, 0x1.9391054000000p-74, 0x1.4fe13abe8fa9ap-103},
{0x1.45f306d000000p-44, 0x1.9391054000000p-73, 0x1.4fe13abe8fa9ap-102},
{0x1.45f306d000000p-43, 0x1.9391054000000p-72, 0x1.4fe13abe8fa9ap-101},
{0x1.45f306d000000p-42, 0x1.9391054000000p-71, 0x1.4fe13abe8fa9ap-100},
{0x1.45f306d000000p-41, 0x1.9391054000000p-70, 0x1.4fe13abe8fa9ap-99},
{0x1.45f306d000000p-40, 0x1.9391054000000p-69, 0x1.4fe13abe8fa9ap-98},
{0x1.45f306d000000p-39, 0x1.9391054000000p-68, 0x1.4fe13abe8fa9ap-97},
{0x1.45f306d000000p-38, 0x1.9391054000000p-67, 0x1.4fe13abe8fa9ap-96},
{0x1.45f306d000000p-37, 0x1.9391054000000p-66, 0x1.4fe13abe8fa9ap-95},
{0x1.45f306d000000p-36, 0x1.9391054000000p-65, 0x1.4fe13abe8fa9ap-94},
{0x1.45f306d000000p-35, 0x1.9391054000000p-64, 0x1.4fe13abe8fa9ap-93},
{0x1.45f306d000000p-34, 0x1.9391054000000p-63, 0x1.4fe13abe8fa9ap-92},
{0x1.45f306d000000p-33, 0x1.9391054000000p-62, 0x1.4fe13abe8fa9ap-91},
{0x1.45f306d000000p-32, 0x1.9391054000000p-61, 0x1.4fe13abe8fa9ap-90},
{0x1.45f306d000000p-31, 0x1.9391054000000p-60, 0x1.4fe13abe8fa9ap-89},
{0x1.45f306d000000p-30, 0x1.9391054000000p-59, 0x1.4fe13abe8fa9ap-88},
{0x1.45f306d000000p-29, 0x1.9391054000000p-58, 0x1.4fe13abe8fa9ap-87},
{0x1.45f306d000000p-28, 0x1.9391054000000p-57, 0x1.4fe13abe8fa9ap-86},
{0x1.45f306d000000p-27, 0x1.9391054000000p-56, 0x1.4fe13abe8fa9ap-85},
{0x1.45f306d000000p-26, 0x1.9391054000000p-55, 0x1.4fe13abe8fa9ap-84},
{0x1.45f306d000000p-25, 0x1.9391054000000p-54, 0x1.4fe13abe8fa9ap-83},
{0x1.45f306d000000p-24, 0x1.9391054000000p-53, 0x1.4fe13abe8fa9ap-82},
{0x1.45f306d000000p-23, 0x1.9391054000000p-52, 0x1.4fe13abe8fa9ap-81},
{0x1.45f306d000000p-22, 0x1.9391054000000p-51, 0x1.4fe13abe8fa9ap-80},
{0x1.45f306d000000p-21, 0x1.9391054000000p-50, 0x1.4fe13abe8fa9ap-79},
{0x1.45f306d000000p-20, 0x1.9391054000000p-49, 0x1.4fe13abe8fa9ap-78},
{0x1.45f306d000000p-19, 0x1.9391054000000p-48, 0x1.4fe13abe8fa9ap-77},
{0x1.45f306d000000p-18, 0x1.9391054000000p-47, 0x1.4fe13abe8fa9ap-76},
{0x1.45f306d000000p-17, 0x1.9391054000000p-46, 0x1.4fe13abe8fa9ap-75},
{0x1.45f306d000000p-16, 0x1.9391054000000p-45, 0x1.4fe13abe8fa9ap-74},
{0x1.45f306d000000p-15, 0x1.9391054000000p-44, 0x1.4fe13abe8fa9ap-73},
{0x1.45f306d000000p-14, 0x1.9391054000000p-43, 0x1.4fe13abe8fa9ap-72},
{0x1.45f306d000000p-13, 0x1.9391054000000p-42, 0x1.4fe13abe8fa9ap-71},
{0x1.45f306d000000p-12, 0x1.9391054000000p-41, 0x1.4fe13abe8fa9ap-70},
{0x1.45f306d000000p-11, 0x1.9391054000000p-40, 0x1.4fe13abe8fa9ap-69},
{0x1.45f306d000000p-10, 0x1.9391054000000p-39, 0x1.4fe13abe8fa9ap-68},
{0x1.45f306d000000p-9, 0x1.9391054000000p-38, 0x1.4fe13abe8fa9ap-67},
{0x1.45f306d000000p-8, 0x1.9391054000000p-37, 0x1.4fe13abe8fa9ap-66},
{0x1.45f306d000000p-7, 0x1.9391054000000p-36, 0x1.4fe13abe8fa9ap-65},
{0x1.45f306d000000p-6, 0x1.9391054000000p-35, 0x1.4fe13abe8fa9ap-64},
{0x1.45f306d000000p-5, 0x1.9391054000000p-34, 0x1.4fe13abe8fa9ap-63},
{0x1.45f306d000000p-4, 0x1.9391054000000p-33, 0x1.4fe13abe8fa9ap-62},
{0x1.45f306d000000p-3, 0x1.9391054000000p-32, 0x1.4fe13abe8fa9ap-61},
{0x1.45f306d000000p-2, 0x1.9391054000000p-31, 0x1.4fe13abe8fa9ap-60},
{0x1.45f306d000000p-1, 0x1.9391054000000p-30, 0x1.4fe13abe8fa9ap-59},
{0x1.45f306d000000p+0, 0x1.9391054000000p-29, 0x1.4fe13abe8fa9ap-58},
{0x1.45f306d000000p+1, 0x1.9391054000000p-28, 0x1.4fe13abe8fa9ap-57},
{0x1.17cc1b7000000p+0, 0x1.391054a000000p-31, 0x1.fc2757d1f534ep-61},
{0x1.17cc1b7000000p+1, 0x1.391054a000000p-30, 0x1.fc2757d1f534ep-60},
{0x1.7cc1b72000000p-2, 0x1.c882a53000000p-32, 0x1.f09d5f47d4d37p-61},
{0x1.7cc1b72000000p-1, 0x1.c882a53000000p-31, 0x1.f09d5f47d4d37p-60},
{0x1.7cc1b72000000p+0, 0x1.c882a53000000p-30, 0x1.f09d5f47d4d37p-59},
{0x1.7cc1b72000000p+1, 0x1.c882a53000000p-29, 0x1.f09d5f47d4d37p-58},
{0x1.f306dc9000000p+0, 0x1.91054a7000000p-29, 0x1.e13abe8fa9a6fp-58},
{0x1.f306dc9000000p+1, 0x1.91054a7000000p-28, 0x1.e13abe8fa9a6fp-57},
{0x1.e60db93000000p+1, 0x1.220a94f000000p-28, 0x1.c2757d1f534dep-57},
{0x1.cc1b727000000p+1, 0x1.1054a7f000000p-30, 0x1.3abe8fa9a6ee0p-63},
{0x1.9836e4e000000p+1, 0x1.1054a7f000000p-29, 0x1.3abe8fa9a6ee0p-62},
{0x1.306dc9c000000p+1, 0x1.1054a7f000000p-28, 0x1.3abe8fa9a6ee0p-61},
{0x1.836e4e4000000p-1, 0x1.054a7f0000000p-31, 0x1.3abe8fa9a6ee0p-60},
{0x1.836e4e4000000p+0, 0x1.054a7f0000000p-30, 0x1.3abe8fa9a6ee0p-59},
{0x1.836e4e4000000p+1, 0x1.054a7f0000000p-29, 0x1.3abe8fa9a6ee0p-58},
{0x1.06dc9c8000000p+1, 0x1.054a7f0000000p-28, 0x1.3abe8fa9a6ee0p-57},
{0x1.b727220000000p-4, 0x1.529fc27000000p-33, 0x1.5f47d4d377037p-63},
{0x1.b727220000000p-3, 0x1.529fc27000000p-32, 0x1.5f47d4d377037p-62},
{0x1.b727220000000p-2, 0x1.529fc27000000p-31, 0x1.5f47d4d377037p-61},
{0x1.b727220000000p-1, 0x1.529fc27000000p-30, 0x1.5f47d4d377037p-60},
{0x1.b727220000000p+0, 0x1.529fc27000000p-29, 0x1.5f47d4d377037p-59},
{0x1.b727220000000p+1, 0x1.529fc27000000p-28, 0x1.5f47d4d377037p-58},
{0x1.6e4e441000000p+1, 0x1.4a7f09d000000p-29, 0x1.7d1f534ddc0dbp-59},
{0x1.b939105000000p+0, 0x1.29fc275000000p-30, 0x1.f47d4d377036ep-60},
{0x1.b939105000000p+1, 0x1.29fc275000000p-29, 0x1.f47d4d377036ep-59},
{0x1.727220a000000p+1, 0x1.29fc275000000p-28, 0x1.f47d4d377036ep-58},
{0x1.c9c882a000000p+0, 0x1.4fe13ab000000p-30, 0x1.d1f534ddc0db6p-59},
{0x1.c9c882a000000p+1, 0x1.4fe13ab000000p-29, 0x1.d1f534ddc0db6p-58},
{0x1.9391054000000p+1, 0x1.4fe13ab000000p-28, 0x1.d1f534ddc0db6p-57},
{0x1.27220a9000000p+1, 0x1.3f84eaf000000p-29, 0x1.47d4d377036d9p-58},
{0x1.391054a000000p-1, 0x1.fc2757d000000p-31, 0x1.f534ddc0db629p-63},
{0x1.391054a000000p+0, 0x1.fc2757d000000p-30, 0x1.f534ddc0db629p-62},
{0x1.391054a000000p+1, 0x1.fc2757d000000p-29, 0x1.f534ddc0db629p-61},
{0x1.c882a53000000p-1, 0x1.f09d5f4000000p-30, 0x1.f534ddc0db629p-60},
{0x1.c882a53000000p+0, 0x1.f09d5f4000000p-29, 0x1.f534ddc0db629p-59},
{0x1.c882a53000000p+1, 0x1.f09d5f4000000p-28, 0x1.f534ddc0db629p-58},
{0x1.91054a7000000p+1, 0x1.e13abe8000000p-28, 0x1.f534ddc0db629p-57},
{0x1.220a94f000000p+1, 0x1.c2757d1000000p-28, 0x1.ea69bb81b6c53p-57},
{0x1.1054a7f000000p-1, 0x1.3abe8fa000000p-34, 0x1.34ddc0db6295ap-63},
{0x1.1054a7f000000p+0, 0x1.3abe8fa000000p-33, 0x1.34ddc0db6295ap-62},
{0x1.1054a7f000000p+1, 0x1.3abe8fa000000p-32, 0x1.34ddc0db6295ap-61},
{0x1.054a7f0000000p-2, 0x1.3abe8fa000000p-31, 0x1.34ddc0db6295ap-60},
{0x1.054a7f0000000p-1, 0x1.3abe8fa000000p-30, 0x1.34ddc0db6295ap-59},
{0x1.054a7f0000000p+0, 0x1.3abe8fa000000p-29, 0x1.34ddc0db6295ap-58},
{0x1.054a7f0000000p+1, 0x1.3abe8fa000000p-28, 0x1.34ddc0db6295ap-57},
{0x1.529fc27000000p-4, 0x1.5f47d4d000000p-34, 0x1.bb81b6c52b328p-65},
{0x1.529fc27000000p-3, 0x1.5f47d4d000000p-33, 0x1.bb81b6c52b328p-64},
{0x1.529fc27000000p-2, 0x1.5f47d4d000000p-32, 0x1.bb81b6c52b328p-63},
{0x1.529fc27000000p-1, 0x1.5f47d4d000000p-31, 0x1.bb81b6c52b328p-62},
{0x1.529fc27000000p+0, 0x1.5f47d4d000000p-30, 0x1.bb81b6c52b328p-61},
{0x1.529fc27000000p+1, 0x1.5f47d4d000000p-29, 0x1.bb81b6c52b328p-60},
{0x1.4a7f09d000000p+0, 0x1.7d1f534000000p-30, 0x1.bb81b6c52b328p-59},
{0x1.4a7f09d000000p+1, 0x1.7d1f534000000p-29, 0x1.bb81b6c52b328p-58},
{0x1.29fc275000000p+0, 0x1.f47d4d3000000p-30, 0x1.dc0db6295993cp-60},
{0x1.29fc275000000p+1, 0x1.f47d4d3000000p-29, 0x1.dc0db6295993cp-59},
{0x1.4fe13ab000000p-1, 0x1.d1f534d000000p-30, 0x1.b81b6c52b3279p-59},
{0x1.4fe13ab000000p+0, 0x1.d1f534d000000p-29, 0x1.b81b6c52b3279p-58},
{0x1.4fe13ab000000p+1, 0x1.d1f534d000000p-28, 0x1.b81b6c52b3279p-57},
{0x1.3f84eaf000000p+0, 0x1.47d4d37000000p-29, 0x1.c0db6295993c4p-59},
{0x1.3f84eaf000000p+1, 0x1.47d4d37000000p-28, 0x1.c0db6295993c4p-58},
{0x1.fc2757d000000p-1, 0x1.f534ddc000000p-33, 0x1.b6c52b3278872p-66},
{0x1.fc2757d000000p+0, 0x1.f534ddc000000p-32, 0x1.b6c52b3278872p-65},
{0x1.fc2757d000000p+1, 0x1.f534ddc000000p-31, 0x1.b6c52b3278872p-64},
{0x1.f84eafa000000p+1, 0x1.f534ddc000000p-30, 0x1.b6c52b3278872p-63},
{0x1.f09d5f4000000p+1, 0x1.f534ddc000000p-29, 0x1.b6c52b3278872p-62},
{0x1.e13abe8000000p+1, 0x1.f534ddc000000p-28, 0x1.b6c52b3278872p-61},
{0x1.c2757d1000000p+1, 0x1.ea69bb8000000p-28, 0x1.b6c52b3278872p-60},
{0x1.84eafa3000000p+1, 0x1.d4d3770000000p-28, 0x1.b6c52b3278872p-59},
{0x1.09d5f47000000p+1, 0x1.a9a6ee0000000p-28, 0x1.b6c52b3278872p-58},
{0x1.3abe8fa000000p-3, 0x1.34ddc0d000000p-32, 0x1.6c52b32788721p-61},
{0x1.3abe8fa000000p-2, 0x1.34ddc0d000000p-31, 0x1.6c52b32788721p-60},
{0x1.3abe8fa000000p-1, 0x1.34ddc0d000000p-30, 0x1.6c52b32788721p-59},
{0x1.3abe8fa000000p+0, 0x1.34ddc0d000000p-29, 0x1.6c52b32788721p-58},
{0x1.3abe8fa000000p+1, 0x1.34ddc0d000000p-28, 0x1.6c52b32788721p-57},
{0x1.d5f47d4000000p-1, 0x1.a6ee06d000000p-30, 0x1.6295993c43904p-59},
{0x1.d5f47d4000000p+0, 0x1.a6ee06d000000p-29, 0x1.6295993c43904p-58},
{0x1.d5f47d4000000p+1, 0x1.a6ee06d000000p-28, 0x1.6295993c43904p-57},
{0x1.abe8fa9000000p+1, 0x1.4ddc0db000000p-28, 0x1.8a5664f10e410p-58},
{0x1.57d1f53000000p+1, 0x1.377036d000000p-29, 0x1.14acc9e21c821p-58},
{0x1.5f47d4d000000p+0, 0x1.bb81b6c000000p-31, 0x1.4acc9e21c8210p-61},
{0x1.5f47d4d000000p+1, 0x1.bb81b6c000000p-30, 0x1.4acc9e21c8210p-60},
{0x1.7d1f534000000p+0, 0x1.bb81b6c000000p-29, 0x1.4acc9e21c8210p-59},
{0x1.7d1f534000000p+1, 0x1.bb81b6c000000p-28, 0x1.4acc9e21c8210p-58},
{0x1.f47d4d3000000p+0, 0x1.dc0db62000000p-30, 0x1.2b32788720840p-59},
{0x1.f47d4d3000000p+1, 0x1.dc0db62000000p-29, 0x1.2b32788720840p-58},
{0x1.e8fa9a6000000p+1, 0x1.dc0db62000000p-28, 0x1.2b32788720840p-57},
{0x1.d1f534d000000p+1, 0x1.b81b6c5000000p-28, 0x1.5993c439041fep-59},
{0x1.a3ea69b000000p+1, 0x1.7036d8a000000p-28, 0x1.5993c439041fep-58},
{0x1.47d4d37000000p+1, 0x1.c0db629000000p-29, 0x1.664f10e4107f9p-59},
{0x1.1f534dd000000p+0, 0x1.81b6c52000000p-29, 0x1.664f10e4107f9p-58},
{0x1.1f534dd000000p+1, 0x1.81b6c52000000p-28, 0x1.664f10e4107f9p-57},
{0x1.f534ddc000000p-2, 0x1.b6c52b3000000p-35, 0x1.3c439041fe516p-66},
{0x1.f534ddc000000p-1, 0x1.b6c52b3000000p-34, 0x1.3c439041fe516p-65},
{0x1.f534ddc000000p+0, 0x1.b6c52b3000000p-33, 0x1.3c439041fe516p-64},
{0x1.f534ddc000000p+1, 0x1.b6c52b3000000p-32, 0x1.3c439041fe516p-63},
{0x1.ea69bb8000000p+1, 0x1.b6c52b3000000p-31, 0x1.3c439041fe516p-62},
{0x1.d4d3770000000p+1, 0x1.b6c52b3000000p-30, 0x1.3c439041fe516p-61},
{0x1.a9a6ee0000000p+1, 0x1.b6c52b3000000p-29, 0x1.3c439041fe516p-60},
{0x1.534ddc0000000p+1, 0x1.b6c52b3000000p-28, 0x1.3c439041fe516p-59},
{0x1.4d37703000000p+0, 0x1.b629599000000p-30, 0x1.e21c820ff28b2p-61},
{0x1.4d37703000000p+1, 0x1.b629599000000p-29, 0x1.e21c820ff28b2p-60},
{0x1.34ddc0d000000p+0, 0x1.6c52b32000000p-29, 0x1.e21c820ff28b2p-59}
};
// |x| = (quadrant + r 2/pi) pi/2 modulo 2 pi, |r| <= pi/4 (a little more
// at worst), r with a relative error near 2^-53 even beside a multiple of pi/2.
// x is a float widened: |x| = m 2^(E-150) with m a whole number below 2^24
// and E its float exponent field (1 for a subnormal; an infinity or NaN
// gives garbage that the caller replaces).
BRDF_DETAIL_INLINE vdouble reduce_quadrant(vdouble x, vlong &quadrant) {
  vdouble ax = abs(x);
  vlong exponent = (bits(ax) >> 52) - 896; // 1023 - 127
  exponent = select(exponent < std::int64_t(1), vlong(1), exponent);
  vdouble m = ax * from_bits((vlong(150 + 1023) - exponent) << 52); // exact: a power of two
  vlong row = exponent - 1;
  row = select(row > std::int64_t(253), vlong(253), row);
  vdouble hi, mid, lo;
#if BRDF_DETAIL_LANES > 1
  hi = mid = lo = vdouble(0.0);
  for (std::size_t i = 0; i < kDoubleLanes; ++i) {
    hi.v[i] = kTwoOverPiByExponent[row.v[i]][0];
    mid.v[i] = kTwoOverPiByExponent[row.v[i]][1];
    lo.v[i] = kTwoOverPiByExponent[row.v[i]][2];
  }
#else
  hi = kTwoOverPiByExponent[row.v][0];
  mid = kTwoOverPiByExponent[row.v][1];
  lo = kTwoOverPiByExponent[row.v][2];
#endif
  vlong ignored;
  vdouble a = m * hi;                              // exact
  a = a - 4.0 * round_to_integer(a * 0.25, ignored); // exact, in [-2, 2]
  vdouble c = m * mid;                             // exact
  vdouble s = a + c, t = s - a, error = (a - (s - t)) + (c - t); // Knuth's two-sum
  vlong k;
  s = s - round_to_integer(s, k);                  // exact
  quadrant = k & 3;
  vdouble y = s + (error + m * lo);
  return y * 0x1.921fb54442d18p+0 + y * 0x1.1a62633145c07p-54; // y pi/2
}
BRDF_DETAIL_INLINE void sin_cos_interior(vdouble r, vdouble &s, vdouble &c) { // Taylor, |r| <= 0.8: 1e-17
  static constexpr double sc[] = {0x1.0000000000000p+0, -0x1.5555555555555p-3, 0x1.1111111111111p-7,
                                  -0x1.a01a01a01a01ap-13, 0x1.71de3a556c734p-19, -0x1.ae64567f544e4p-26,
                                  0x1.6124613a86d09p-33, -0x1.ae7f3e733b81fp-41};
  static constexpr double cc[] = {0x1.0000000000000p+0, -0x1.0000000000000p-1, 0x1.5555555555555p-5,
                                  -0x1.6c16c16c16c17p-10, 0x1.a01a01a01a01ap-16, -0x1.27e4fb7789f5cp-22,
                                  0x1.1eed8eff8d898p-29, -0x1.93974a8c07c9dp-37, 0x1.ae7f3e733b81fp-45};
  vdouble z = r * r;
  s = r * polynomial(z, sc);
  c = polynomial(z, cc);
}
// NaN where x is infinite or NaN, else value.
BRDF_DETAIL_INLINE vdouble finite_or_nan(vdouble x, vdouble value) {
  return select(abs(x) == kInfinity || is_nan(x), vdouble(kNaN), value);
}
// Of quadrant q, sin(|x|) = (q odd ? cos r : sin r), negated for q in {2, 3}.
BRDF_DETAIL_INLINE vdouble sin_interior(vdouble x) {
  vlong q;
  vdouble s, c;
  sin_cos_interior(reduce_quadrant(x, q), s, c);
  vdouble v = select((q & 1) != 0, c, s);
  v = select((q & 2) != 0, -v, v);
  return finite_or_nan(x, select(sign_bit_set(x), -v, v)); // sin is odd
}
BRDF_DETAIL_INLINE vdouble cos_interior(vdouble x) { // cos(|x|) of quadrant q: q odd ? -+sin r : cos r
  vlong q;
  vdouble s, c;
  sin_cos_interior(reduce_quadrant(x, q), s, c);
  vdouble v = select((q & 1) != 0, s, c);
  return finite_or_nan(x, select(((q + 1) & 2) != 0, -v, v));
}
BRDF_DETAIL_INLINE vdouble tan_interior(vdouble x) {
  vlong q;
  vdouble s, c;
  sin_cos_interior(reduce_quadrant(x, q), s, c);
  vdouble v = select((q & 1) != 0, -c / s, s / c);
  return finite_or_nan(x, select(sign_bit_set(x), -v, v)); // tan is odd
}
BRDF_DETAIL_INLINE vfloat sin(vfloat x) {
  return by_halves([](vdouble d) BRDF_DETAIL_LAMBDA_INLINE { return sin_interior(d); }, x);
}
BRDF_DETAIL_INLINE vfloat cos(vfloat x) {
  return by_halves([](vdouble d) BRDF_DETAIL_LAMBDA_INLINE { return cos_interior(d); }, x);
}
BRDF_DETAIL_INLINE vfloat tan(vfloat x) {
  return by_halves([](vdouble d) BRDF_DETAIL_LAMBDA_INLINE { return tan_interior(d); }, x);
}

// ---- atan, atan2, asin, acos: one double interior.
inline constexpr double kPi = 0x1.921fb54442d18p+1, kHalfPi = 0x1.921fb54442d18p+0;
// atan t for t in [0, inf] (NaN passes): t > 1 by pi/2 - atan(1/t), then
// u > tan(pi/12) by pi/6 + atan((u sqrt3 - 1)/(u + sqrt3)), then the Taylor
// series to w^23 on |w| <= 0.268 (truncation 2e-15).
BRDF_DETAIL_INLINE vdouble atan_interior(vdouble t) {
  static constexpr double c[] = {0x1.0000000000000p+0, -0x1.5555555555555p-2, 0x1.999999999999ap-3,
                                 -0x1.2492492492492p-3, 0x1.c71c71c71c71cp-4, -0x1.745d1745d1746p-4,
                                 0x1.3b13b13b13b14p-4, -0x1.1111111111111p-4, 0x1.e1e1e1e1e1e1ep-5,
                                 -0x1.af286bca1af28p-5, 0x1.8618618618618p-5, -0x1.642c8590b2164p-5};
  constexpr double sqrt3 = 0x1.bb67ae8584caap+0;
  vdmask inverted = t > 1.0;
  vdouble u = select(inverted, 1.0 / t, t);
  vdmask shifted = u > 0x1.126145e9ecd56p-2;
  vdouble w = select(shifted, (u * sqrt3 - 1.0) / (u + sqrt3), u);
  vdouble a = w * polynomial(w * w, c);
  a = select(shifted, a + 0x1.0c152382d7366p-1, a);
  return select(inverted, kHalfPi - a, a);
}
// atan2 with C's special values (signed zeros, infinities): the angle of
// (x, y) from atan(min/max) and the octant.
BRDF_DETAIL_INLINE vdouble atan2_interior(vdouble y, vdouble x) {
  vdouble ax = abs(x), ay = abs(y);
  vdmask steep = ay > ax;
  vdouble low = select(steep, ax, ay), high = select(steep, ay, ax);
  vdouble t = select(high == 0.0, vdouble(0.0), select(low == kInfinity, vdouble(1.0), low / high));
  vdouble a = atan_interior(t);
  a = select(steep, kHalfPi - a, a);
  a = select(sign_bit_set(x), kPi - a, a);
  return select(is_nan(x) || is_nan(y), x + y, copysign(a, y));
}
BRDF_DETAIL_INLINE vfloat atan(vfloat x) {
  return by_halves([](vdouble d) BRDF_DETAIL_LAMBDA_INLINE { return copysign(atan_interior(abs(d)), d); }, x);
}
BRDF_DETAIL_INLINE vfloat atan2(vfloat y, vfloat x) {
  return by_halves([](vdouble a, vdouble b) BRDF_DETAIL_LAMBDA_INLINE { return atan2_interior(a, b); }, y, x);
}
// asin x = atan2(x, sqrt(1 - x^2)), acos x = atan2(sqrt(1 - x^2), x); 1 - x^2
// as (1 - x)(1 + x), exact to a rounding, and NaN beyond [-1, 1].
BRDF_DETAIL_INLINE vdouble cosine_of_arcsine(vdouble x) { return sqrt((1.0 - x) * (1.0 + x)); }
BRDF_DETAIL_INLINE vfloat asin(vfloat x) {
  return by_halves([](vdouble d) BRDF_DETAIL_LAMBDA_INLINE { return atan2_interior(d, cosine_of_arcsine(d)); }, x);
}
BRDF_DETAIL_INLINE vfloat acos(vfloat x) {
  return by_halves([](vdouble d) BRDF_DETAIL_LAMBDA_INLINE { return atan2_interior(cosine_of_arcsine(d), d); }, x);
}

// ---- The drivers of eval_batch (xyz triples) and eval_batch_soa (one
// array per component). Full blocks of kLanes evaluations load and store
// whole vectors; xyz triples are taken apart and put back together by
// shuffles (two per vector), not lane by lane. The short last block is
// copied into triples padded with the normal direction (0, 0, 1) and runs
// as a full vector, so no lane is ever uninitialised and there is no
// scalar path.
#if BRDF_DETAIL_LANES > 1
// Lane i of the result takes element Index::at(i) of a (below kLanes) or
// b (from kLanes on).
template <class Index, std::size_t... I>
BRDF_DETAIL_INLINE vf_t shuffle(vf_t a, vf_t b, std::index_sequence<I...>) {
  return __builtin_shufflevector(a, b, Index::at(I)...);
}
// Component C of the triples in a, b, c: element 3i + C of the three,
// first from a and b, then from c where 3i + C reaches 2 kLanes.
template <int C> struct FromAB {
  static constexpr int at(std::size_t i) { return 3 * i + C < 2 * kLanes ? int(3 * i + C) : 0; }
};
template <int C> struct FromC {
  static constexpr int at(std::size_t i) { return 3 * i + C < 2 * kLanes ? int(i) : int(kLanes + 3 * i + C - 2 * kLanes); }
};
// Vector V of the triples (x, y, z): element j is component g % 3 of lane
// g / 3, g = V kLanes + j; x and y first, then z.
template <int V> struct FromXY {
  static constexpr int at(std::size_t j) {
    std::size_t g = V * kLanes + j;
    return g % 3 == 0 ? int(g / 3) : g % 3 == 1 ? int(kLanes + g / 3) : 0;
  }
};
template <int V> struct FromZ {
  static constexpr int at(std::size_t j) {
    std::size_t g = V * kLanes + j;
    return g % 3 == 2 ? int(kLanes + g / 3) : int(j);
  }
};
#endif
BRDF_DETAIL_INLINE vfloat load_lanes(const float *v) {
  vfloat r;
  std::memcpy(&r.v, v, sizeof r.v);
  return r;
}
BRDF_DETAIL_INLINE void store_lanes(vfloat x, float *v) { std::memcpy(v, &x.v, sizeof x.v); }
// kLanes xyz triples from 3 kLanes consecutive floats, and back.
BRDF_DETAIL_INLINE Vec3<vfloat> load_triples(const float *v) {
#if BRDF_DETAIL_LANES > 1
  vf_t a = load_lanes(v).v, b = load_lanes(v + kLanes).v, c = load_lanes(v + 2 * kLanes).v;
  constexpr auto lanes = std::make_index_sequence<kLanes>();
  return {{shuffle<FromC<0>>(shuffle<FromAB<0>>(a, b, lanes), c, lanes), 0},
          {shuffle<FromC<1>>(shuffle<FromAB<1>>(a, b, lanes), c, lanes), 0},
          {shuffle<FromC<2>>(shuffle<FromAB<2>>(a, b, lanes), c, lanes), 0}};
#else
  return {v[0], v[1], v[2]};
#endif
}
BRDF_DETAIL_INLINE void store_triples(const Vec3<vfloat> &t, float *v) {
#if BRDF_DETAIL_LANES > 1
  constexpr auto lanes = std::make_index_sequence<kLanes>();
  store_lanes({shuffle<FromZ<0>>(shuffle<FromXY<0>>(t.x.v, t.y.v, lanes), t.z.v, lanes), 0}, v);
  store_lanes({shuffle<FromZ<1>>(shuffle<FromXY<1>>(t.x.v, t.y.v, lanes), t.z.v, lanes), 0}, v + kLanes);
  store_lanes({shuffle<FromZ<2>>(shuffle<FromXY<2>>(t.x.v, t.y.v, lanes), t.z.v, lanes), 0}, v + 2 * kLanes);
#else
  v[0] = t.x.v;
  v[1] = t.y.v;
  v[2] = t.z.v;
#endif
}
// Denormals flushed for the duration of a batch (x86: MXCSR's flush-to-zero
// and denormals-are-zero), as GLSL, HLSL and WGSL allow GPUs to and as
// renderers set: on Intel cores every vector operation with a denormal
// operand or result costs a microcode assist, about half of Ward's and
// normalized Blinn-Phong's eval_batch time where their exp and pow
// underflow. The caller's mode comes back on return, with any exception
// flags raised meanwhile. BRDF_BATCH_KEEP_DENORMALS keeps IEEE's gradual
// underflow (and the assists).
struct FlushDenormals {
#if !defined(BRDF_BATCH_KEEP_DENORMALS) && (defined(__SSE__) || defined(_M_X64))
  unsigned saved = _mm_getcsr();
  FlushDenormals() {
    _mm_setcsr(saved | 0x8040);
    fence();
  }
  ~FlushDenormals() {
    fence();
    _mm_setcsr(saved | (_mm_getcsr() & 0x3f));
  }
  // Compilers move floating-point arithmetic across a mode change (they
  // model no floating-point environment); a memory fence keeps every
  // operation on a loaded direction between the two.
  static void fence() {
#if defined(__GNUC__)
    __asm__ __volatile__("" ::: "memory");
#endif
  }
#else
  FlushDenormals() {}
#endif
  FlushDenormals(const FlushDenormals &) = delete;
  FlushDenormals &operator=(const FlushDenormals &) = delete;
};

// Triples is true for eval_batch: wi[0], wo[0] and rgb[0] point at xyz
// triples (wi[1], wi[2] are unused); false for eval_batch_soa.
// Out of line, so that the caller's arithmetic is not scheduled into the
// flushed region nor shared with it (compilers move and merge
// floating-point operations across a mode change).
inline constexpr std::size_t kBlocksPerIteration = 4;
// GCC does not schedule instructions before register allocation on x86
// unless asked, so the blocks' chains stay one after the other in the
// code, and the core's scheduler fills with one chain's waiting
// operations (Ward's eval_batch took 1.52 ns an evaluation with four
// blocks, 1.02 ns scheduled); Clang's machine scheduler interleaves them
// anyway. Scheduling keeps every operation and its operands, so the
// values do not change.
#if defined(__GNUC__) && !defined(__clang__) && !defined(BRDF_BATCH_NO_SCHEDULING)
#define BRDF_DETAIL_BATCH_DRIVER __attribute__((noinline, optimize("schedule-insns", "sched-pressure")))
#else
#define BRDF_DETAIL_BATCH_DRIVER BRDF_DETAIL_NOINLINE
#endif
template <auto Shade, bool Triples, class P>
BRDF_DETAIL_BATCH_DRIVER void batch(std::size_t n, const float *const wi[3], const float *const wo[3], const P &p,
                              float *const rgb[3]) {
  auto load = [](const float *const v[3], std::size_t k) -> Vec3<vfloat> {
    if constexpr (Triples)
      return load_triples(v[0] + 3 * k);
    else
      return {load_lanes(v[0] + k), load_lanes(v[1] + k), load_lanes(v[2] + k)};
  };
  // A local copy: the stores to rgb could alias p, which would make the
  // compiler reload the parameters and redo what depends on them only
  // (GGX's kd / pi, three divisions) in every iteration.
  const P params = p;
  FlushDenormals flushed;
  auto store = [&](const Vec3<vfloat> &value, std::size_t k) BRDF_DETAIL_LAMBDA_INLINE {
    if constexpr (Triples) {
      store_triples(value, rgb[0] + 3 * k);
    } else {
      store_lanes(value.x, rgb[0] + k);
      store_lanes(value.y, rgb[1] + k);
      store_lanes(value.z, rgb[2] + k);
    }
  };
  std::size_t k = 0;
  // Four blocks an iteration (kBlocksPerIteration): a BRDF's evaluation is
  // one long dependency chain (a pow is about 80 cycles of latency), longer
  // than the core's out-of-order window reaches past, so the compiler
  // interleaves four.
  static_assert(kBlocksPerIteration == 4, "the loop below writes out four blocks");
  for (; n - k >= kBlocksPerIteration * kLanes; k += kBlocksPerIteration * kLanes) {
    Vec3<vfloat> a = Shade(load(wi, k), load(wo, k), params);
    Vec3<vfloat> b = Shade(load(wi, k + kLanes), load(wo, k + kLanes), params);
    Vec3<vfloat> c = Shade(load(wi, k + 2 * kLanes), load(wo, k + 2 * kLanes), params);
    Vec3<vfloat> d = Shade(load(wi, k + 3 * kLanes), load(wo, k + 3 * kLanes), params);
    store(a, k);
    store(b, k + kLanes);
    store(c, k + 2 * kLanes);
    store(d, k + 3 * kLanes);
  }
  for (; n - k >= kLanes; k += kLanes)
    store(Shade(load(wi, k), load(wo, k), params), k);
  if (k == n)
    return;
  float in[2][3 * kLanes], out[3 * kLanes];
  for (std::size_t i = 0; i < 3 * kLanes; ++i)
    in[0][i] = in[1][i] = i % 3 == 2 ? 1.0f : 0.0f;
  for (std::size_t i = 0; k + i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      in[0][3 * i + c] = Triples ? wi[0][3 * (k + i) + c] : wi[c][k + i];
      in[1][3 * i + c] = Triples ? wo[0][3 * (k + i) + c] : wo[c][k + i];
    }
  store_triples(Shade(load_triples(in[0]), load_triples(in[1]), params), out);
  for (std::size_t i = 0; k + i < n; ++i)
    for (int c = 0; c < 3; ++c)
      (Triples ? rgb[0][3 * (k + i) + c] : rgb[c][k + i]) = out[3 * i + c];
}
