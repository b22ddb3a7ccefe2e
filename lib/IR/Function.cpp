#include "brdf/Function.h"
#include <unordered_set>

namespace brdf {

std::optional<double> uniformConstantValue(const Instruction *x) {
  if (x->op == Opcode::Splat)
    x = x->operands[0];
  if (x->op != Opcode::Const)
    return std::nullopt;
  if (x->type == Type::Vec3 && !(x->constant[0] == x->constant[1] && x->constant[1] == x->constant[2]))
    return std::nullopt;
  return x->constant[0];
}

std::unique_ptr<Instruction> makeInstruction(Opcode op, Type type, std::initializer_list<Instruction *> operands,
                                             SourceLocation loc) {
  auto inst = std::make_unique<Instruction>(op, type);
  for (Instruction *o : operands)
    inst->operands[inst->numOperands++] = o;
  inst->loc = loc;
  return inst;
}

std::vector<Builtin> Function::usedBuiltins() const {
  bool used[kBuiltinCount] = {};
  for (const auto &inst : body)
    if (inst->op == Opcode::Input)
      used[inst->index] = true;
  std::vector<Builtin> out;
  for (unsigned i = 0; i < kBuiltinCount; ++i)
    if (used[i])
      out.push_back(Builtin(i));
  return out;
}

int Function::findParam(std::string_view paramName) const {
  for (size_t i = 0; i < params.size(); ++i)
    if (params[i].name == paramName)
      return int(i);
  return -1;
}

void Function::replaceAllUses(Instruction *from, Instruction *to) {
  for (auto &inst : body)
    for (unsigned i = 0; i < inst->numOperands; ++i)
      if (inst->operands[i] == from)
        inst->operands[i] = to;
  if (result == from)
    result = to;
}

void Function::removeDeadInstructions() {
  // Walk backwards: operands come before users, so one sweep finds all.
  std::unordered_set<const Instruction *> live;
  if (result)
    live.insert(result);
  for (auto it = body.rbegin(); it != body.rend(); ++it)
    if (live.count(it->get()))
      for (unsigned i = 0; i < (*it)->numOperands; ++i)
        live.insert((*it)->operands[i]);
  std::vector<std::unique_ptr<Instruction>> kept;
  kept.reserve(live.size());
  for (auto &inst : body)
    if (live.count(inst.get()))
      kept.push_back(std::move(inst));
  body = std::move(kept);
}

} // namespace brdf
