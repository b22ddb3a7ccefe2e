#include "brdf/IRBuilder.h"

namespace brdf {

Instruction *IRBuilder::create(Opcode op, Type type, std::initializer_list<Instruction *> operands,
                               unsigned immediate) {
  Instruction *inst = f_.create(op, type, operands, loc_);
  inst->index = immediate;
  into_->push_back(inst);
  return inst;
}

Instruction *IRBuilder::constFloat(double value) {
  Instruction *c = create(Opcode::Const, Type::Float, {});
  c->constant = {value, value, value};
  return c;
}

Instruction *IRBuilder::constVec3(double x, double y, double z) {
  Instruction *c = create(Opcode::Const, Type::Vec3, {});
  c->constant = {x, y, z};
  return c;
}

Instruction *IRBuilder::param(unsigned index) {
  auto [it, inserted] = params_.try_emplace(index, nullptr);
  if (inserted) {
    it->second = create(Opcode::Param, f_.params[index].type(), {}, index);
    it->second->name = f_.params[index].name;
  }
  return it->second;
}

Instruction *IRBuilder::input(Builtin b) {
  auto [it, inserted] = inputs_.try_emplace(b, nullptr);
  if (inserted) {
    it->second = create(Opcode::Input, Type::Vec3, {}, unsigned(b));
    it->second->name = std::string(1, builtinName(b));
  }
  return it->second;
}

Instruction *IRBuilder::splat(Instruction *scalar) {
  return create(Opcode::Splat, Type::Vec3, {scalar});
}

Instruction *IRBuilder::extract(Instruction *vector, unsigned component) {
  return create(Opcode::Extract, Type::Float, {vector}, component);
}

Instruction *IRBuilder::broadcast(Instruction *x, Type like) {
  return like == Type::Vec3 && x->type == Type::Float ? splat(x) : x;
}

Instruction *IRBuilder::elementwise(Opcode op, std::initializer_list<Instruction *> operands) {
  bool anyVector = false;
  for (Instruction *o : operands)
    anyVector |= o->type == Type::Vec3;
  Type type = anyVector ? Type::Vec3 : Type::Float;
  Instruction *inst = f_.create(op, type, {}, loc_);
  for (Instruction *o : operands)
    inst->operands[inst->numOperands++] = (anyVector && o->type == Type::Float) ? splat(o) : o;
  into_->push_back(inst);
  return inst;
}

Instruction *IRBuilder::select(Instruction *cond, Instruction *a, Instruction *b) {
  if (a->type != b->type) {
    if (a->type == Type::Float)
      a = splat(a);
    else
      b = splat(b);
  }
  return create(Opcode::Select, a->type, {cond, a, b});
}

} // namespace brdf
