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
    loc_ = inst->loc;
    Instruction *current = inst;
    // Created instructions go in before the visited one, which keeps the
    // list in definition order.
    Instruction *with = visit(*current);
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
  if (changed_)
    f_.removeDeadInstructions();
  return changed_;
}

Instruction *Rewriter::create(Opcode op, Type type, std::initializer_list<Instruction *> operands) {
  body_.push_back(f_.create(op, type, operands, loc_));
  changed_ = true;
  return body_.back();
}

Instruction *Rewriter::constFloat(double value) {
  Instruction *c = create(Opcode::Const, Type::Float, {});
  c->constant = {value, value, value};
  return c;
}

Instruction *Rewriter::constVec3(double x, double y, double z) {
  Instruction *c = create(Opcode::Const, Type::Vec3, {});
  c->constant = {x, y, z};
  return c;
}

Instruction *Rewriter::broadcast(Instruction *x, Type like) {
  return like == Type::Vec3 && x->type == Type::Float ? create(Opcode::Splat, Type::Vec3, {x}) : x;
}

} // namespace brdf
