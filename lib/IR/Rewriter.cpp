#include "brdf/Rewriter.h"
#include "brdf/InstructionMap.h"
#include <utility>

namespace brdf {

bool Rewriter::run(const std::function<Instruction *(Instruction &)> &visit) {
  InstructionMap<Instruction *> replacement(f_, nullptr);
  std::vector<Instruction *> old = std::move(f_.body);
  body_.clear();
  body_.reserve(old.size());
  changed_ = false;
  auto resolve = [&](Instruction *x) {
    Instruction *with = std::as_const(replacement)[x];
    return with ? with : x;
  };
  for (Instruction *inst : old) {
    for (unsigned k = 0; k < inst->numOperands; ++k)
      inst->operands[k] = resolve(inst->operands[k]);
    setLocation(inst->loc);
    Instruction *current = inst;
    // Created instructions go in before the visited one, which keeps the
    // list in definition order.
    size_t created = body_.size();
    Instruction *with = visit(*current);
    changed_ |= body_.size() != created;
    // A replacement is an earlier value or one created during this visit:
    // either way this function's, and defined before `current` is used.
    assert(!with || with->id < f_.instructionLimit());
    body_.push_back(inst);
    if (with && with != current) {
      replacement[current] = with;
      if (with->name.empty())
        with->name = current->name;
      changed_ = true;
    }
  }
  f_.body = std::move(body_);
  f_.result = resolve(f_.result);
  for (Partial &d : f_.partials)
    d.value = resolve(d.value);
  if (changed_)
    f_.removeDeadInstructions();
  return changed_;
}

void Rewriter::setOperand(Instruction &inst, unsigned k, Instruction *value) {
  assert(k < inst.numOperands && value->id < f_.instructionLimit());
  if (inst.operands[k] == value)
    return;
  inst.operands[k] = value;
  changed_ = true;
}

} // namespace brdf
