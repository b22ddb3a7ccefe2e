// The scalar half of brdfc's C++ runtime (standard library only): a small
// vec3 and the language's functions with the interpreter's exact
// definitions, so eval<double> reproduces brdf-eval.
template <class Real> struct Vec3 {
  Real x, y, z;
  Vec3() = default;
  constexpr Vec3(Real a, Real b, Real c) : x(a), y(b), z(c) {}
  constexpr explicit Vec3(Real s) : x(s), y(s), z(s) {}
};

#define BRDF_DETAIL_BINARY_OPERATOR(OP)                                                              \
  template <class R> constexpr Vec3<R> operator OP(Vec3<R> a, Vec3<R> b) {                            \
    return {a.x OP b.x, a.y OP b.y, a.z OP b.z};                                                     \
  }                                                                                                  \
  template <class R> constexpr Vec3<R> operator OP(Vec3<R> a, R b) { return {a.x OP b, a.y OP b, a.z OP b}; } \
  template <class R> constexpr Vec3<R> operator OP(R a, Vec3<R> b) { return {a OP b.x, a OP b.y, a OP b.z}; }
BRDF_DETAIL_BINARY_OPERATOR(+)
BRDF_DETAIL_BINARY_OPERATOR(-)
BRDF_DETAIL_BINARY_OPERATOR(*)
BRDF_DETAIL_BINARY_OPERATOR(/)
#undef BRDF_DETAIL_BINARY_OPERATOR
template <class R> constexpr Vec3<R> operator-(Vec3<R> a) { return {-a.x, -a.y, -a.z}; }

// Scalar definitions as the reference interpreter has them (GLSL's),
// then each lifted component-wise to Vec3.
template <class R> R select(bool c, R a, R b) { return c ? a : b; }
template <class R> R min(R a, R b) { return b < a ? b : a; }
template <class R> R max(R a, R b) { return a < b ? b : a; }
template <class R> R clamp(R x, R lo, R hi) { R t = x < lo ? lo : x; return hi < t ? hi : t; }
template <class R> R saturate(R x) { return x < R(0) ? R(0) : x > R(1) ? R(1) : x; }
template <class R> R mix(R a, R b, R t) { return a * (R(1) - t) + b * t; }
template <class R> R step(R edge, R x) { return x < edge ? R(0) : R(1); }
template <class R> R smoothstep(R e0, R e1, R x) {
  R t = (x - e0) / (e1 - e0);
  t = t < R(0) ? R(0) : t > R(1) ? R(1) : t;
  return t * t * (R(3) - R(2) * t);
}
template <class R> R sign(R x) { return x > R(0) ? R(1) : x < R(0) ? R(-1) : R(0); }
template <class R> R fract(R x) { return x - std::floor(x); }
// The square root as one instruction where the target has it as an
// intrinsic (x86's SSE2): std::sqrt may set errno, so without
// -fno-math-errno compilers keep a compare and a call into libm beside the
// instruction, which costs registers and scheduling around every sqrt
// (Oren-Nayar's four: eval<float> 6.9 -> 5.8 ns under clang++ 14). IEEE's
// square root is correctly rounded, so the value is std::sqrt's; a
// negative input gives NaN without setting errno.
#if defined(__SSE2__) || defined(_M_X64)
inline float sqrt(float x) { return _mm_cvtss_f32(_mm_sqrt_ss(_mm_set_ss(x))); }
inline double sqrt(double x) { return _mm_cvtsd_f64(_mm_sqrt_sd(_mm_setzero_pd(), _mm_set_sd(x))); }
#endif
template <class R> R sqrt(R x) { return std::sqrt(x); }
template <class R> R inversesqrt(R x) { return R(1) / sqrt(x); }
template <class R> R pow(R a, R b) { return std::pow(a, b); }
template <class R> R atan2(R y, R x) { return std::atan2(y, x); }
#define BRDF_DETAIL_STD(NAME) template <class R> R NAME(R x) { return std::NAME(x); }
BRDF_DETAIL_STD(sin) BRDF_DETAIL_STD(cos) BRDF_DETAIL_STD(tan) BRDF_DETAIL_STD(asin) BRDF_DETAIL_STD(acos)
BRDF_DETAIL_STD(atan) BRDF_DETAIL_STD(exp) BRDF_DETAIL_STD(log) BRDF_DETAIL_STD(exp2) BRDF_DETAIL_STD(log2)
BRDF_DETAIL_STD(floor) BRDF_DETAIL_STD(ceil)
#undef BRDF_DETAIL_STD
template <class R> R abs(R x) { return std::fabs(x); }

