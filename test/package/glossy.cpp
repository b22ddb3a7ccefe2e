// glossy.h (generated at -O2, float) against libbrdfc's reference
// interpreter (double) on the source itself.
#include "glossy.h"
#include "paths.h"
#include <brdfc/Compiler.h>
#include <cmath>
#include <cstdio>
#include <string>

bool checkGlossy() {
  brdfc::Compiler compiler;
  brdfc::Result<brdfc::Module> m = compiler.compileFile(std::string(kSourceDir) + "/glossy.brdf");
  if (!m) {
    std::fputs(m.diagnostics.format().c_str(), stderr);
    return false;
  }
  const float wi[3] = {0.3f, 0.1f, 0.948683f}, wo[3] = {-0.2f, 0.2f, 0.959166f};
  float rgb[3];
  brdf::glossy::eval(wi, wo, brdf::glossy::Params{}, rgb);
  std::vector<double> wid(wi, wi + 3), wod(wo, wo + 3);
  brdfc::Result<std::vector<double>> reference = compiler.evaluate(*m, wid, wod);
  bool ok = bool(reference);
  if (!ok)
    std::fputs(reference.diagnostics.format().c_str(), stderr);
  for (int k = 0; ok && k < 3; ++k)
    ok = std::fabs(rgb[k] - (*reference)[k]) <= 1e-5 * std::fabs((*reference)[k]);
  std::printf("glossy.h: f = %.6f %.6f %.6f %s\n", rgb[0], rgb[1], rgb[2], ok ? "ok (libbrdfc agrees)" : "WRONG");
  return ok;
}
