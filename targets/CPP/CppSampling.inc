// Importance sampling of the lobes brdfc recognised in a formula
// (docs/sampling.md): each lobe's standard routine and its density, and the
// one-sample mixture over the lobes. Standard library only (<cmath>). The
// reference sampler (lib/Sampling) compiles this very text, so brdf-eval
// --sample and a generated header's sample() agree.
//
// Directions are in the local shading frame (N = +z), unit length, and
// point away from the surface: wo toward the observer, wi toward the light.
// Every density is per unit solid angle of wi.

// The lobe kinds, as the reflection names them (brdf/LobeAnalysis.h).
enum : int { kLobeCosine = 0, kLobeGGX = 1, kLobeBeckmann = 2, kLobeBlinnPhong = 3, kLobePhong = 4 };

// One component of the mixture: its kind, the parameter its routine takes
// (GGX and Beckmann: alpha; Blinn-Phong and Phong: the exponent) and its
// selection probability (an albedo estimate until mixture_normalise).
template <class Real> struct SamplingLobe {
  int kind;
  Real parameter;
  Real probability;
};

template <class Real> constexpr Real sampling_pi() { return Real(3.14159265358979323846264338327950288L); }

// Two unit vectors that make (t, b, n) an orthonormal frame (Duff et al.
// 2017, "Building an Orthonormal Basis, Revisited").
template <class Real> void sampling_frame(const Real n[3], Real t[3], Real b[3]) {
  const Real s = std::copysign(Real(1), n[2]);
  const Real a = Real(-1) / (s + n[2]);
  const Real c = n[0] * n[1] * a;
  t[0] = Real(1) + s * n[0] * n[0] * a;
  t[1] = s * c;
  t[2] = -s * n[0];
  b[0] = c;
  b[1] = s + n[1] * n[1] * a;
  b[2] = -n[1];
}

// The direction at polar angle acos(cos_theta) and azimuth phi around n.
template <class Real> void sampling_around(const Real n[3], Real cos_theta, Real phi, Real out[3]) {
  Real t[3], b[3];
  sampling_frame(n, t, b);
  const Real sin_theta = std::sqrt(std::max(Real(0), Real(1) - cos_theta * cos_theta));
  const Real x = sin_theta * std::cos(phi), y = sin_theta * std::sin(phi);
  for (int k = 0; k < 3; ++k)
    out[k] = x * t[k] + y * b[k] + cos_theta * n[k];
}

// wo mirrored about the normal h: 2 (wo.h) h - wo.
template <class Real> void sampling_reflect(const Real wo[3], const Real h[3], Real wi[3]) {
  const Real d = Real(2) * (wo[0] * h[0] + wo[1] * h[1] + wo[2] * h[2]);
  for (int k = 0; k < 3; ++k)
    wi[k] = d * h[k] - wo[k];
}

// The half vector of wi and wo; false where wi = -wo.
template <class Real> bool sampling_half(const Real wi[3], const Real wo[3], Real h[3]) {
  Real s[3] = {wi[0] + wo[0], wi[1] + wo[1], wi[2] + wo[2]};
  const Real len2 = s[0] * s[0] + s[1] * s[1] + s[2] * s[2];
  if (!(len2 > Real(0)))
    return false;
  const Real inv = Real(1) / std::sqrt(len2);
  for (int k = 0; k < 3; ++k)
    h[k] = s[k] * inv;
  return true;
}

// The normalised distributions of normals (integral of D cos over the
// hemisphere = 1), at cos_theta = N.h > 0.
template <class Real> Real sampling_ggx_d(Real c, Real alpha) {
  const Real a2 = alpha * alpha, d = c * c * (a2 - Real(1)) + Real(1);
  return a2 / (sampling_pi<Real>() * d * d);
}
template <class Real> Real sampling_ggx_g1(Real c, Real alpha) {
  const Real a2 = alpha * alpha;
  return Real(2) * c / (c + std::sqrt(a2 + (Real(1) - a2) * c * c));
}
template <class Real> Real sampling_beckmann_d(Real c, Real alpha) {
  const Real c2 = c * c, a2 = alpha * alpha;
  return std::exp((c2 - Real(1)) / (a2 * c2)) / (sampling_pi<Real>() * a2 * c2 * c2);
}
template <class Real> Real sampling_power_d(Real c, Real e) {
  return (e + Real(2)) / (Real(2) * sampling_pi<Real>()) * std::pow(c, e);
}

