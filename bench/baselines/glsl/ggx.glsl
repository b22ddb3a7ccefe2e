// Hand-written GLSL of examples/ggx.brdf, as an engine programmer writes it.
uniform float alpha = 0.3;
uniform float f0 = 0.04;
uniform vec3 kd = vec3(0.5);
vec3 brdf_baseline(vec3 I, vec3 O, vec3 N) {
  vec3 H = normalize(I + O);
  float NoI = dot(N, I), NoO = dot(N, O), NoH = dot(N, H), OoH = dot(O, H);
  float a2 = alpha * alpha;
  float t = NoH * NoH * (a2 - 1.0) + 1.0;
  float D = a2 / (3.14159265 * t * t);
  float gI = 2.0 * NoI / (NoI + sqrt(a2 + (1.0 - a2) * NoI * NoI));
  float gO = 2.0 * NoO / (NoO + sqrt(a2 + (1.0 - a2) * NoO * NoO));
  float m = 1.0 - OoH, m2 = m * m;
  float F = f0 + (1.0 - f0) * m2 * m2 * m;
  return kd / 3.14159265 + D * gI * gO * F / max(4.0 * NoI * NoO, 1e-6);
}
