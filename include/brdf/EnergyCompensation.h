// Energy compensation for a recognised microfacet lobe (docs/sampling.md),
// Kulla & Conty 2017: a single-scattering microfacet lobe loses the energy
// of the light that scatters more than once between the microfacets, most
// at high roughness. With E(mu) the lobe's directional albedo under white
// Fresnel and E_avg = 2 integral of E(mu) mu dmu, the term
//   f_ms(I, O) = (1 - E(mu_i)) (1 - E(mu_o)) / (pi (1 - E_avg))
// restores it: a furnace of the compensated lobe with white Fresnel gives 1.
// E is tabulated at compile time from the formula's own lobe (its D, its G,
// with fresnel() made 1), over mu and over the one parameter that drives the
// lobe, and fitted by a polynomial that every target prints as arithmetic.
#pragma once
#include "brdf/Expected.h"
#include "brdf/Function.h"
#include "brdf/Remark.h"
#include <vector>

namespace brdf {

struct EnergyCompensationReport {
  unsigned muSamples = 0, parameterSamples = 0, directionsPerEntry = 0; // the table's size
  double maxFitError = 0;  // |fit - table| at the table's entries
  std::string drivenBy;    // the parameter the table runs over, or "" (a fixed lobe)
};

// Adds the compensation term of every recognised GGX, Beckmann or
// Blinn-Phong lobe of `f` to its result. Fails, leaving `f` unchanged, where
// there is no such lobe, or where a lobe (fresnel() aside) depends on more
// than one parameter. Remarks, if given, say what was tabulated.
Status compensateEnergy(Function &f, std::vector<Remark> *remarks = nullptr,
                        std::vector<EnergyCompensationReport> *reports = nullptr);

} // namespace brdf