// The parameters a routine accepts: a recognised lobe's parameter comes
// from the formula, and a formula may drive it outside the family's domain.
template <class Real> Real sampling_parameter(int kind, Real x) {
  if (!(x == x))
    return x;
  if (kind == kLobeGGX || kind == kLobeBeckmann)
    return std::min(std::max(std::fabs(x), Real(1e-4)), Real(1e4));
  return std::min(std::max(x, Real(0)), Real(1e6));
}

// The density of lobe `kind` at wi, for wo above the surface; 0 for wi
// below it.
template <class Real> Real lobe_pdf(int kind, Real parameter, const Real wi[3], const Real wo[3]) {
  if (!(wi[2] > Real(0)) || !(wo[2] > Real(0)))
    return Real(0);
  if (kind == kLobeCosine)
    return wi[2] / sampling_pi<Real>();
  if (kind == kLobePhong) {
    const Real c = -wi[0] * wo[0] - wi[1] * wo[1] + wi[2] * wo[2]; // wi . mirror(wo)
    if (!(c > Real(0)))
      return Real(0);
    return (parameter + Real(1)) / (Real(2) * sampling_pi<Real>()) * std::pow(c, parameter);
  }
  Real h[3];
  if (!sampling_half(wi, wo, h) || !(h[2] > Real(0)))
    return Real(0);
  const Real oh = wo[0] * h[0] + wo[1] * h[1] + wo[2] * h[2];
  if (!(oh > Real(0)))
    return Real(0);
  if (kind == kLobeGGX) // visible normals: G1(wo) D(h) (wo.h) / wo.z, times the reflection's 1 / (4 wo.h)
    return sampling_ggx_g1(wo[2], parameter) * sampling_ggx_d(h[2], parameter) / (Real(4) * wo[2]);
  const Real d = kind == kLobeBeckmann ? sampling_beckmann_d(h[2], parameter) : sampling_power_d(h[2], parameter);
  return d * h[2] / (Real(4) * oh);
}

// A direction from lobe `kind` for (u1, u2) in [0, 1)^2; it may lie below
// the surface (lobe_pdf gives it density 0).
template <class Real> void lobe_sample(int kind, Real parameter, Real u1, Real u2, const Real wo[3], Real wi[3]) {
  const Real phi = Real(2) * sampling_pi<Real>() * u2;
  if (kind == kLobeCosine) { // Malley: a uniform disc point lifted to the hemisphere
    const Real r = std::sqrt(u1);
    wi[0] = r * std::cos(phi);
    wi[1] = r * std::sin(phi);
    wi[2] = std::sqrt(std::max(Real(0), Real(1) - u1));
    return;
  }
  if (kind == kLobePhong) {
    const Real mirror[3] = {-wo[0], -wo[1], wo[2]};
    sampling_around(mirror, std::pow(u1, Real(1) / (parameter + Real(1))), phi, wi);
    return;
  }
  const Real n[3] = {Real(0), Real(0), Real(1)};
  Real h[3];
  if (kind == kLobeGGX) { // Heitz 2018, "Sampling the GGX Distribution of Visible Normals"
    const Real a = parameter;
    Real v[3] = {a * wo[0], a * wo[1], wo[2]};
    const Real vlen = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (Real &x : v)
      x /= vlen;
    const Real lensq = v[0] * v[0] + v[1] * v[1];
    Real t1[3] = {Real(1), Real(0), Real(0)};
    if (lensq > Real(0)) {
      const Real inv = Real(1) / std::sqrt(lensq);
      t1[0] = -v[1] * inv;
      t1[1] = v[0] * inv;
    }
    const Real t2[3] = {v[1] * t1[2] - v[2] * t1[1], v[2] * t1[0] - v[0] * t1[2], v[0] * t1[1] - v[1] * t1[0]};
    const Real r = std::sqrt(u1);
    const Real p1 = r * std::cos(phi);
    Real p2 = r * std::sin(phi);
    const Real s = Real(0.5) * (Real(1) + v[2]);
    p2 = (Real(1) - s) * std::sqrt(std::max(Real(0), Real(1) - p1 * p1)) + s * p2;
    const Real pz = std::sqrt(std::max(Real(0), Real(1) - p1 * p1 - p2 * p2));
    Real m[3];
    for (int k = 0; k < 3; ++k)
      m[k] = p1 * t1[k] + p2 * t2[k] + pz * v[k];
    h[0] = a * m[0];
    h[1] = a * m[1];
    h[2] = std::max(Real(0), m[2]);
    const Real hlen = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
    for (Real &x : h)
      x /= hlen;
  } else {
    Real cos_theta;
    if (kind == kLobeBeckmann) { // D cos: tan^2 theta = -alpha^2 log(1 - u1)
      const Real t2 = -parameter * parameter * std::log1p(-u1);
      cos_theta = Real(1) / std::sqrt(Real(1) + t2);
    } else { // (e + 2) / (2 pi) cos^(e + 1)
      cos_theta = std::pow(u1, Real(1) / (parameter + Real(2)));
    }
    sampling_around(n, cos_theta, phi, h);
  }
  sampling_reflect(wo, h, wi);
}

