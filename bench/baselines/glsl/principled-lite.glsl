// Hand-written GLSL of examples/principled-lite.brdf.
uniform vec3 base_color = vec3(0.8, 0.5, 0.3);
uniform float metallic = 0.0;
uniform float roughness = 0.5;
uniform float clearcoat = 0.5;
uniform float clearcoat_gloss = 0.8;
float schlick(float x) { float m = 1.0 - x, m2 = m * m; return m2 * m2 * m; }
float G1(float x, float k2) { return 2.0 * x / (x + sqrt(k2 + (1.0 - k2) * x * x)); }
vec3 brdf_baseline(vec3 I, vec3 O, vec3 N) {
  vec3 H = normalize(I + O);
  float nl = dot(N, I), nv = dot(N, O), nh = dot(N, H), lh = dot(I, H);
  vec3 c = cross(N, H);
  float s2 = dot(c, c);
  float fd90 = 0.5 + 2.0 * lh * lh * roughness;
  vec3 diffuse = base_color / 3.14159265 * (1.0 + (fd90 - 1.0) * schlick(nl)) * (1.0 + (fd90 - 1.0) * schlick(nv)) * (1.0 - metallic);
  float a = roughness * roughness, a2 = a * a, t = a2 * nh * nh + s2;
  float Ds = a2 / (3.14159265 * t * t);
  vec3 f0 = mix(vec3(0.04), base_color, metallic);
  float w = schlick(lh), denom = max(4.0 * nl * nv, 1e-6);
  vec3 specular = (f0 + (1.0 - f0) * w) * Ds * G1(nl, a2) * G1(nv, a2) / denom;
  float ac = mix(0.1, 0.001, clearcoat_gloss), ac2 = ac * ac;
  float Dc = (ac2 - 1.0) / (3.14159265 * log(ac2) * (ac2 * nh * nh + s2));
  float coat = clearcoat * 0.25 * (0.04 + 0.96 * w) * Dc * G1(nl, 0.0625) * G1(nv, 0.0625) / denom;
  return diffuse + specular + coat;
}
