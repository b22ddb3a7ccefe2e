// What brdf-check measures (docs/tools/brdf-check.md): NaN and Inf on the
// stress set with the source line each began at, float/double/long double
// error, fp16 (mediump) breakage, and the physics of the BRDF:
// non-negativity, reciprocity and directional albedo.
#pragma once
#include "brdf/Albedo.h"
#include "brdf/StressSet.h"
#include <functional>
#include <string>
#include <vector>

namespace brdf {

// What the compiled program may differ from its source by at
// non-degenerate points when no approximation was asked for: the passes'
// rewrites are exact or exact to rounding (within 1e-12 in double on the
// corpus) and the guards change only degenerate values. With the approx
// pass's budget --max-rel-error=E, the bound is E.
inline constexpr double kSourceAgreementBound = 1e-6;

struct CheckOptions {
  unsigned albedoSamples = 4096; // per incident angle (a square number is stratified exactly)
  std::vector<double> albedoAnglesDegrees = {0, 10, 20, 30, 40, 50, 60, 70, 80, 85, 89};
  bool halfPrecision = true;
  // --precision=gpu: the GPU specifications' builtin accuracy (GpuPrecision.h).
  bool gpuPrecision = false;
  unsigned gpuTrials = 8; // sign patterns per point
  // How far (relative, with the peak floor) the compiled program may be
  // from the source at a non-degenerate point (docs/numerics.md).
  double sourceBound = kSourceAgreementBound;
  // Called now and then with the fraction done and the stage's name.
  std::function<void(double, const char *)> progress;
};

// Where a NaN or Inf began, grouped by source line and cause.
struct ProblemOrigin {
  unsigned line = 0;
  std::string cause;   // "division by zero when `4 * N.I * N.O` = 0"
  size_t count = 0;    // evaluations it spoiled
  std::string example; // the first input that shows it
};

struct StressReport {
  size_t evaluations = 0, pairs = 0, configurations = 0;
  size_t nan = 0, positiveInf = 0, negativeInf = 0, negative = 0, huge = 0; // per evaluation (any channel)
  std::vector<ProblemOrigin> origins;
};

// The error metric of brdf-check and brdf-bench: |x - ref| / max(|ref|,
// kPeakFloorFraction * peak), peak the largest |ref| of the configuration
// at non-degenerate points (docs/numerics.md).
inline constexpr double kPeakFloorFraction = 1e-6;
double relativeErrorWithFloor(double value, double reference, double floor);

// Relative error against a reference, with values below 1e-6 of the
// configuration's peak compared against that floor (docs/numerics.md).
struct ErrorStats {
  double maxRelative = 0, meanRelative = 0;
  double maxUlps = 0, meanUlps = 0; // float ulps of the reference
  size_t compared = 0;
  size_t nonFinite = 0; // non-finite here where the reference is finite
  std::string worst;
  // With no finite pair compared, the maxima and means are undefined
  // (reported as "n/a", null in JSON), not 0.
  bool defined() const { return compared > 0; }
};

struct PhysicsReport {
  size_t pointsAboveHorizon = 0, negative = 0;
  double reciprocityMax = 0, reciprocityRelative = 0;
  std::string reciprocityWorst;
  std::vector<AlbedoEstimate> albedo;
  double maxAlbedo = 0;      // the largest channel of any angle's estimate
  bool albedoDefined = false; // some angle had finite samples to estimate from
  bool energyGain = false;   // some channel's albedo > 1 + 3 sigma
};

struct HalfReport {
  ErrorStats error;                      // fp16 against double, non-degenerate points
  size_t nonFinite = 0, evaluations = 0; // on the whole stress set
  std::vector<ProblemOrigin> breaks;     // overflow and cancellation, by line
  std::vector<std::string> parameterFloors;
};

struct CheckReport {
  StressReport stress;
  ErrorStats floatVsDouble, floatVsLongDouble, doubleVsLongDouble;
  ErrorStats floatVsDoubleNonDegenerate; // where isNonDegenerate holds
  // The compiled program (double) against the source as written (long
  // double) at non-degenerate points: what the approx pass spent; only
  // with a source to compare (brdf-check does this at every level).
  ErrorStats againstSource;
  bool comparedWithSource = false;
  double againstSourceBound = 0; // CheckOptions::sourceBound
  // Beyond the bound, or non-finite where the source is finite, at some
  // non-degenerate point.
  bool differsFromSource() const {
    return comparedWithSource && (againstSource.maxRelative > againstSourceBound || againstSource.nonFinite > 0);
  }
  PhysicsReport physics;
  HalfReport half;
  // --precision=gpu: the worst value over the trials at each non-degenerate
  // point against double; whether acos/asin/atan/atan2 are in the program.
  ErrorStats gpu;
  bool gpuChecked = false, gpuCoarseBuiltins = false;
  bool hasNonFinite() const { return stress.nan + stress.positiveInf + stress.negativeInf > 0; }
};

// `source`, when given, is the program before the pipeline: the report's
// againstSource compares with it. Parameters are matched by name.
CheckReport runNumericCheck(const Function &f, const std::vector<Vec3d> &params, const CheckOptions &options = {},
                            const Function *source = nullptr);

} // namespace brdf
