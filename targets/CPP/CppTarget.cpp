// C++ backend for CPU evaluation: one self-contained header (standard
// library only) declaring, in namespace brdf::<name>, struct Params, the
// template eval<Real>(wi, wo, params, rgb), eval_batch for arrays of float
// triples, and set_param by source name; the contract is
// docs/targets/cpp.md.
#include "CLikeEmitter.h"
#include "brdf/JsonText.h"
#include "CppBatchEmission.h"
#include "CppOperations.h"
#include "Reflection.h"
#include "TargetSupport.h"
#include "brdf/Approximations.h"
#include "brdf/Derivative.h"
#include "brdf/Expansions.h"
#include "brdf/Identifier.h"
#include "brdf/LobeAnalysis.h"
#include <fmt/format.h>
#include "brdf/NumberFormat.h"
#include "brdf/Target.h"
#include <algorithm>
#include <cmath>
#include <set>
#include <string_view>

namespace brdf {

const OperationTable &cppOperations() {
  static const OperationSpelling rows[] = {
#include "CppOperations.def"
  };
  static const OperationTable table(rows);
  return table;
}

namespace {

class CppEmitter final : public CLikeEmitter {
public:
  CppEmitter() : CLikeEmitter(cppOperations()) {}

protected:
  std::string typeName(Type t) const override { return t == Type::Float ? "Real" : "V3"; }
  // Names a local may not take: the keywords, and the names eval and the
  // header use around the body.
  bool isReserved(const std::string &name) const override {
    static const std::set<std::string> words = {"std", "detail", "Real", "V3", "p", "wi", "wo", "rgb", "value",
                                                "n", "k", "eval", "eval_batch", "set_param", "Params",
                                                "I", "O", "N", "H", "R", "T", "B"};
    return isKeyword(name) || isMacro(name) || words.count(name) != 0;
  }
  std::string floatLiteral(double value) const override {
    if (std::isinf(value))
      return std::string(value < 0 ? "-" : "") + "Real(std::numeric_limits<float>::infinity())";
    if (std::isnan(value))
      return "Real(std::numeric_limits<float>::quiet_NaN())";
    // A double literal, converted: exact for Real = double.
    return "Real(" + formatShortest(value) + ")";
  }
  std::string splat(const std::string &scalar) const override { return "V3(" + scalar + ")"; }
  // The header works in the local shading frame: T, B, N are +x, +y, +z.
  std::optional<unsigned> frameAxis(Builtin b) const override {
    if (b == Builtin::T || b == Builtin::B || b == Builtin::N)
      return b == Builtin::T ? 0u : b == Builtin::B ? 1u : 2u;
    return std::nullopt;
  }
  std::string makeVector(const std::string &x, const std::string &y, const std::string &z) const override {
    return "V3(" + x + ", " + y + ", " + z + ")";
  }
  std::string boolToFloat(const std::string &condition) const override { return "Real(" + condition + ")"; }
  // std::pow is the language's pow, negative bases included.
  bool powNeedsNonNegativeBase() const override { return false; }
  // Params members carry the source names: they are only ever read as
  // p.NAME, so no local can clash with them. Only a C++ keyword, or a macro
  // of the headers the file includes, moves aside.
  std::string parameterName(const std::string &sourceName) const override {
    std::string s = asciiIdentifier(sourceName);
    while (isKeyword(s) || isMacro(s))
      s += "_";
    return s;
  }

