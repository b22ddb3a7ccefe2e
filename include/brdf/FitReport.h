// brdf-fit --report=DIR (docs/fitting.md): what a person looks at to judge
// a fit to a MERL table, as BRDF Explorer and Ngan et al. 2005 show it --
// theta_h slices of the measured table against the fit at several theta_d,
// and a sphere of each (the CPU renderer, brdf-render's camera and light) --
// with a page that puts them side by side.
#pragma once
#include "brdf/Expected.h"
#include "brdf/Fit.h"
#include "brdf/MeasuredData.h"

namespace brdf {

// Writes DIR/slices.png, DIR/fit.png, DIR/measured.png and DIR/report.md
// (DIR is made if missing). `model` is the fitted BRDF, `tableName` how the
// page names the table. Fails with an error.
Status writeFitReport(const std::string &dir, const Function &model, const FitResult &fit, const MerlTable &table,
                      const std::string &tableName);

} // namespace brdf
