// The syntax tree the grammar builds and Sema lowers to IR. Nodes live in
// one vector and refer to children by index, so no stage recurses through
// a deep tree and destruction is flat.
#pragma once
#include "brdf/Diagnostic.h"
#include <string>
#include <vector>

namespace brdf::ast {

// Magnitude is |e| and ‖e‖ (abs of a float, length of a vec3); Shared is
// the middle operand of a chain `a < b < c` read a second time, the value
// already computed for its one child (which lowering does not visit again).
enum class NodeKind { Number, Name, Bool, Call, Unary, Binary, Select, Index, Magnitude, Shared };

// Operators, named by what they do rather than by token.
enum class Op { Neg, Not, Add, Sub, Mul, Div, Pow, DotProduct, Lt, Le, Gt, Ge, Eq, Ne, And, Or };

struct Node {
  explicit Node(NodeKind kind, Op op = Op::Add) : kind(kind), op(op) {}
  NodeKind kind;
  Op op;
  double number = 0;        // Number; Bool (1 or 0)
  std::string name;         // Name, Call
  std::vector<int> children;
  SourceRange range;        // the whole expression
  SourceLocation opLoc;     // the operator or the called name
  bool parenthesized = false; // written in ( ): `(a < b) < c` is no chain
  bool chain = false;         // the && a comparison chain builds
};

enum class StmtKind { Assign, Expression, Param, FunctionDef, Directive };

struct Stmt {
  explicit Stmt(StmtKind kind) : kind(kind) {}
  StmtKind kind;
  std::string name;            // bound name, parameter, function or directive
  SourceRange nameRange;
  int expr = -1;               // value, default, body; the lhs call for a FunctionDef
  std::string typeName;        // Param: "" (float), "float", "color" or "bool"
  SourceRange typeRange;
  int rangeMin = -1, rangeMax = -1;
  std::string text;            // Directive: its string argument
  bool hasText = false;
  std::vector<std::string> functionParams;   // FunctionDef; Directive: @allow's names
  std::vector<SourceRange> functionParamRanges;
  SourceRange range;
};

struct Program {
  std::vector<Node> nodes;
  std::vector<Stmt> stmts;
};

} // namespace brdf::ast
