// WGSL's spelling of the shared C-like printer: f32 and vec3<f32>, `let`
// locals with their types, `fn name(x: T) -> T`, select(f, t, c) for `?:`,
// parentheses between && and ||, no overloaded helpers, and constant
// arguments (a function that rewrites its directions takes them under
// other names). The WGSL target prints with it.
#pragma once
#include "CLikeEmitter.h"

namespace brdf {

// WGSL's spelling of the call-like operations (WgslOperations.def).
const OperationTable &wgslOperations();

class WgslEmitter : public CLikeEmitter {
public:
  WgslEmitter() : CLikeEmitter(wgslOperations()) {}

  // "struct T {\n  member: TYPE,\n ...}\n", each member with `comments[i]`
  // after it when given.
  std::string parameterStructDeclaration(const Function &f, const std::vector<std::string> &names) const override;
  std::string structDeclaration(const std::string &type, const Function &f, const std::vector<std::string> &names,
                                const std::vector<std::string> &comments) const;
  std::string type(Type t) const { return typeName(t); }

protected:
  std::string typeName(Type t) const override { return t == Type::Float ? "f32" : "vec3<f32>"; }
  bool isReserved(const std::string &name) const override;
  std::string floatLiteral(double value) const override;
  std::string declareLocal(Type t, const std::string &name, const std::string &value) const override;
  std::string functionHeader(Type result, const std::string &name, const std::vector<Argument> &args) const override;
  bool hasConditionalOperator() const override { return false; }
  bool logicalOperatorsNeedParentheses() const override { return true; }
  bool argumentsAreMutable() const override { return false; }
  bool hasOverloading() const override { return false; }
  // The parameters are members of one struct (the uniform buffer's, or the
  // --params=struct argument): never prefixed, only made legal.
  std::string parameterName(const std::string &sourceName) const override { return legalIdentifier(sourceName); }
};

} // namespace brdf
