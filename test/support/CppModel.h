// The registry that the generated C++ headers join, one wrapper each, so one
// test binary can compare every example's header with the interpreter.
#pragma once
#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace brdf::test {

// Parameter values by source name; a float uses [0].
using ParamValues = std::vector<std::pair<std::string, std::array<float, 3>>>;
// The same in double precision, for set_param's double overload.
using DoubleParamValues = std::vector<std::pair<std::string, std::array<double, 3>>>;

struct CppModel {
  std::string source; // the .brdf the header came from
  unsigned level;     // the -O level it was compiled at
  std::function<void(const ParamValues &, const double *, const double *, double *)> evalDouble;
  // eval<double> with parameters set in double precision (Params hold doubles).
  std::function<void(const DoubleParamValues &, const double *, const double *, double *)> evalDoubleParams;
  std::function<void(const ParamValues &, const float *, const float *, float *)> evalFloat;
  std::function<void(const ParamValues &, std::size_t, const float *, const float *, float *)> evalBatch;
  // eval_batch_soa: one array per component.
  std::function<void(const ParamValues &, std::size_t, const float *const[3], const float *const[3], float *const[3])>
      evalBatchSoa;
  // sample<Real>(u1, u2, wo, defaults): writes wi[3], pdf and value[3].
  std::function<void(double, double, const double *, double *, double &, double *)> sampleDouble;
  std::function<void(float, float, const float *, float *, float &, float *)> sampleFloat;
  // pdf<Real>(wi, wo, defaults).
  std::function<double(const double *, const double *)> pdfDouble;
  std::function<float(const float *, const float *)> pdfFloat;
};

inline std::vector<CppModel> &cppModels() {
  static std::vector<CppModel> models;
  return models;
}

inline bool registerCppModel(CppModel model) {
  cppModels().push_back(std::move(model));
  return true;
}

} // namespace brdf::test
