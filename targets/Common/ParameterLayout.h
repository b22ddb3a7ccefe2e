// Where each parameter lies in the buffer an engine fills: GLSL's std140
// uniform block, HLSL's constant-buffer packing or WGSL's uniform buffer. The reflection reports
// these offsets, so an engine writes the values without a shader compiler.
#pragma once
#include "brdf/Function.h"
#include <vector>

namespace brdf {

enum class BufferLayout {
  Std140,             // GLSL uniform blocks: a vec3 starts on a 16-byte boundary
  HlslConstantBuffer, // HLSL cbuffers: 16-byte registers, a vector never straddles two
  // WGSL's uniform address space: a vec3<f32> aligns to 16 as in std140,
  // but the struct's size rounds up to its largest member alignment (4
  // where every member is an f32), not to 16.
  WgslUniform,
};

struct ParameterBufferLayout {
  std::vector<unsigned> offsets; // bytes from the buffer's start, one per parameter
  unsigned size = 0;             // bytes to allocate: the end, rounded up to 16 (WGSL: to the struct's alignment)
};

// Parameters in declaration order, each a float (a bool is a float 1 or 0)
// or a three-float colour, as both shader targets declare them.
ParameterBufferLayout layoutParameters(const Function &f, BufferLayout layout);

// "std140", "hlsl-cbuffer" or "wgsl-uniform": the reflection's name for a layout.
const char *bufferLayoutName(BufferLayout layout);

} // namespace brdf
