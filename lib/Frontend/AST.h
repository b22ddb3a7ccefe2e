// The syntax tree the grammar builds and Sema lowers to IR. Nodes live in
// one vector and refer to children by index, so no stage recurses through
// a deep tree and destruction is flat.
#pragma once
#include "brdf/Diagnostic.h"
#include <string>
#include <vector>

namespace brdf::ast {

enum class NodeKind { Number, Name, Pi, Bool, Call, Unary, Binary, Select, Index };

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
  std::vector<std::string> functionParams;
  std::vector<SourceRange> functionParamRanges;
  SourceRange range;
};

struct Program {
  std::vector<Node> nodes;
  std::vector<Stmt> stmts;
};

} // namespace brdf::ast
