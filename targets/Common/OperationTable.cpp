#include "OperationTable.h"
#include <cctype>

namespace brdf {

std::string OperationTable::spell(Opcode op, const std::vector<std::string> &operands, unsigned immediate,
                                  std::string_view helper) const {
  std::string_view form = this->form(op);
  std::string out;
  for (size_t i = 0; i < form.size(); ++i) {
    if (form[i] == '$' && i + 1 < form.size() && form[i + 1] >= '0' && form[i + 1] <= '2') {
      out += operands.at(size_t(form[i + 1] - '0'));
      ++i;
    } else if (form[i] == '$' && i + 1 < form.size() && form[i + 1] == 'd') {
      out += std::to_string(immediate);
      ++i;
    } else if (form[i] == '$' && i + 1 < form.size() && form[i + 1] == 'h') {
      out += helper;
      ++i;
    } else {
      out += form[i];
    }
  }
  return out;
}

bool OperationTable::callsUnqualified(std::string_view name) const {
  auto identifierByte = [](char c) { return std::isalnum((unsigned char)c) || c == '_' || c == ':' || c == '$'; };
  for (std::string_view form : forms_)
    for (size_t at = form.find(name); at != std::string_view::npos; at = form.find(name, at + 1))
      if ((at == 0 || !identifierByte(form[at - 1])) && form.substr(at + name.size(), 1) == "(")
        return true;
  return false;
}

bool isStructuralOpcode(Opcode op) {
  switch (op) {
  case Opcode::Const: case Opcode::Param: case Opcode::Input: case Opcode::Neg: case Opcode::Add:
  case Opcode::Sub: case Opcode::Mul: case Opcode::Div: case Opcode::Lt: case Opcode::Le: case Opcode::Gt:
  case Opcode::Ge: case Opcode::Eq: case Opcode::Ne: case Opcode::And: case Opcode::Or: case Opcode::Not:
  case Opcode::Select: case Opcode::Splat: case Opcode::Extract: case Opcode::MakeVec3:
    return true;
  default:
    return false;
  }
}

} // namespace brdf
