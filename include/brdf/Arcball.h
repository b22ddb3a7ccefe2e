// The studio's mouse: an arcball (Shoemake) that turns the mesh, and a
// drag that moves the point light around the origin at a fixed distance.
// Quaternions are (w, x, y, z), as RenderSettings::rotation.
#pragma once
#include <array>

namespace brdf {

using Quaternion = std::array<float, 4>;

// The rotation that takes the arcball point under (x0, y0) to the one under
// (x1, y1), in normalised window coordinates ([-1, 1], y up), expressed in
// world space for a camera at `camera` looking at the origin with +y up.
Quaternion arcballRotation(float x0, float y0, float x1, float y1, const std::array<float, 3> &camera);
// a then b: the rotation b * a, normalised.
Quaternion compose(const Quaternion &a, const Quaternion &b);

// The light after a drag of (dx, dy) in normalised window units: a full
// width turns it half a circle about +y, a full height a quarter circle
// in elevation (kept 1 degree off the poles); its distance stays.
std::array<float, 3> dragLight(const std::array<float, 3> &light, float dx, float dy);

} // namespace brdf
