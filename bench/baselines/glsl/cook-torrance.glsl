// Hand-written GLSL of examples/cook-torrance.brdf.
uniform vec3 kd = vec3(0.6, 0.4, 0.3);
uniform float ks = 0.5;
uniform float m = 0.3;
uniform float f0 = 0.04;
vec3 brdf_baseline(vec3 I, vec3 O, vec3 N) {
  vec3 H = normalize(I + O);
  float NoH = max(dot(N, H), 1e-4), NoI = dot(N, I), NoO = dot(N, O), OoH = max(dot(O, H), 1e-4);
  float nh2 = NoH * NoH, m2 = m * m;
  float D = exp((nh2 - 1.0) / (nh2 * m2)) / (3.14159265 * m2 * nh2 * nh2);
  float G = min(1.0, min(2.0 * NoH * NoO / OoH, 2.0 * NoH * NoI / OoH));
  float w = 1.0 - OoH, w2 = w * w;
  float F = f0 + (1.0 - f0) * w2 * w2 * w;
  return kd * (1.0 - ks) / 3.14159265 + ks * D * G * F / max(4.0 * NoI * NoO, 1e-6);
}