// Where a lobe's value is largest for wo: the mirror direction for the
// glossy lobes, the normal for the cosine one. A one-sample estimate of a
// term's albedo taken there (lobe_estimate) weighs the lobes.
template <class Real> void lobe_mode(int kind, const Real wo[3], Real mode[3]) {
  if (kind == kLobeCosine) {
    mode[0] = mode[1] = Real(0);
    mode[2] = Real(1);
    return;
  }
  mode[0] = -wo[0];
  mode[1] = -wo[1];
  mode[2] = wo[2];
}
// term (the luminance of the lobe's terms at the mode) times the cosine,
// over the lobe's density there: exact for a term the lobe matches.
// (A formula that holds the cosine already, @cosine, is not multiplied by it.)
template <class Real>
Real lobe_estimate(Real term, int kind, Real parameter, const Real mode[3], const Real wo[3], bool cosine_included) {
  const Real density = lobe_pdf(kind, parameter, mode, wo);
  const Real e = (cosine_included ? term : term * mode[2]) / density;
  return density > Real(0) && e > Real(0) && e < std::numeric_limits<Real>::infinity() ? e : Real(0);
}

// The share of a glossy lobe's probability given to the cosine lobe:
// min(1, 1 / q^2), q the lobe's peak density over the cosine's (1 / pi),
// read from its parameter at normal incidence: 1 / (4 alpha^2) for GGX and
// Beckmann (D(1) / 4), (n + 2) / 8 for Blinn-Phong, (n + 1) / 2 for Phong.
// A lobe no more peaked than the cosine (q <= 1: alpha >= 0.5) gains
// nothing over it and sends directions below the surface, where the cosine
// sends none, so the cosine takes it all; a sharp lobe (alpha 0.05: q =
// 100) keeps nearly all of its share.
template <class Real> Real lobe_defensive_share(int kind, Real parameter) {
  Real q;
  switch (kind) {
  case kLobeGGX:
  case kLobeBeckmann: q = Real(1) / (Real(4) * parameter * parameter); break;
  case kLobeBlinnPhong: q = (parameter + Real(2)) / Real(8); break;
  case kLobePhong: q = (parameter + Real(1)) / Real(2); break;
  default: return Real(0);
  }
  return q > Real(1) ? Real(1) / (q * q) : Real(1);
}

// Rec. 709 luminance, as the language's luminance(c).
template <class Real> Real sampling_luminance(Real r, Real g, Real b) {
  return Real(0.2126) * r + Real(0.7152) * g + Real(0.0722) * b;
}

