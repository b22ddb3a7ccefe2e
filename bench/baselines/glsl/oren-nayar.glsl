// Hand-written GLSL of examples/oren-nayar.brdf.
uniform vec3 rho = vec3(0.8, 0.6, 0.5);
uniform float sigma = 0.5;
vec3 brdf_baseline(vec3 I, vec3 O, vec3 N) {
  float s2 = sigma * sigma;
  float A = 1.0 - 0.5 * s2 / (s2 + 0.33), B = 0.45 * s2 / (s2 + 0.09);
  float NoI = dot(N, I), NoO = dot(N, O);
  vec3 pI = I - N * NoI, pO = O - N * NoO;
  float cosPhi = max(dot(pI, pO) * inversesqrt(max(dot(pI, pI) * dot(pO, pO), 1e-12)), 0.0);
  float cmin = min(NoI, NoO), cmax = max(NoI, NoO);
  float sinAlpha = sqrt(max(1.0 - cmin * cmin, 0.0));
  float tanBeta = sqrt(max(1.0 - cmax * cmax, 0.0)) / max(cmax, 1e-4);
  return rho / 3.14159265 * (A + B * cosPhi * sinAlpha * tanBeta);
}
