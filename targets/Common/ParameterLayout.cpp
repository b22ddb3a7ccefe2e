#include "ParameterLayout.h"
#include <algorithm>

namespace brdf {

static unsigned roundUp(unsigned value, unsigned multiple) { return (value + multiple - 1) / multiple * multiple; }

ParameterBufferLayout layoutParameters(const Function &f, BufferLayout layout) {
  // std140 (OpenGL 4.6 core, 7.6.2.2, rules 1 and 3): a float aligns to 4,
  // a vec3 to 16. HLSL ("Packing Rules for Constant Variables"): members
  // pack into 16-byte registers in order, and one that would cross a
  // register boundary starts the next register; a float3 may follow a
  // float at offset 4, where std140 moves it to 16. WGSL (W3C WGSL, 13.4
  // "Memory Layout"): AlignOf(vec3<f32>) = 16, AlignOf(f32) = 4, as std140
  // for these members; a struct's size is its end rounded up to its
  // largest alignment.
  ParameterBufferLayout out;
  unsigned end = 0, alignment = 4;
  for (const Parameter &p : f.params) {
    unsigned size = p.type() == Type::Vec3 ? 12 : 4;
    unsigned offset = end;
    unsigned align = p.type() == Type::Vec3 ? 16 : 4;
    alignment = std::max(alignment, align);
    if (layout == BufferLayout::Std140 || layout == BufferLayout::WgslUniform)
      offset = roundUp(end, align);
    else if (offset / 16 != (offset + size - 1) / 16)
      offset = roundUp(offset, 16);
    out.offsets.push_back(offset);
    end = offset + size;
  }
  out.size = roundUp(end, layout == BufferLayout::WgslUniform ? alignment : 16);
  return out;
}

const char *bufferLayoutName(BufferLayout layout) {
  switch (layout) {
  case BufferLayout::Std140: return "std140";
  case BufferLayout::HlslConstantBuffer: return "hlsl-cbuffer";
  case BufferLayout::WgslUniform: return "wgsl-uniform";
  }
  return "std140";
}

} // namespace brdf
