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
  // How many names one compilation looks for "did you mean" suggestions for.
  static constexpr unsigned kSuggestionLimit = 50;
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
  void allowWarnings(const ast::Stmt &s);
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
  // An error for an undeclared L or V used as a vector (they are float
  // parameters): true when `node` holds one and the error was given.
  bool reportLightOrViewAsVector(int node);
  // The power `base ^ exponent` (also pow() and ², ³): e^x is exp(x), and a
  // direction to a power warns (language.md v1.2).
  Instruction *lowerPower(const ast::Node &power, int baseNode, int exponentNode);
  bool isDirectionValued(Instruction *value);
  std::vector<signed char> directionValued_; // by instruction id: 1, 0, or -1 not known yet
  std::string describe(int node) const;
  // The source text of a one-line node; empty for a node over several lines.
  std::string_view sourceText(const ast::Node &n) const;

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
  // "Did you mean" searches left (as clang's -fspell-checking-limit): a
  // file with thousands of unknown names gets suggestions for the first
  // ones instead of a search quadratic in the number of names.
  unsigned suggestionsLeft_ = kSuggestionLimit;
  size_t skippedCallNotes_ = 0; // call-chain notes left out of the current error
  // Operations lowered inside user-function expansions so far, against
  // FrontendOptions::maxExpandedOperations (a chain of functions that each call the
  // previous twice doubles at every step).
  size_t expandedOperations_ = 0;
  size_t maxExpandedOperations_ = 0;
  bool expansionLimitReported_ = false;
  // Parameter name -> index in f_.params, for the name lookup of every use
  // (Function::findParam is linear: 20 000 implicit parameters made it
  // quadratic). Sema is the only one adding parameters while it runs.
  std::unordered_map<std::string, unsigned> paramIndex_;
  int paramIndexOf(const std::string &name) const {
    auto it = paramIndex_.find(name);
    return it == paramIndex_.end() ? -1 : int(it->second);
  }
  std::vector<std::string> suggestionCandidates(const Locals *locals) const;
  std::string suggest(const std::string &name, const std::vector<std::string> &candidates);
  const std::unordered_set<uint32_t> *linesToSkip_ = nullptr;
  std::unordered_set<std::string> failedNames_; // bindings whose statement had an error
  // Lowercase builtin aliases (n, h, ...) a parameter or binding took over.
  std::unordered_set<std::string> shadowedAliases_;
  bool hemisphere_ = false; // @hemisphere
};

} // namespace brdf
