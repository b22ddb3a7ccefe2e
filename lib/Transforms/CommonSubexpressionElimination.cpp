// cse: value numbering over the DAG. Two instructions with the same opcode,
// type, immediate and operands are one value; commutative operations match
// with their operands in either order, so dot(N, H) and dot(H, N) merge.
#include "brdf/Pass.h"
#include "brdf/Rewriter.h"
#include <bit>
#include <cstring>
#include <vector>

namespace brdf {
namespace {

// What makes two instructions one value. Operands by id, not address, so
// which of two equal values survives does not depend on the allocator.
struct ValueKey {
  Opcode op;
  Type type;
  unsigned index;
  std::array<uint64_t, 3> constantBits;
  std::array<unsigned, 3> operands;
  bool operator==(const ValueKey &) const = default;

  explicit ValueKey(const Instruction &inst) : op(inst.op), type(inst.type), index(inst.index), constantBits{}, operands{} {
    if (inst.op == Opcode::Const) // bits, so 0 and -0 stay apart and NaN matches NaN
      for (int k = 0; k < 3; ++k)
        std::memcpy(&constantBits[k], &inst.constant[k], sizeof(double));
    for (unsigned k = 0; k < inst.numOperands; ++k)
      operands[k] = inst.operands[k]->id + 1; // 0 stays "no operand"
    if (isCommutative(inst.op) && operands[1] < operands[0])
      std::swap(operands[0], operands[1]);
  }
  uint64_t hash() const {
    uint64_t h = (uint64_t(op) << 40) ^ (uint64_t(type) << 32) ^ index;
    auto mix = [&](uint64_t v) {
      h = (h ^ v) * 0x9e3779b97f4a7c15ull;
      h ^= h >> 29;
    };
    for (uint64_t bits : constantBits)
      mix(bits);
    for (unsigned id : operands)
      mix(id);
    return h | 1; // 0 marks an empty slot
  }
};

// Open addressing with linear probing over (hash, instruction) pairs: one
// flat array, no node per value, which is what keeps a 10^6-instruction
// program linear. A hit is confirmed by rebuilding the stored value's key.
class ValueTable {
public:
  explicit ValueTable(size_t expected) : slots_(std::bit_ceil(2 * expected + 2)) {}

  // The earlier instruction equal to `inst`, or null after recording it.
  Instruction *findOrInsert(Instruction &inst) {
    ValueKey key(inst);
    uint64_t h = key.hash();
    size_t mask = slots_.size() - 1;
    for (size_t i = size_t(h) & mask;; i = (i + 1) & mask) {
      Slot &s = slots_[i];
      if (s.hash == 0) {
        s = {h, &inst};
        if (++size_ * 2 > slots_.size())
          grow();
        return nullptr;
      }
      if (s.hash == h && ValueKey(*s.inst) == key)
        return s.inst;
    }
  }

private:
  struct Slot {
    uint64_t hash = 0;
    Instruction *inst = nullptr;
  };
  std::vector<Slot> slots_;
  size_t size_ = 0;

  void grow() {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(old.size() * 2, Slot{});
    size_t mask = slots_.size() - 1;
    for (const Slot &s : old)
      if (s.hash) {
        size_t i = size_t(s.hash) & mask;
        while (slots_[i].hash)
          i = (i + 1) & mask;
        slots_[i] = s;
      }
  }
};

class CommonSubexpressionElimination final : public Pass {
public:
  std::string_view name() const override { return "cse"; }
  bool run(Function &f) override {
    ValueTable seen(f.body.size());
    Rewriter rewriter(f);
    // The rewriter passes the name of a merged value on to the survivor.
    return rewriter.run([&](Instruction &inst) { return seen.findOrInsert(inst); });
  }
};
} // namespace

std::unique_ptr<Pass> createCommonSubexpressionElimination(const PassOptions &) {
  return std::make_unique<CommonSubexpressionElimination>();
}

} // namespace brdf
