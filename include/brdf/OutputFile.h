// Writing a tool's output file atomically: all of it or nothing.
#pragma once
#include "brdf/Expected.h"
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace brdf {

// Writes `contents` to `path` ("-" is standard output). A regular file (or a
// path that does not exist yet) is written through a temporary file in the
// same directory and a rename, so a failed run never leaves a partial file
// and an existing file is replaced only on success; the new file keeps the
// old one's mode. A symbolic link is written through: its target is
// replaced, the link stays. Anything else (/dev/null, /dev/full, a FIFO, a
// terminal) cannot be renamed over and is opened and written in place, with
// write and close errors reported.
Status writeFileAtomically(const std::string &path, std::string_view contents);

// Reads a whole file ("-" is standard input). A directory is an error, not an
// empty file.
Expected<std::string> readWholeFile(const std::string &path);

// True when `a` and `b` name the same existing regular file (through links
// and different spellings): a tool refuses to write its output over its input.
bool isSameRegularFile(const std::string &a, const std::string &b);

// The one rule for the name of a file written for a BRDF (emitAll, scenes,
// brdf_add_shaders): the stem of its source file ("ggx.brdf" -> "ggx"),
// or `fallback` (the BRDF's name) when it has none, sanitised so that it
// is one path component: anything but letters, digits, '-', '_' and '.'
// becomes '_', and it never starts with '.' ("../../etc/x" -> "_._.._etc_x").
std::string outputFileStem(std::string_view sourceFile, std::string_view fallback);

// Writes a set of files into `directory` (created when missing) all or
// nothing: every file is first written into a fresh temporary folder inside
// it, and only when all of them are written are they renamed into place, in
// order (so the last one, a manifest, appears last). On an error nothing in
// `directory` has changed (a folder the call created is removed again).
Status writeFilesAtomically(const std::string &directory,
                                 const std::vector<std::pair<std::string, std::string>> &files);

} // namespace brdf
