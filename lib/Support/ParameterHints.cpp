#include "brdf/ParameterHints.h"

namespace brdf {

bool spansTwoDecades(double lo, double hi) { return lo > 0 && hi >= 100 * lo; }

} // namespace brdf
