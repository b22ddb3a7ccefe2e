// eval_grad<double> of the header BRDF_HEADER (namespace brdf::BRDF_NS) at
// the direction pairs on standard input, in brdf-eval --gradient's format:
// "r g b" then three numbers per partial.
#include BRDF_HEADER
#include <cstdio>

int main() {
  namespace b = brdf::BRDF_NS;
  b::Params p;
  std::printf("# r g b");
  for (const char *name : b::gradient_names)
    std::printf(" %s", name);
  std::printf("\n");
  double wi[3], wo[3];
  while (std::scanf("%lf %lf %lf %lf %lf %lf", &wi[0], &wi[1], &wi[2], &wo[0], &wo[1], &wo[2]) == 6) {
    double rgb[3], grad[b::gradient_size][3];
    b::eval_grad<double>(wi, wo, p, rgb, grad);
    std::printf("%.17g %.17g %.17g", rgb[0], rgb[1], rgb[2]);
    for (const auto &g : grad)
      std::printf("  %.17g %.17g %.17g", g[0], g[1], g[2]);
    std::printf("\n");
  }
}
