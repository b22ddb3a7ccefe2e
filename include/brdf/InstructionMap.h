// Side tables keyed by instruction: a value per instruction id in a plain
// vector (as LLVM's IndexedMap), so an analysis over n instructions is n
// array stores instead of n hash-node allocations. Ids are dense in the
// function that created the instructions (Instruction::id); a table sized
// for the function grows when a pass creates instructions after it.
#pragma once
#include "brdf/Function.h"
#include <cassert>
#include <vector>

namespace brdf {

template <class T> class InstructionMap {
public:
  InstructionMap() = default;
  explicit InstructionMap(const Function &f, T absent = T()) : absent_(absent), values_(f.instructionLimit(), absent) {}

  T &operator[](const Instruction *inst) {
    if (inst->id >= values_.size())
      values_.resize(size_t(inst->id) + 1, absent_);
    return values_[inst->id];
  }
  // An instruction never stored reads as the table's absent value.
  const T &operator[](const Instruction *inst) const {
    return inst->id < values_.size() ? values_[inst->id] : absent_;
  }
  const T &at(const Instruction *inst) const {
    assert(inst->id < values_.size() && "read of an instruction the table was never given");
    return (*this)[inst];
  }

private:
  T absent_{};
  std::vector<T> values_;
};

// Membership by instruction id.
class InstructionSet {
public:
  InstructionSet() = default;
  explicit InstructionSet(const Function &f) : members_(f, 0) {}
  void insert(const Instruction *inst) { members_[inst] = 1; }
  void erase(const Instruction *inst) { members_[inst] = 0; }
  bool contains(const Instruction *inst) const { return members_[inst] != 0; }

private:
  InstructionMap<unsigned char> members_;
};

// The instructions the result reads, directly or through others.
InstructionSet liveInstructions(const Function &f);
// How many times each instruction is read by live instructions (and the
// result): 0 for a dead one, since a value only dead code reads is dead too.
InstructionMap<unsigned> liveUseCounts(const Function &f);

} // namespace brdf