  // One body serves eval<Real> and the vector lanes: a select is a call
  // of detail::select(c, t, f) (both sides are values without effects).
  bool hasConditionalOperator() const override { return false; }
  std::string selectText(const std::string &condition, const std::string &ifTrue,
                         const std::string &ifFalse) const override {
    return "detail::select(" + condition + ", " + ifTrue + ", " + ifFalse + ")";
  }

private:
  // The macros of the header's own includes (CppReservedMacros.inc), plus
  // those of the C library a program may pull in first.
  static bool isMacro(const std::string &name) {
    // Views into constant data, copied into the set by a loop: a
    // std::set<std::string> built from a 2 400-string initializer list
    // is one enormous function, which clang -O2 with the sanitizers took
    // over 25 minutes to compile.
    static constexpr std::string_view kMacros[] = {
#include "CppReservedMacros.inc"
        "NULL", "EOF", "errno", "assert", "offsetof", "math_errhandling"};
    static const std::set<std::string_view> macros(std::begin(kMacros), std::end(kMacros));
    return macros.count(name) != 0;
  }
  static bool isKeyword(const std::string &name) {
    static const std::set<std::string> keywords = {
        "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case", "catch",
        "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval", "constexpr",
        "constinit", "const_cast", "continue", "co_await", "co_return", "co_yield", "decltype", "default", "delete",
        "do", "double", "dynamic_cast", "else", "enum", "explicit", "export", "extern", "false", "float", "for",
        "friend", "goto", "if", "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq",
        "nullptr", "operator", "or", "or_eq", "private", "protected", "public", "register", "reinterpret_cast",
        "requires", "return", "short", "signed", "sizeof", "static", "static_assert", "static_cast", "struct",
        "switch", "template", "this", "thread_local", "throw", "true", "try", "typedef", "typeid", "typename",
        "union", "unsigned", "using", "virtual", "void", "volatile", "wchar_t", "while", "xor", "xor_eq"};
    return keywords.count(name) != 0;
  }
};

// The polynomial helpers of the approximations the program uses, printed
// from include/brdf/Approximations.h: branch-free, no libm call that sets
// errno, so a loop over them vectorises without -ffast-math. The scale by
// 2^n and the split into mantissa and exponent go through the bits.
std::string approximationHelpers(const Function &f) {
  std::set<std::pair<Opcode, unsigned>> used;
  for (const auto &inst : f.body)
    if (inst->op == Opcode::ApproxExp2 || inst->op == Opcode::ApproxLog2)
      used.insert({inst->op, inst->index});
  if (used.empty())
    return "";
  std::string out = "namespace detail {\n\n"
                    "// 2^n for a whole n in [-126, 127], built from the exponent bits.\n"
                    "template <class R> R pow2i(R n) {\n"
                    "  R out;\n"
                    "  if constexpr (sizeof(R) == 4) {\n"
                    "    std::int32_t bits = std::int32_t(n + R(127)) << 23;\n"
                    "    std::memcpy(&out, &bits, 4);\n"
                    "  } else {\n"
                    "    std::int64_t bits = std::int64_t(n + R(1023)) << 52;\n"
                    "    std::memcpy(&out, &bits, 8);\n"
                    "  }\n"
                    "  return out;\n"
                    "}\n"
                    "// x = m 2^e with m in [1, 2), for a normal positive x: returns e, stores m.\n"
                    "template <class R> R split_exponent(R x, R &m) {\n"
                    "  R e;\n"
                    "  if constexpr (sizeof(R) == 4) {\n"
                    "    std::int32_t bits;\n"
                    "    std::memcpy(&bits, &x, 4);\n"
                    "    e = R((bits >> 23) - 127);\n"
                    "    bits = (bits & 0x7fffff) | 0x3f800000;\n"
                    "    std::memcpy(&m, &bits, 4);\n"
                    "  } else {\n"
                    "    std::int64_t bits;\n"
                    "    std::memcpy(&bits, &x, 8);\n"
                    "    e = R((bits >> 52) - 1023);\n"
                    "    bits = (bits & 0xfffffffffffffLL) | 0x3ff0000000000000LL;\n"
                    "    std::memcpy(&m, &bits, 8);\n"
                    "  }\n"
                    "  return e;\n"
                    "}\n";
  for (auto [op, degree] : used) {
    bool isExp = op == Opcode::ApproxExp2;
    const PolynomialApproximation *a =
        findApproximation(isExp, degree);
    std::string horner = "R(" + formatShortest(a->coefficients[a->degree]) + ")";
    for (unsigned k = a->degree; k-- > 0;)
      horner = "(" + horner + ") * t + R(" + formatShortest(a->coefficients[k]) + ")";
    std::string name = std::string(isExp ? "approx_exp2_" : "approx_log2_") + std::to_string(degree);
    std::string degreeText = " (degree " + std::to_string(degree) + ").\n";
    if (isExp)
      out += "// 2^x within " + formatShortest(a->maxError) + " relative" + degreeText + "template <class R> R " +
             name + "(R x) {\n  x = clamp(x, R(-126), R(127));\n" +
             "  R n = floor(x), t = x - n;\n  return (" + horner + ") * pow2i(n);\n}\n";
    else
      out += "// log2 x within " + formatShortest(a->maxError) + " absolute" + degreeText + "template <class R> R " +
             name + "(R x) {\n  x = max(x, R(0x1p-126));\n" +
             "  R m, e = split_exponent(x, m), t = m - R(1);\n  return e + (" + horner + ");\n}\n";
    out += "template <class R> Vec3<R> " + name + "(Vec3<R> v) { return {" + name + "(v.x), " + name + "(v.y), " +
           name + "(v.z)}; }\n";
  }
  return out + "\n} // namespace detail\n\n";
}

// The sampler (docs/sampling.md): the plan's per-lobe functions printed
// from their IR, the mixture they fill, and sample() and pdf() over the
// runtime's routines (CppSampling.inc) -- the very sequence the reference
// sampler (lib/Sampling/Sampler.cpp) runs.
std::string samplingEntryPoints(const Function &f, const std::vector<std::string> &references) {
  SamplingPlan plan = planSampling(f);
  auto print = [&](const Function &g, const std::string &name) {
    CppEmitter emitter;
    emitter.assignParamNames(g);
    emitter.setParamReferences(references);
    std::string body = emitter.emitBody(g, "  ");
    std::vector<bool> printed;
    for (unsigned b = 0; b < kBuiltinCount; ++b)
      printed.push_back(emitter.printed(Builtin(b)));
    return cppDirectionFunction(name, body, printed);
  };
  const size_t count = plan.lobes.size();
  std::string out = "namespace detail {\n\n// The sampler's lobes: " + plan.strategy() +
                    " (brdf-opt --remarks=sampling says why).\n";
  std::string fill;
  for (size_t k = 0; k < count; ++k) {
    const SamplingLobe &lobe = plan.lobes[k];
    std::string kind = "kLobe" + std::string(lobe.kind == LobeKind::Cosine       ? "Cosine"
                                             : lobe.kind == LobeKind::GGX        ? "GGX"
                                             : lobe.kind == LobeKind::Beckmann   ? "Beckmann"
                                             : lobe.kind == LobeKind::BlinnPhong ? "BlinnPhong"
                                                                                 : "Phong");
    std::string weight = fmt::format("sampling_weight_{}", k), parameter = fmt::format("sampling_parameter_{}", k);
    out += fmt::format("// Lobe {} ({}): the sum of its summands.\n", k, lobeKindName(lobe.kind)) +
           print(lobe.weight, weight);
    std::string parameterValue = "Real(0)";
    if (lobe.parameter) {
      out += fmt::format("// Lobe {}'s {}, read from the formula.\n", k,
                         lobe.kind == LobeKind::GGX || lobe.kind == LobeKind::Beckmann ? "alpha" : "exponent") +
             print(*lobe.parameter, parameter);
      parameterValue = parameter + "<Real>(O, O, p).x";
    }
    fill += fmt::format("  lobe_mode({0}, wo, mode);\n"
                        "  term = {1}<Real>(Vec3<Real>(mode[0], mode[1], mode[2]), O, p);\n"
                        "  lobes[{2}] = lobe_at({0}, {3}, sampling_luminance(term.x, term.y, term.z), mode, wo, {4});\n",
                        kind, weight, k, parameterValue, f.cosineIncluded ? "true" : "false");
  }
  out += fmt::format("\n// The mixture at wo: each lobe's parameter and selection probability.\n"
                     "template <class Real> void sampling_mixture(const Real wo[3], const Params &p, "
                     "SamplingLobe<Real> (&lobes)[{0}]) {{\n"
                     "  const Vec3<Real> O(wo[0], wo[1], wo[2]);\n"
                     "  Real mode[3];\n  Vec3<Real> term;\n{1}"
                     "  mixture_normalise(lobes, {0}, wo);\n}}\n\n}} // namespace detail\n\n",
                     count, fill);
  out += fmt::format(
      "// A direction drawn for (u1, u2) in [0, 1)^2 (docs/sampling.md): wi may lie\n"
      "// below the surface, where pdf and value are 0; value is f_r(wi, wo), not\n"
      "// divided by pdf nor multiplied by the cosine; pdf is per unit solid angle.\n"
      "template <class Real> struct Sample {{\n  Real wi[3];\n  Real pdf;\n  Real value[3];\n}};\n\n"
      "template <class Real> Sample<Real> sample(Real u1, Real u2, const Real wo[3], const Params &p) {{\n"
      "  detail::SamplingLobe<Real> lobes[{0}];\n"
      "  detail::sampling_mixture<Real>(wo, p, lobes);\n"
      "  Sample<Real> s{{}};\n"
      "  detail::mixture_sample(lobes, {0}, u1, u2, wo, s.wi);\n"
      "  s.pdf = detail::mixture_pdf(lobes, {0}, s.wi, wo);\n"
      "  if (s.pdf > Real(0))\n    eval<Real>(s.wi, wo, p, s.value);\n"
      "  return s;\n}}\n\n"
      "// The density sample() draws wi with, per unit solid angle; 0 below the surface.\n"
      "template <class Real> Real pdf(const Real wi[3], const Real wo[3], const Params &p) {{\n"
      "  detail::SamplingLobe<Real> lobes[{0}];\n"
      "  detail::sampling_mixture<Real>(wo, p, lobes);\n"
      "  return detail::mixture_pdf(lobes, {0}, wi, wo);\n}}\n\n",
      count);
  return out;
}

// --emit=gradient (docs/derivatives.md): one body computes the value and
// every partial, so the C++ compiler sees the work they share as the IR's
// CSE left it; eval_grad returns both, and gradient_names says which
// parameter component each partial is.
std::string gradientEntryPoints(const Function &f, const std::vector<std::string> &references) {
  CppEmitter emitter;
  emitter.assignParamNames(f);
  emitter.setParamReferences(references);
  emitter.reserveName("grad");
  std::string body = emitter.emitBodyWithPartials(
      f, "  ", [](size_t k, const std::string &value) { return fmt::format("grad[{}] = {};", k, value); });
  std::vector<bool> printed;
  for (unsigned b = 0; b < kBuiltinCount; ++b)
    printed.push_back(emitter.printed(Builtin(b)));
  const size_t count = f.partials.size();
  std::string names;
  for (const Partial &d : f.partials)
    names += (names.empty() ? "\"" : ", \"") + sanitizedForComment(partialName(f, d)) + "\"";
  std::string out = fmt::format("// The partial derivatives eval_grad gives, in order: a colour's are NAME.r,\n"
                                "// NAME.g, NAME.b.\n"
                                "inline constexpr std::size_t gradient_size = {};\n"
                                "inline constexpr const char *gradient_names[gradient_size] = {{{}}};\n\n",
                                count, names);
  out += "namespace detail {\n\n// The value, and its partials in grad[0 .. gradient_size).\n" +
         cppDirectionFunction("shade_grad", body, printed, ", Vec3<Real> *grad") + "\n} // namespace detail\n\n";
  out += "// rgb as eval gives it, and grad[k][c], the derivative of rgb[c] with respect to\n"
         "// gradient_names[k] (docs/derivatives.md: the value at a kink is stated there).\n"
         "template <class Real>\n"
         "void eval_grad(const Real wi[3], const Real wo[3], const Params &p, Real rgb[3], Real grad[][3]) {\n"
         "  detail::Vec3<Real> partial[gradient_size];\n"
         "  const detail::Vec3<Real> value =\n"
         "      detail::shade_grad<Real>({wi[0], wi[1], wi[2]}, {wo[0], wo[1], wo[2]}, p, partial);\n"
         "  rgb[0] = value.x;\n  rgb[1] = value.y;\n  rgb[2] = value.z;\n"
         "  for (std::size_t k = 0; k < gradient_size; ++k) {\n"
         "    grad[k][0] = partial[k].x;\n    grad[k][1] = partial[k].y;\n    grad[k][2] = partial[k].z;\n  }\n}\n\n";
  return out;
}

// A parameter's default as a double literal: finite in verified IR (Sema
// checks), so "0.8", "32.0", "1e-07". Params hold doubles, so eval<double>
// computes with the very values brdf-eval does (docs/targets/cpp.md).
std::string doubleInitializer(double v) {
  if (!std::isfinite(v))
    return std::isnan(v) ? "std::numeric_limits<double>::quiet_NaN()"
                         : std::string(v < 0 ? "-" : "") + "std::numeric_limits<double>::infinity()";
  return formatFloatLiteral(v);
}

class CppTarget final : public Target {
public:
  std::string_view name() const override { return "cpp"; }
  const OperationTable &operations() const override { return cppOperations(); }
  std::vector<TargetOutput> outputs(const std::string &profile) const override {
    return {targetOutput(".h", EmitKind::Shader, ShaderStage::Fragment, profile)};
  }
  bool supports(EmitKind kind) const override { return kind != EmitKind::Material; }