#define BRDF_DETAIL_LIFT1(NAME) \
  template <class R> Vec3<R> NAME(Vec3<R> a) { return {NAME(a.x), NAME(a.y), NAME(a.z)}; }
#define BRDF_DETAIL_LIFT2(NAME) \
  template <class R> Vec3<R> NAME(Vec3<R> a, Vec3<R> b) { return {NAME(a.x, b.x), NAME(a.y, b.y), NAME(a.z, b.z)}; }
#define BRDF_DETAIL_LIFT3(NAME)                                            \
  template <class R> Vec3<R> NAME(Vec3<R> a, Vec3<R> b, Vec3<R> c) {       \
    return {NAME(a.x, b.x, c.x), NAME(a.y, b.y, c.y), NAME(a.z, b.z, c.z)}; \
  }
BRDF_DETAIL_LIFT1(sin) BRDF_DETAIL_LIFT1(cos) BRDF_DETAIL_LIFT1(tan) BRDF_DETAIL_LIFT1(asin)
BRDF_DETAIL_LIFT1(acos) BRDF_DETAIL_LIFT1(atan) BRDF_DETAIL_LIFT1(exp) BRDF_DETAIL_LIFT1(log)
BRDF_DETAIL_LIFT1(exp2) BRDF_DETAIL_LIFT1(log2) BRDF_DETAIL_LIFT1(sqrt) BRDF_DETAIL_LIFT1(floor)
BRDF_DETAIL_LIFT1(ceil) BRDF_DETAIL_LIFT1(abs) BRDF_DETAIL_LIFT1(sign) BRDF_DETAIL_LIFT1(fract)
BRDF_DETAIL_LIFT1(saturate) BRDF_DETAIL_LIFT1(inversesqrt)
BRDF_DETAIL_LIFT2(min) BRDF_DETAIL_LIFT2(max) BRDF_DETAIL_LIFT2(pow) BRDF_DETAIL_LIFT2(atan2) BRDF_DETAIL_LIFT2(step)
BRDF_DETAIL_LIFT3(clamp) BRDF_DETAIL_LIFT3(mix) BRDF_DETAIL_LIFT3(smoothstep)
#undef BRDF_DETAIL_LIFT1
#undef BRDF_DETAIL_LIFT2
#undef BRDF_DETAIL_LIFT3

template <class R> R dot(Vec3<R> a, Vec3<R> b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class R> R length(Vec3<R> a) { return sqrt(dot(a, a)); }
// One division, not three: the components times the length's reciprocal
// (within 1.5 ulp of a / |a|; 1 / |a| cannot overflow, since a nonzero
// |a| is at least the square root of the least subnormal).
template <class R> Vec3<R> normalize(Vec3<R> a) {
  R r = R(1) / length(a);
  return {a.x * r, a.y * r, a.z * r};
}
template <class R> Vec3<R> cross(Vec3<R> a, Vec3<R> b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class R> Vec3<R> reflect(Vec3<R> v, Vec3<R> n) { R d = R(2) * dot(n, v); return {v.x - d * n.x, v.y - d * n.y, v.z - d * n.z}; }
// Schlick's approximation, the language's meaning of fresnel(f0, c).
template <class R> R fresnel(R f0, R c) { return f0 + (R(1) - f0) * pow(R(1) - c, R(5)); }
template <class R> Vec3<R> fresnel(Vec3<R> f0, R c) {
  R m = pow(R(1) - c, R(5));
  return {f0.x + (R(1) - f0.x) * m, f0.y + (R(1) - f0.y) * m, f0.z + (R(1) - f0.z) * m};
}
template <class R> Vec3<R> load(const double (&c)[3]) { return {R(c[0]), R(c[1]), R(c[2])}; }
