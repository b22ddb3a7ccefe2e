#include "brdf/ExpressionPrinter.h"
#include "brdf/NumberFormat.h"

namespace brdf {

namespace {

// Binding strength, as the language's grammar has it.
int precedence(Opcode op) {
  switch (op) {
  case Opcode::Add: case Opcode::Sub: return 1;
  case Opcode::Mul: case Opcode::Div: return 2;
  case Opcode::Neg: return 3;
  case Opcode::Pow: return 4;
  default: return 5; // calls and leaves
  }
}

struct Printer {
  const Function &f;

  std::string print(const Instruction *x, unsigned depth, bool top) {
    if (x->op == Opcode::Input)
      return std::string(1, builtinName(x->builtin()));
    if (x->op == Opcode::Param)
      return f.params[x->index].name;
    if (x->op == Opcode::Const) {
      if (auto k = uniformConstantValue(x))
        return formatShortest(*k);
      return "vec3(" + formatShortest(x->constant[0]) + ", " + formatShortest(x->constant[1]) + ", " +
             formatShortest(x->constant[2]) + ")";
    }
    if (!top && !x->name.empty())
      return x->name;
    if (depth == 0)
      return "...";
    if (x->op == Opcode::Splat)
      return print(x->operands[0], depth, top);
    auto child = [&](unsigned k, bool rightOfSameLevel = false) {
      const Instruction *o = x->operands[k];
      while (o->op == Opcode::Splat)
        o = o->operands[0];
      std::string s = print(o, depth - 1, false);
      bool named = !o->name.empty() || o->op == Opcode::Input || o->op == Opcode::Param || o->op == Opcode::Const;
      int mine = precedence(x->op), theirs = named ? 5 : precedence(o->op);
      if (theirs < mine || (rightOfSameLevel && theirs == mine && (x->op == Opcode::Sub || x->op == Opcode::Div)))
        s = "(" + s + ")";
      return s;
    };
    switch (x->op) {
    case Opcode::Add: return child(0) + " + " + child(1, true);
    case Opcode::Sub: return child(0) + " - " + child(1, true);
    case Opcode::Mul: return child(0) + " * " + child(1, true);
    case Opcode::Div: return child(0) + " / " + child(1, true);
    case Opcode::Pow: return child(0) + "^" + child(1, true);
    case Opcode::Neg: return "-" + child(0);
    case Opcode::Dot:
      if (x->operands[0]->op == Opcode::Input && x->operands[1]->op == Opcode::Input)
        return child(0) + "." + child(1);
      break;
    case Opcode::Extract: return child(0) + "." + std::string(1, "xyz"[x->index]);
    default: break;
    }
    std::string call = std::string(opcodeName(x->op)) + "(";
    for (unsigned k = 0; k < x->numOperands; ++k)
      call += (k ? ", " : "") + print(x->operands[k], depth - 1, false);
    return call + ")";
  }
};

} // namespace

std::string describeExpression(const Function &f, const Instruction *inst, unsigned maxDepth) {
  return Printer{f}.print(inst, maxDepth, true);
}

} // namespace brdf
