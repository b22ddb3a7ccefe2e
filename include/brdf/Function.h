// The IR: one BRDF function, its parameters, and a straight-line list of
// typed SSA instructions ending in one result. There is no control flow
// (conditionals are `select`), so every pass is a walk over a DAG.
#pragma once
#include "brdf/Opcode.h"
#include "brdf/SourceBuffer.h"
#include "brdf/Type.h"
#include <array>
#include <cassert>
#include <deque>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace brdf {

// A parameter as the user declared it; a `bool` is a float 1 or 0 in the IR.
enum class ParamKind : unsigned char { Float, Color, Bool };

struct Parameter {
  std::string name;
  ParamKind kind = ParamKind::Float;
  std::array<double, 3> defaultValue{1, 1, 1}; // only [0] for float and bool
  std::optional<std::pair<double, double>> range;
  bool implicit = false; // paper compatibility: used but never declared
  std::string doc;       // the comment on the declaration's line, for a UI's tooltip
  SourceLocation loc;

  Type type() const { return kind == ParamKind::Color ? Type::Vec3 : Type::Float; }
};

// The fields are in an order that leaves no padding (104 bytes, not 120):
// a million-instruction program's passes are bound by memory traffic.
class Instruction {
public:
  Opcode op;
  Type type;
  unsigned numOperands = 0;
  // Param: index into the function's parameters. Input: the Builtin.
  // Extract: the component 0..2. Approximations: the degree.
  unsigned index = 0;
  // A number unique in the function, given when the function creates the
  // instruction and never reused: the index of side tables
  // (brdf/InstructionMap.h), so an analysis costs a vector, not a hash map.
  unsigned id = 0;
  std::array<Instruction *, 3> operands{};
  // Const: the value ([0] for a float).
  std::array<double, 3> constant{};
  SourceLocation loc;
  std::string name; // a hint for the printer: the source variable's name

  Instruction(Opcode op, Type type) : op(op), type(type) {}
  Instruction *operand(unsigned i) const { return operands[i]; }
  Builtin builtin() const { return Builtin(index); }
};

// The number a constant (or a splat of one) holds in every lane; nullopt
// for anything else or a vec3 constant with unequal lanes.
std::optional<double> uniformConstantValue(const Instruction *x);

// A partial derivative of the result, after the derivative transform
// (brdf/Derivative.h): d result / d (component `component` of parameter
// `param`; 0 for a float). Every pass keeps it alive and rewrites it as
// it does the result, so value and gradient share their work.
struct Partial {
  unsigned param = 0;
  unsigned component = 0;
  Instruction *value = nullptr;
};

class Function {
public:
  Function() = default;
  // Moving keeps every instruction's address; a copy would share them.
  Function(Function &&) = default;
  Function &operator=(Function &&) = default;
  Function(const Function &) = delete;
  Function &operator=(const Function &) = delete;

  std::string name;        // from @name or the file stem
  std::string sourceFile;  // the source's file name (no directory), for generated headers
  bool cosineIncluded = false; // @cosine: the formula already holds max(0, N.I)
  // The interface takes the tangent frame T, B besides I, O, N. The
  // frontend sets it (brdf/FrameDependence.h) and no pass changes it, so a
  // target's signature is the same at every -O level.
  bool tangentFrame = false;
  std::vector<Parameter> params;
  // In definition order: every operand appears before its users. The
  // instructions themselves live in the function's arena.
  std::vector<Instruction *> body;
  Instruction *result = nullptr;
  SourceLocation resultLoc;
  // Empty unless the derivative transform ran: each of the result's type.
  std::vector<Partial> partials;

  // A new instruction with these operands, owned by this function and not
  // yet placed in `body`; it lives as long as the function does.
  Instruction *create(Opcode op, Type type, std::initializer_list<Instruction *> operands, SourceLocation loc);
  Instruction *append(Instruction *inst) {
    assert(inst->id < arena_.size() && &arena_[inst->id] == inst && "an instruction another function created");
    body.push_back(inst);
    return inst;
  }
  // One more than the highest instruction id: the size of a side table.
  unsigned instructionLimit() const { return unsigned(arena_.size()); }
  // Builtins read by some instruction, in Builtin order.
  std::vector<Builtin> usedBuiltins() const;
  int findParam(std::string_view paramName) const;
  // Keeps the parameters whose `keep` entry is true, in order, and renumbers
  // every param instruction and partial to match; one that reads a dropped
  // parameter is an error (turn it into a constant first); the partials
  // with respect to a dropped parameter go.
  void removeParameters(const std::vector<bool> &keep);
  // Drops instructions that nothing reaches from the result; keeps order.
  void removeDeadInstructions();

private:
  // A deque never moves its elements, and one allocation holds many
  // instructions: removing dead code frees nothing, which a compiler run
  // (a few passes over one function) does not miss.
  std::deque<Instruction> arena_;
};

} // namespace brdf
