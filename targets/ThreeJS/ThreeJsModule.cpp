#include "ThreeJsModule.h"

namespace brdf {

std::string_view threeJsParameterSetters() {
  return R"js(// Sets the parameter `name` (its source name) of a material createMaterial made.
export function setParameter(material, name, value) {
  const p = reflection.parameters.find((q) => q.name === name);
  if (!p)
    throw new Error(`setParameter: ${reflection.name} has no parameter '${name}' (it has ${reflection.parameters.map((q) => q.name).join(', ') || 'none'})`);
  const uniform = material.uniforms[p.uniform];
  if (p.type === 'color')
    setVector(uniform.value, value, name);
  else if (p.type === 'bool')
    uniform.value = value ? 1 : 0;
  else if (typeof value === 'number' && Number.isFinite(value))
    uniform.value = value;
  else
    throw new Error(`setParameter: '${name}' takes a finite number, not ${value}`);
}

function setVector(target, value, what) {
  const v = typeof value === 'number' ? [value, value, value]
          : Array.isArray(value) ? value
          : value && value.isColor ? [value.r, value.g, value.b]
          : value && value.isVector3 ? [value.x, value.y, value.z] : null;
  if (!v || v.length !== 3 || !v.every((x) => typeof x === 'number' && Number.isFinite(x)))
    throw new Error(`'${what}' takes three finite numbers, not ${value}`);
  if (target.isColor)
    target.setRGB(v[0], v[1], v[2], THREE.LinearSRGBColorSpace);
  else
    target.set(v[0], v[1], v[2]);
}

)js";
}

} // namespace brdf
