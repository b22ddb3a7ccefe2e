// Hand-written GLSL of examples/ward-anisotropic.brdf.
uniform vec3 rho_d = vec3(0.3);
uniform float rho_s = 0.1;
uniform float ax = 0.15;
uniform float ay = 0.45;
vec3 brdf_baseline(vec3 I, vec3 O, vec3 N, vec3 T, vec3 B) {
  vec3 H = normalize(I + O);
  float hx = dot(H, T) / ax, hy = dot(H, B) / ay, NoH = dot(N, H);
  float spec = rho_s * exp(-(hx * hx + hy * hy) / (NoH * NoH)) /
               (4.0 * 3.14159265 * ax * ay * sqrt(max(dot(N, I) * dot(N, O), 1e-8)));
  return rho_d / 3.14159265 + spec;
}
