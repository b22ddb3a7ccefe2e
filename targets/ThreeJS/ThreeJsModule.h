// What every three.js module brdf-emit writes shares, whichever renderer
// it is for (the threejs target's ShaderMaterial for WebGLRenderer, the
// threejs-tsl target's NodeMaterial for WebGPURenderer): the JavaScript
// that sets a parameter by its source name. Both materials keep their
// parameters in `material.uniforms[UNIFORM]`, objects with a `value`
// (a ShaderMaterial's uniforms, TSL's uniform nodes).
#pragma once
#include <string_view>

namespace brdf {

// setParameter(material, name, value) and its setVector helper, as
// JavaScript, ending with a blank line.
std::string_view threeJsParameterSetters();

} // namespace brdf
