// Writing a tool's output file atomically: all of it or nothing.
#pragma once
#include <string>
#include <string_view>

namespace brdf {

// Writes `contents` to `path` ("-" is standard output) through a temporary
// file in the same directory and a rename, so a failed run never leaves a
// partial file and an existing file is replaced only on success. Returns an
// error message, or "" on success.
std::string writeFileAtomically(const std::string &path, std::string_view contents);

// Reads a whole file ("-" is standard input). Returns false with `error` set.
bool readWholeFile(const std::string &path, std::string &contents, std::string &error);

} // namespace brdf
