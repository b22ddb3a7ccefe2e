// How one target spells each call-like IR operation. Each target owns its
// table, a <Target>Operations.def in its own folder (MaterialX ShaderGen's
// per-language implementation tables), so adding a target or changing one
// target's spelling touches no shared file; the shared printer only looks
// forms up, and knows no target by name.
#pragma once
#include "brdf/Opcode.h"
#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace brdf {

// One row of a target's table: the form with $0 $1 $2 for the operands,
// $d for the instruction's immediate, and $h for a helper function of the
// target's own that the printer defines from the operation's one IR
// definition (brdf/Expansions.h): `$h($0, $1)` marks an operation "print
// as a helper" (GLSL's fresnel), and the printer names it (brdf_fresnel,
// with the prefix and, without overloading, the vec3 suffix).
struct OperationSpelling {
  Opcode op;
  std::string_view form;
};
// The row syntax of every <Target>Operations.def:
//   static const OperationSpelling rows[] = {
//   #include "GlslOperations.def"
//   };
#define BRDF_SPELLING(Op, Form) ::brdf::OperationSpelling{::brdf::Opcode::Op, Form},

class OperationTable {
public:
  template <std::size_t N> explicit OperationTable(const OperationSpelling (&rows)[N]) {
    for (const OperationSpelling &row : rows)
      forms_[unsigned(row.op)] = row.form;
  }
  // "" when this target does not spell the opcode as a call (the printer
  // handles it structurally).
  std::string_view form(Opcode op) const { return forms_[unsigned(op)]; }
  // The form with the operands (and the immediate, and the helper's name)
  // substituted.
  std::string spell(Opcode op, const std::vector<std::string> &operands, unsigned immediate = 0,
                    std::string_view helper = {}) const;
  // Whether the form calls a helper ($h) this target defines.
  bool callsHelper(Opcode op) const { return form(op).starts_with("$h"); }
  // This table with one form replaced (a test's target, or a variant).
  OperationTable withForm(Opcode op, std::string_view form) const {
    OperationTable t = *this;
    t.forms_[unsigned(op)] = form;
    return t;
  }
  // Whether some form calls `name(` unqualified: a parameter of that name
  // would hide the function (a uniform `normalize` in GLSL), so the
  // printer renames it. A qualified call (C++'s `detail::normalize`) and
  // a placeholder (`$d(`) do not count.
  bool callsUnqualified(std::string_view name) const;

private:
  std::array<std::string_view, kOpcodeCount> forms_{};
};

// Opcodes the printer handles without a table.
bool isStructuralOpcode(Opcode op);

} // namespace brdf
