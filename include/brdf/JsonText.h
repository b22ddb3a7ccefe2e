// The JSON text the tools write (reflection, manifests, reports).
#pragma once
#include <string>

namespace brdf {

// `j` as indented JSON text with a final newline. A string that is not
// UTF-8 (a file name from the system, a name some older front end let
// through) must not make nlohmann's dump() throw type_error.316: its bad
// bytes are written as U+FFFD. Templated so that this header needs no JSON
// library of its own.
template <class Json> std::string jsonText(const Json &j) {
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

} // namespace brdf
