#include "brdf/IssueBound.h"
#include <algorithm>
#include <cstdint>
#include <sstream>
#include <vector>

namespace brdf {

double LoopIssueCount::cycles() const {
  return std::max({double(multiplies) / 2, double(adds) / 2, dividerCycles, double(vector) / 4});
}

namespace {

struct Instruction {
  std::uint64_t address = 0;
  std::string mnemonic, operands;
  bool jump = false;
  std::uint64_t target = 0; // a jump's destination, where objdump gives one
};

bool startsWith(const std::string &s, const char *prefix) { return s.rfind(prefix, 0) == 0; }

// The divider's cycles for one instruction (0 for anything else): the
// 512-bit figures, halved for ymm and quartered for xmm and scalar forms.
double dividerCost(const Instruction &i) {
  double zmm = 0;
  if (startsWith(i.mnemonic, "vdivps") || startsWith(i.mnemonic, "vdivss"))
    zmm = 2.5;
  else if (startsWith(i.mnemonic, "vsqrtps") || startsWith(i.mnemonic, "vsqrtss"))
    zmm = 4.5;
  else if (startsWith(i.mnemonic, "vdivpd") || startsWith(i.mnemonic, "vdivsd"))
    zmm = 4.0;
  else if (startsWith(i.mnemonic, "vsqrtpd") || startsWith(i.mnemonic, "vsqrtsd"))
    zmm = 7.5;
  if (zmm == 0)
    return 0;
  if (i.operands.find("%zmm") != std::string::npos)
    return zmm;
  if (i.operands.find("%ymm") != std::string::npos)
    return zmm / 2;
  return zmm / 4;
}

void count(const Instruction &i, LoopIssueCount &c) {
  ++c.instructions;
  const std::string &m = i.mnemonic;
  bool vectorRegister = i.operands.find("mm") != std::string::npos || i.operands.find("%k") != std::string::npos;
  bool memory = i.operands.find('(') != std::string::npos;
  bool plainMove = startsWith(m, "vmov") || startsWith(m, "vbroadcast") || startsWith(m, "vpbroadcast");
  if (!vectorRegister || (plainMove && memory))
    return; // scalar integer work, a load or a store: other ports
  ++c.vector;
  if (startsWith(m, "vmul") || startsWith(m, "vfmadd") || startsWith(m, "vfmsub") || startsWith(m, "vfnmadd") ||
      startsWith(m, "vfnmsub"))
    ++c.multiplies;
  else if (startsWith(m, "vadd") || startsWith(m, "vsub") || startsWith(m, "vmin") || startsWith(m, "vmax"))
    ++c.adds;
  c.dividerCycles += dividerCost(i);
}

} // namespace

std::optional<LoopIssueCount> largestLoopIssueCount(const std::string &disassembly, const std::string &function) {
  std::istringstream lines(disassembly);
  std::string line;
  bool inside = false;
  std::vector<Instruction> body;
  while (std::getline(lines, line)) {
    // "0000000000401230 <name>:" opens a function; a blank line ends it.
    if (!line.empty() && line.back() == ':' && line.find(" <") != std::string::npos) {
      if (inside)
        break;
      inside = line.find(function) != std::string::npos;
      continue;
    }
    if (!inside)
      continue;
    // "  401234:\tvmulps %zmm1,%zmm2,%zmm3" (objdump --no-show-raw-insn).
    size_t colon = line.find(":\t");
    if (colon == std::string::npos)
      continue;
    Instruction i;
    try {
      i.address = std::stoull(line.substr(0, colon), nullptr, 16);
    } catch (...) {
      continue;
    }
    std::istringstream fields(line.substr(colon + 2));
    fields >> i.mnemonic;
    std::getline(fields >> std::ws, i.operands);
    i.jump = !i.mnemonic.empty() && i.mnemonic[0] == 'j';
    if (i.jump) {
      try {
        i.target = std::stoull(i.operands, nullptr, 16);
      } catch (...) {
        i.target = 0; // an indirect jump
      }
    }
    body.push_back(i);
  }
  std::optional<LoopIssueCount> best;
  for (size_t j = 0; j < body.size(); ++j) {
    const Instruction &back = body[j];
    if (!back.jump || back.target == 0 || back.target >= back.address)
      continue;
    LoopIssueCount c;
    bool returns = false;
    for (size_t k = 0; k <= j; ++k)
      if (body[k].address >= back.target) {
        count(body[k], c);
        returns |= startsWith(body[k].mnemonic, "ret");
        c.jumpsInside += k < j && body[k].jump;
      }
    // A range holding the function's return is not a loop but a jump back
    // from code placed after it (a cold block).
    if (!returns && (!best || c.instructions > best->instructions))
      best = c;
  }
  return best;
}

} // namespace brdf
