#include "brdf/Function.h"
#include "brdf/InstructionMap.h"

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

Instruction *Function::create(Opcode op, Type type, std::initializer_list<Instruction *> operands,
                              SourceLocation loc) {
  Instruction &inst = arena_.emplace_back(op, type);
  inst.id = unsigned(arena_.size() - 1);
  for (Instruction *o : operands)
    inst.operands[inst.numOperands++] = o;
  inst.loc = loc;
  return &inst;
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

void Function::removeParameters(const std::vector<bool> &keep) {
  assert(keep.size() == params.size());
  std::vector<unsigned> newIndex(params.size(), 0);
  std::vector<Parameter> kept;
  for (size_t i = 0; i < params.size(); ++i)
    if (keep[i]) {
      newIndex[i] = unsigned(kept.size());
      kept.push_back(std::move(params[i]));
    }
  params = std::move(kept);
  for (Instruction *inst : body)
    if (inst->op == Opcode::Param) {
      assert(keep[inst->index] && "a param instruction reads a parameter being removed");
      inst->index = newIndex[inst->index];
    }
  std::erase_if(partials, [&](const Partial &d) { return !keep[d.param]; });
  for (Partial &d : partials)
    d.param = newIndex[d.param];
}

int Function::findParam(std::string_view paramName) const {
  for (size_t i = 0; i < params.size(); ++i)
    if (params[i].name == paramName)
      return int(i);
  return -1;
}

InstructionSet liveInstructions(const Function &f) {
  // Walk backwards: operands come before users, so one sweep finds all.
  InstructionSet live(f);
  if (f.result)
    live.insert(f.result);
  for (const Partial &d : f.partials)
    live.insert(d.value);
  for (auto it = f.body.rbegin(); it != f.body.rend(); ++it)
    if (live.contains(*it))
      for (unsigned i = 0; i < (*it)->numOperands; ++i)
        live.insert((*it)->operands[i]);
  return live;
}

InstructionMap<unsigned> liveUseCounts(const Function &f) {
  InstructionMap<unsigned> uses(f, 0);
  if (f.result)
    ++uses[f.result];
  for (const Partial &d : f.partials)
    ++uses[d.value];
  for (auto it = f.body.rbegin(); it != f.body.rend(); ++it)
    if (uses[*it])
      for (unsigned k = 0; k < (*it)->numOperands; ++k)
        ++uses[(*it)->operands[k]];
  return uses;
}

void Function::removeDeadInstructions() {
  InstructionSet live = liveInstructions(*this);
  std::erase_if(body, [&](const Instruction *inst) { return !live.contains(inst); });
}

} // namespace brdf
