// Semantic analysis of a parsed program: binds names, checks types and
// lowers each statement to IR (language.md, "Types" to "Functions").
#pragma once
#include "AST.h"
#include "brdf/Frontend.h"
#include "brdf/IRBuilder.h"
#include <unordered_map>
#include <unordered_set>

namespace brdf {

class Sema {
public:
  Sema(const ast::Program &program, const SourceBuffer &source, DiagnosticEngine &diags, Function &function);
  void run(const FrontendOptions &options);
  // After syntax errors a name's binding may have been lost with its line:
  // then undefined names become parameters without a warning.
  void setQuietImplicitParams(bool quiet) { quietImplicitParams_ = quiet; }
  // Statements starting on these lines are skipped (see ParseContext).
  void setLinesToSkip(const std::unordered_set<uint32_t> *lines) { linesToSkip_ = lines; }

private:
  struct Binding {
    Instruction *value;
    SourceRange where;
  };
  using Scope = std::unordered_map<std::string, Binding>;
  struct UserFunction {
    const ast::Stmt *stmt;
    Scope captured; // the names bound where the function is defined
  };
  // While a user function is expanded: its arguments and its scope.
  struct Locals {
    std::unordered_map<std::string, Instruction *> values;
    const Scope *captured = nullptr;
  };
  struct Constant {
    Type type;
    std::array<double, 3> value;
  };

  void declareParam(const ast::Stmt &s);
  void defineFunction(const ast::Stmt &s);
  Instruction *assign(const ast::Stmt &s);
  bool checkNewName(const std::string &name, SourceRange where, const char *what);
  std::optional<Constant> evaluateConstant(int node, unsigned depth);

  Instruction *lower(int root, const Locals *locals);
  Instruction *finishNode(int index, const Locals *locals);
  Instruction *resolveName(const ast::Node &n, const Locals *locals);
  Instruction *lowerCall(const ast::Node &n);
  Instruction *expandUserFunction(const ast::Node &call, size_t index);
  bool expectType(int node, Type want, const std::string &context);
  std::string describe(int node) const;

  const ast::Program &program_;
  const SourceBuffer &source_;
  DiagnosticEngine &diags_;
  Function &f_;
  IRBuilder builder_;
  Scope scope_;
  std::vector<UserFunction> functions_;
  std::unordered_map<std::string, size_t> functionsByName_;
  std::vector<size_t> expansionStack_;
  std::vector<Instruction *> nodeValues_;
  bool quietImplicitParams_ = false;
  const std::unordered_set<uint32_t> *linesToSkip_ = nullptr;
  std::unordered_set<std::string> failedNames_; // bindings whose statement had an error
  // Lowercase builtin aliases (n, h, ...) a parameter or binding took over.
  std::unordered_set<std::string> shadowedAliases_;
};

} // namespace brdf