// One lobe of the mixture at wo, before mixture_normalise: `parameter` as
// the formula gives it, `term` the luminance of the lobe's summands at its
// mode (lobe_mode).
template <class Real>
SamplingLobe<Real> lobe_at(int kind, Real parameter, Real term, const Real mode[3], const Real wo[3],
                           bool cosine_included) {
  return {kind, parameter,
          lobe_estimate(term, kind, sampling_parameter(kind, parameter), mode, wo, cosine_included)};
}

// Estimates to probabilities, then the glossy lobes' defensive shares moved
// to the first lobe, the cosine one (every plan has it). Where no estimate is positive (wo below the
// surface, a black BRDF) every lobe gets the same share; for wo below the
// surface only the cosine lobes are used, the others being undefined there.
template <class Real> void mixture_normalise(SamplingLobe<Real> *lobes, int count, const Real wo[3]) {
  Real total = Real(0);
  for (int k = 0; k < count; ++k) {
    SamplingLobe<Real> &l = lobes[k];
    l.parameter = sampling_parameter(l.kind, l.parameter);
    if (!(l.parameter == l.parameter) || !(l.probability > Real(0)) || !(wo[2] > Real(0)))
      l.probability = Real(0);
    total += l.probability;
  }
  if (total > Real(0)) {
    for (int k = 0; k < count; ++k)
      lobes[k].probability /= total;
    for (int k = 1; k < count; ++k) {
      const Real moved = lobes[k].probability * lobe_defensive_share(lobes[k].kind, lobes[k].parameter);
      lobes[k].probability -= moved;
      lobes[0].probability += moved;
    }
    return;
  }
  int usable = 0;
  for (int k = 0; k < count; ++k)
    usable += lobes[k].kind == kLobeCosine || lobes[k].parameter == lobes[k].parameter;
  for (int k = 0; k < count; ++k)
    lobes[k].probability = lobes[k].kind == kLobeCosine || lobes[k].parameter == lobes[k].parameter
                               ? Real(1) / Real(usable)
                               : Real(0);
}

// The mixture's density: the lobes' densities weighted by their
// probabilities (the balance heuristic of one-sample MIS).
template <class Real>
Real mixture_pdf(const SamplingLobe<Real> *lobes, int count, const Real wi[3], const Real wo[3]) {
  if (!(wi[2] > Real(0)))
    return Real(0);
  if (!(wo[2] > Real(0))) // only the cosine lobes sample there
    return wi[2] / sampling_pi<Real>();
  Real sum = Real(0);
  for (int k = 0; k < count; ++k)
    if (lobes[k].probability > Real(0))
      sum += lobes[k].probability * lobe_pdf(lobes[k].kind, lobes[k].parameter, wi, wo);
  return sum;
}

// One direction: u1 picks the lobe and is stretched back to [0, 1) for the
// lobe's own use.
template <class Real>
void mixture_sample(const SamplingLobe<Real> *lobes, int count, Real u1, Real u2, const Real wo[3], Real wi[3]) {
  if (!(wo[2] > Real(0))) {
    lobe_sample(kLobeCosine, Real(0), u1, u2, wo, wi);
    return;
  }
  int chosen = -1;
  Real below = Real(0), sum = Real(0); // below: the probabilities before the chosen lobe
  for (int k = 0; k < count; ++k) {
    if (!(lobes[k].probability > Real(0)))
      continue;
    chosen = k;
    below = sum;
    sum += lobes[k].probability;
    if (u1 < sum)
      break;
  }
  if (chosen < 0) {
    lobe_sample(kLobeCosine, Real(0), u1, u2, wo, wi);
    return;
  }
  const Real largest = Real(1) - std::numeric_limits<Real>::epsilon();
  const Real u = std::min(std::max((u1 - below) / lobes[chosen].probability, Real(0)), largest);
  lobe_sample(lobes[chosen].kind, lobes[chosen].parameter, u, u2, wo, wi);
}
