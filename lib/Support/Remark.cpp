#include "brdf/Remark.h"

namespace brdf {

std::string formatRemark(const std::string &file, const Remark &remark) {
  std::string where = file;
  if (remark.loc.valid())
    where += ":" + std::to_string(remark.loc.line) + ":" + std::to_string(remark.loc.column);
  return where + ": remark: " + remark.pass + ": " + remark.message;
}

} // namespace brdf
