#include "brdf/Pipeline.h"
#include "brdf/Derivative.h"
#include "brdf/EnergyCompensation.h"
#include "brdf/IRBuilder.h"
#include "brdf/IRVerifier.h"
#include "brdf/Specialization.h"

namespace brdf {

Status applyBindings(const std::vector<std::string> &assignments, Function &f) {
  std::vector<ParameterBinding> bindings;
  for (const std::string &a : assignments) {
    ParameterBinding binding;
    Status bound = parseParameterAssignment(f, a, binding);
    if (bound)
      bound = checkParameterRange(f, binding);
    if (!bound)
      return failure("--bind: " + bound.error());
    bindings.push_back(binding);
  }
  bindParameters(f, bindings);
  return {};
}

void maskToHemisphere(Function &f) {
  if (!f.result || f.result->op == Opcode::Hemisphere)
    return;
  IRBuilder b(f);
  Instruction *n = b.input(Builtin::N);
  Instruction *cosI = b.create(Opcode::Dot, Type::Float, {n, b.input(Builtin::I)});
  Instruction *cosO = b.create(Opcode::Dot, Type::Float, {n, b.input(Builtin::O)});
  f.result = b.create(Opcode::Hemisphere, f.result->type, {f.result, cosI, cosO});
}

Status runPipeline(Function &f, const Pipeline &pipeline) {
  // A .bir's partials are the derivatives of its result as it stands: what
  // changes the result would leave them stale.
  if (!f.partials.empty()) {
    const char *changes = pipeline.assumeHemisphere      ? "--assume-hemisphere"
                          : pipeline.energyCompensation ? "--energy-compensation"
                          : pipeline.passOptions.maxRelativeError > 0 ? "--max-rel-error"
                                                                       : nullptr;
    if (changes)
      return failure(std::string("the IR has partial derivatives already (brdf-opt --gradient), which ") + changes +
                     " would leave stale: give it the .brdf, or the .bir without --gradient");
  }
  if (pipeline.assumeHemisphere)
    maskToHemisphere(f);
  PassOptions passOptions = pipeline.passOptions;
  // A bound parameter is usually a lobe switched off (ks = 0): its product
  // with the lobe must fold even where the lobe could be inf at a
  // degenerate direction (docs/scenes.md).
  if (!pipeline.bindings.empty())
    passOptions.assumeFinite = true;
  if (pipeline.level && *pipeline.level > 3)
    return failure("unknown optimisation level '-O" + std::to_string(*pipeline.level) + "'; use -O0, -O1, -O2 or -O3");
  PassManager pm;
  pm.setPassOptions(passOptions);
  if (pipeline.level)
    pm.addOptimizationLevel(*pipeline.level);
  for (const std::string &passes : pipeline.passes)
    if (Status status = pm.addPipeline(passes); !status)
      return status;
  if (pipeline.preciseMath)
    if (Status added = pm.addPipeline("precise-math,cse,dce"); !added)
      return added;
  // Specialisation is the explicit way to change the interface: a bound
  // parameter often switches a lobe off, and that lobe's parameters go too.
  if (pipeline.pruneInterface || !pipeline.bindings.empty())
    if (Status added = pm.addPipeline("prune-interface"); !added)
      return added;
  if (Status bound = applyBindings(pipeline.bindings, f); !bound)
    return bound;
  if (pipeline.energyCompensation)
    if (Status compensated = compensateEnergy(f, pipeline.passOptions.remarks); !compensated)
      return compensated;
  if (pipeline.gradient) {
    // The approx pass budgets the value's error; a gradient's is its own.
    if (pipeline.passOptions.maxRelativeError > 0)
      return failure("--gradient and --max-rel-error do not combine: the approximations are budgeted for the "
                     "value, not for its derivatives");
    if (Status differentiated = differentiate(f, *pipeline.gradient, pipeline.passOptions); !differentiated)
      return failure("--gradient: " + differentiated.error());
  }
  std::vector<std::string> failures = pm.run(f, pipeline.runOptions);
  if (!failures.empty())
    return failure("the IR is invalid " + failures.front());
  if (pipeline.verify)
    for (const VerifierError &problem : verifyFunction(f))
      return failure("internal error: the pipeline produced invalid IR: " + problem.message +
                     " (--disable-verify skips this check)");
  return {};
}

} // namespace brdf
