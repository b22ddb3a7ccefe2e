// A transformation of one BRDF function, and the registry of named passes.
#pragma once
#include "brdf/Function.h"
#include "brdf/Remark.h"
#include <memory>
#include <string_view>
#include <vector>

namespace brdf {

// How fresnel-inline expands fresnel(f0, c) (docs/passes.md).
enum class FresnelExpansion { Schlick, Exact, SphericalGaussian };

// Options that change what some passes do; every pass gets them.
struct PassOptions {
  FresnelExpansion fresnel = FresnelExpansion::Schlick;
  // Allows rewrites that are not exact in IEEE arithmetic (sqrt(x*x) -> abs(x)).
  bool fastMath = false;
  // Treats every value as finite, so x * 0 -> 0 and x - x -> 0 for any x:
  // what specialisation wants when a bound 0 switches a lobe off.
  bool assumeFinite = false;
  // -O2 and -O3 end with the guard pass (--no-guard turns it off).
  bool guard = true;
  // The precision the guards are chosen for: float (every target's
  // default) or fp16, GLSL ES mediump, where the guard also rewrites
  // 1 - dot(u, v)^2 as |cross(u, v)|^2 and uses fp16-sized epsilons.
  enum class Precision { Float, Half } precision = Precision::Float;
  // --max-rel-error: the relative error the approx pass may spend on
  // cheaper forms (0: the pass does nothing, and -O2 does not run it).
  double maxRelativeError = 0;
  // Where passes report what they did (--remarks); null: nowhere.
  std::vector<Remark> *remarks = nullptr;
};

class Pass {
public:
  virtual ~Pass() = default;
  virtual std::string_view name() const = 0;
  // Rewrites `f`; returns whether anything changed. The value the
  // interpreter computes must not change (up to floating rounding).
  virtual bool run(Function &f) = 0;
};

struct PassInfo {
  std::string_view name;
  std::string_view description;
  std::unique_ptr<Pass> (*create)(const PassOptions &);
};

// Every pass, in the order of Passes.def.
const std::vector<PassInfo> &registeredPasses();
std::unique_ptr<Pass> createPass(std::string_view name, const PassOptions &options = {});

// One factory per pass, defined in the pass's own file.
#define BRDF_PASS(Name, Class, Description) std::unique_ptr<Pass> create##Class(const PassOptions &);
#include "brdf/Passes.def"

} // namespace brdf