  Expected<std::string> generate(const Function &f, const TargetOptions &options) const override {
    if (options.emit != EmitKind::Gradient)
      return generateHeader(f, f, options);
    if (f.partials.empty())
      return failure(noPartialsToEmit());
    // eval and the sampler print the value alone, without the partials' code.
    return generateHeader(withoutPartials(f), f, options);
  }

private:
  // The header of `f`; with --emit=gradient, also eval_grad from
  // `withPartials` (f and its partials).
  Expected<std::string> generateHeader(const Function &f, const Function &withPartials,
                                       const TargetOptions &options) const {
    // The profile says where the runtime is: "" copies it in, so the
    // header is self-contained (the contract: architecture.md); "include"
    // includes the installed <brdfc/runtime/cpp.h>, one copy for every
    // BRDF of a program.
    if (options.profile != "" && options.profile != "include")
      return failure("unknown C++ profile '" + options.profile +
                     "'; the profiles are the default (a self-contained header) and include (the header includes "
                     "<brdfc/runtime/cpp.h>: brdf-emit --runtime=include)");
    if (options.stage == ShaderStage::Vertex)
      return failure("the C++ target has no vertex stage");
    const bool inlineRuntime = options.profile.empty();
    CppEmitter emitter;
    std::vector<std::string> members = emitter.assignParamNames(f);
    std::vector<std::string> references;
    for (size_t i = 0; i < f.params.size(); ++i) {
      const Parameter &p = f.params[i];
      if (p.kind == ParamKind::Color)
        references.push_back("detail::load<Real>(p." + members[i] + ")");
      else if (p.kind == ParamKind::Bool)
        references.push_back("Real(p." + members[i] + " ? 1 : 0)");
      else
        references.push_back("Real(p." + members[i] + ")");
    }
    emitter.setParamReferences(references);
    std::string ns = snakeCaseIdentifier(f.name);
    if (options.emit == EmitKind::Reflection)
      return jsonText(reflect(f, "cpp", "brdf::" + ns + "::eval", members));

    std::string body = emitter.emitBody(f, "  ");

    std::string out = generatedHeader(f, options.emit == EmitKind::Function ? "Params and eval, to embed"
                                         : inlineRuntime                    ? "a self-contained C++ header"
                                                                            : "a C++ header");
    out += "// Contract and conventions: docs/targets/cpp.md. wi (= I) and wo (= O) are unit\n"
           "// vectors in the local shading frame, N = +z, T = +x, B = +y; rgb receives\n";
    out += f.cosineIncluded ? "// the shading value (the formula holds the cosine: @cosine).\n"
                            : "// f_r (the renderer multiplies by max(0, N.I)).\n";
    const bool wholeHeader = options.emit == EmitKind::Shader || options.emit == EmitKind::Gradient;
    if (wholeHeader)
      out += "#pragma once\n";
    if (inlineRuntime) {
      if (wholeHeader)
        out += "#include <cmath>\n#include <cstddef>\n#include <cstdint>\n#include <cstring>\n#include <limits>\n";
      out += std::string(cppBatchIncludes()) + "\n";
    } else {
      out += "#include <brdfc/runtime/cpp.h> // brdfc's C++ runtime, installed with brdfc\n";
      out += std::string("static_assert(BRDFC_CPP_RUNTIME_VERSION == ") + cppRuntimeVersion() +
             ", \"this header was generated for another version of <brdfc/runtime/cpp.h>: regenerate it, or emit it "
             "self-contained (without --runtime=include)\");\n\n";
    }
    out += "namespace brdf::" + ns + " {\n\n";
    out += "struct Params {\n";
    for (size_t i = 0; i < f.params.size(); ++i) {
      const Parameter &p = f.params[i];
      std::string comment = describeParameter(p, members[i]);
      comment = comment.empty() ? "" : "  // " + comment;
      if (p.kind == ParamKind::Color)
        out += "  double " + members[i] + "[3] = {" + doubleInitializer(p.defaultValue[0]) + ", " +
               doubleInitializer(p.defaultValue[1]) + ", " + doubleInitializer(p.defaultValue[2]) + "};" + comment +
               "\n";
      else if (p.kind == ParamKind::Bool)
        out += "  bool " + members[i] + " = " + (p.defaultValue[0] != 0 ? "true" : "false") + ";" + comment + "\n";
      else
        out += "  double " + members[i] + " = " + doubleInitializer(p.defaultValue[0]) + ";" + comment + "\n";
    }
    out += "};\n\n";
    if (inlineRuntime)
      out += std::string("namespace detail {\n\n") + cppPrelude() + "\n" + cppBatchRuntime() + "\n" + cppSampling() +
             "\n} // namespace detail\n\n";
    else
      out += "namespace detail {\nusing namespace ::brdf::runtime;\n} // namespace detail\n\n";
    out += approximationHelpers(f);
    std::vector<bool> printed;
    for (unsigned b = 0; b < kBuiltinCount; ++b)
      printed.push_back(emitter.printed(Builtin(b)));
    out += cppEntryPoints(body, printed);
    out += samplingEntryPoints(f, references);
    if (options.emit == EmitKind::Gradient)
      out += gradientEntryPoints(withPartials, references);
    out += "// Sets a parameter by its source name; a colour reads three values.\n"
           "// Returns false for an unknown name.\n";
    out += "inline bool set_param(Params &p, const char *name, const double *value) {\n";
    for (size_t i = 0; i < f.params.size(); ++i) {
      const Parameter &q = f.params[i];
      out += "  if (std::strcmp(name, \"" + sanitizedForComment(q.name) + "\") == 0) {\n";
      if (q.kind == ParamKind::Color)
        out += "    p." + members[i] + "[0] = value[0];\n    p." + members[i] + "[1] = value[1];\n    p." +
               members[i] + "[2] = value[2];\n";
      else if (q.kind == ParamKind::Bool)
        out += "    p." + members[i] + " = value[0] != 0.0;\n";
      else
        out += "    p." + members[i] + " = value[0];\n";
      out += "    return true;\n  }\n";
    }
    if (f.params.empty())
      out += "  (void)p;\n  (void)name;\n  (void)value;\n";
    out += "  return false;\n}\n\n";
    // The same from floats: a colour reads three, any other parameter one.
    std::string colourTest;
    for (size_t i = 0; i < f.params.size(); ++i)
      if (f.params[i].kind == ParamKind::Color)
        colourTest += std::string(colourTest.empty() ? "" : " ||\n                      ") + "std::strcmp(name, \"" +
                      sanitizedForComment(f.params[i].name) + "\") == 0";
    out += "// The same from floats (a colour reads three).\n"
           "inline bool set_param(Params &p, const char *name, const float *value) {\n";
    if (colourTest.empty())
      out += "  const double wide[3] = {value[0], 0.0, 0.0};\n";
    else
      out += "  const bool colour = " + colourTest + ";\n"
             "  const double wide[3] = {value[0], colour ? value[1] : 0.0, colour ? value[2] : 0.0};\n";
    out += "  return set_param(p, name, wide);\n}\n\n";
    out += "} // namespace brdf::" + ns + "\n";
    return out;
  }
};

} // namespace

std::unique_ptr<Target> createCppTarget() { return std::make_unique<CppTarget>(); }

} // namespace brdf
