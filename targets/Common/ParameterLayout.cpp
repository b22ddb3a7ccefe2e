#include "ParameterLayout.h"

namespace brdf {

static unsigned roundUp(unsigned value, unsigned multiple) { return (value + multiple - 1) / multiple * multiple; }

ParameterBufferLayout layoutParameters(const Function &f, BufferLayout layout) {
  // std140 (OpenGL 4.6 core, 7.6.2.2, rules 1 and 3): a float aligns to 4,
  // a vec3 to 16. HLSL ("Packing Rules for Constant Variables"): members
  // pack into 16-byte registers in order, and one that would cross a
  // register boundary starts the next register; a float3 may follow a
  // float at offset 4, where std140 moves it to 16.
  ParameterBufferLayout out;
  unsigned end = 0;
  for (const Parameter &p : f.params) {
    unsigned size = p.type() == Type::Vec3 ? 12 : 4;
    unsigned offset = end;
    if (layout == BufferLayout::Std140)
      offset = roundUp(end, p.type() == Type::Vec3 ? 16 : 4);
    else if (offset / 16 != (offset + size - 1) / 16)
      offset = roundUp(offset, 16);
    out.offsets.push_back(offset);
    end = offset + size;
  }
  out.size = roundUp(end, 16);
  return out;
}

const char *bufferLayoutName(BufferLayout layout) {
  return layout == BufferLayout::Std140 ? "std140" : "hlsl-cbuffer";
}

} // namespace brdf
