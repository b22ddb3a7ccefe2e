// Hand-written GLSL of examples/paper/blinn-phong-params.brdf (@cosine).
uniform vec3 kd = vec3(0.8, 0.3, 0.2);
uniform float ks = 0.5;
uniform float c = 32.0;
vec3 brdf_baseline(vec3 I, vec3 O, vec3 N) {
  vec3 H = normalize(I + O);
  return kd * max(dot(N, I), 0.0) + ks * pow(max(dot(N, H), 0.0), c);
}
