// Prints a function as textual IR (.bir); IRParser reads it back.
#pragma once
#include "brdf/Function.h"
#include <string>
#include <vector>

namespace brdf {

std::string printFunction(const Function &f);

// The printed name of each instruction (without '%'), indexed like
// f.body: the source variable's name where it has one (made unique with
// .1, .2, ...), otherwise a number counting from 0.
std::vector<std::string> assignValueNames(const Function &f);

} // namespace brdf
