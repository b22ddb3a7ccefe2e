// Compares the header's libm-free float sqrt (eval_batch's) with
// std::sqrt bit for bit on every STRIDE-th non-negative float, plus the
// special values; -DSTRIDE=1 checks all 2^31 of them (about 30 s).
#include HEADER
#include <cstdio>
#include <initializer_list>
#ifndef STRIDE
#define STRIDE 1
#endif
int main() {
  long mismatches = 0, checked = 0;
  for (std::uint64_t b = 0; b < 0x7f800000u; b += STRIDE) {
    std::uint32_t bits = std::uint32_t(b);
    float x;
    std::memcpy(&x, &bits, 4);
    float a = brdf::ggx::detail::sqrtWithoutErrno(x), c = std::sqrt(x);
    mismatches += std::memcmp(&a, &c, 4) != 0;
    ++checked;
  }
  for (float x : {0.0f, -0.0f, 1.0f, 4.0f, 0x1p-149f, 0x1p-126f, 3.4028235e38f, INFINITY}) {
    float a = brdf::ggx::detail::sqrtWithoutErrno(x), c = std::sqrt(x);
    mismatches += std::memcmp(&a, &c, 4) != 0;
    ++checked;
  }
  bool nanForNegative = std::isnan(brdf::ggx::detail::sqrtWithoutErrno(-1.0f)) &&
                        std::isnan(brdf::ggx::detail::sqrtWithoutErrno(NAN));
  std::printf("%ld of %ld differ from std::sqrt; NaN below 0: %s\n", mismatches, checked, nanForNegative ? "yes" : "no");
  return mismatches != 0 || !nanForNegative;
}
