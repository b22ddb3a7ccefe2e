#include "CppBatchEmission.h"
#include "CppBatchRuntimeText.h"
#include <cctype>

namespace brdf {

const char *cppBatchIncludes() { return kCppBatchIncludes; }
const char *cppPrelude() { return kCppPrelude; }
const char *cppBatchRuntime() { return kCppBatchRuntime; }
const char *cppSampling() { return kCppSampling; }
const char *cppRuntimeVersion() { return kCppRuntimeVersion; }

namespace {
// Whether the body reads a parameter (`p.name`): a program may declare
// parameters that its result does not depend on.
bool refersToParameters(const std::string &body) {
  for (size_t at = body.find("p."); at != std::string::npos; at = body.find("p.", at + 1)) {
    char before = at ? body[at - 1] : ' ';
    if (!(std::isalnum(static_cast<unsigned char>(before)) || before == '_'))
      return true;
  }
  return false;
}
} // namespace

std::string cppDirectionFunction(const std::string &name, const std::string &body, const std::vector<bool> &printed,
                                 const std::string &extraParameters) {
  auto uses = [&](Builtin b) { return printed[unsigned(b)]; };
  std::string out = "template <class Real>\nBRDF_DETAIL_INLINE Vec3<Real> " + name +
                    "(const Vec3<Real> &I, const Vec3<Real> &O, const Params &p" + extraParameters + ") {\n";
  // V3 names the vector type of the locals and the frame's constants below.
  if (body.find("V3") != std::string::npos || uses(Builtin::N) || uses(Builtin::H) || uses(Builtin::R) ||
      uses(Builtin::T) || uses(Builtin::B))
    out += "  using V3 = Vec3<Real>;\n";
  if (!uses(Builtin::I) && !uses(Builtin::H) && !uses(Builtin::R))
    out += "  (void)I;\n";
  if (!uses(Builtin::O) && !uses(Builtin::H))
    out += "  (void)O;\n";
  if (!refersToParameters(body))
    out += "  (void)p;\n";
  if (uses(Builtin::N))
    out += "  const V3 N(Real(0), Real(0), Real(1));\n";
  if (uses(Builtin::H))
    out += "  const V3 H = normalize(I + O);\n";
  if (uses(Builtin::R))
    out += "  const V3 R(-I.x, -I.y, Real(2) * I.z - I.z); // 2 (N.I) N - I\n";
  if (uses(Builtin::T))
    out += "  const V3 T(Real(1), Real(0), Real(0));\n";
  if (uses(Builtin::B))
    out += "  const V3 B(Real(0), Real(1), Real(0));\n";
  return out + body + "}\n";
}

std::string cppEntryPoints(const std::string &body, const std::vector<bool> &printed) {
  std::string out = "namespace detail {\n\n"
                    "// The BRDF for Real = float, double or vfloat (BRDF_DETAIL_LANES evaluations).\n" +
                    cppDirectionFunction("shade", body, printed) + "\n} // namespace detail\n\n";
  out += "template <class Real>\nvoid eval(const Real wi[3], const Real wo[3], const Params &p, Real rgb[3]) {\n"
         "  const detail::Vec3<Real> value =\n"
         "      detail::shade<Real>({wi[0], wi[1], wi[2]}, {wo[0], wo[1], wo[2]}, p);\n"
         "  rgb[0] = value.x;\n  rgb[1] = value.y;\n  rgb[2] = value.z;\n}\n\n";
  out += "// n evaluations, BRDF_DETAIL_LANES at a time: arrays of xyz triples.\n"
         "inline void eval_batch(std::size_t n, const float *wi, const float *wo, const Params &p, float *rgb) {\n"
         "  const float *const wiXyz[3] = {wi, nullptr, nullptr}, *const woXyz[3] = {wo, nullptr, nullptr};\n"
         "  float *const rgbXyz[3] = {rgb, nullptr, nullptr};\n"
         "  detail::batch<detail::shade<detail::vfloat>, true>(n, wiXyz, woXyz, p, rgbXyz);\n}\n\n"
         "// The same on structure-of-arrays: wi[0][k], wi[1][k], wi[2][k] are the x, y, z\n"
         "// of direction k, and rgb[c][k] receives channel c.\n"
         "inline void eval_batch_soa(std::size_t n, const float *const wi[3], const float *const wo[3], const Params &p,\n"
         "                           float *const rgb[3]) {\n"
         "  detail::batch<detail::shade<detail::vfloat>, false>(n, wi, wo, p, rgb);\n}\n\n";
  return out;
}

} // namespace brdf
