// Printing doubles so that they read back to the same value.
#pragma once
#include <string>

namespace brdf {

// The shortest decimal text that parses back to exactly `value` ("0.5",
// "32", "1e-07", "inf", "nan").
std::string formatShortest(double value);

// As formatShortest, but always with a decimal point or exponent, as
// shader languages need for a float literal ("2.0", never "2").
std::string formatFloatLiteral(double value);

// `value` with 17 significant digits, the interpreter's output format.
std::string formatFull(double value);

} // namespace brdf
