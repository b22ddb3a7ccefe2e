#include "brdf/OutputFile.h"
#include "brdf/Render.h"
#include <algorithm>
#include <cmath>
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

namespace brdf {

std::vector<unsigned char> toneMap(const LinearImage &image, const RenderSettings &s) {
  std::vector<unsigned char> out(size_t(image.width) * image.height * 4);
  for (size_t i = 0; i < size_t(image.width) * image.height; ++i) {
    for (int c = 0; c < 3; ++c) {
      bool covered = image.rgba[i * 4 + 3] != 0;
      double v = covered ? image.rgba[i * 4 + size_t(c)] * s.exposure : s.background[size_t(c)];
      v = std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.0; // NaN shows as black
      double encoded = s.gamma > 0 ? std::pow(v, 1.0 / s.gamma)
                                   : (v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055);
      out[i * 4 + size_t(c)] = (unsigned char)std::lround(encoded * 255);
    }
    out[i * 4 + 3] = 255;
  }
  return out;
}

NonFinitePixels findNonFinitePixels(const LinearImage &image) {
  NonFinitePixels found;
  for (size_t i = 0; i < size_t(image.width) * image.height; ++i) {
    const float *p = &image.rgba[i * 4];
    if (p[3] == 0 || (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])))
      continue;
    if (found.count++ == 0) {
      found.x = unsigned(i % image.width);
      found.y = unsigned(i / image.width);
    }
  }
  return found;
}

Status writePfm(const std::string &path, const LinearImage &image, const RenderSettings &s) {
  std::string bytes = "PF\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n-1.0\n";
  // PFM stores rows bottom to top, little-endian floats (scale -1).
  for (unsigned y = image.height; y-- > 0;)
    for (unsigned x = 0; x < image.width; ++x)
      for (int c = 0; c < 3; ++c) {
        float v = image.rgba[(size_t(y) * image.width + x) * 4 + size_t(c)] * s.exposure;
        bytes.append(reinterpret_cast<const char *>(&v), sizeof v);
      }
  return writeFileAtomically(path, bytes);
}

Status writePng(const std::string &path, unsigned width, unsigned height, const std::vector<unsigned char> &rgba) {
  std::string bytes;
  auto append = [](void *context, void *data, int size) {
    static_cast<std::string *>(context)->append(static_cast<const char *>(data), size_t(size));
  };
  if (!stbi_write_png_to_func(append, &bytes, int(width), int(height), 4, rgba.data(), int(width * 4)))
    return failure("cannot encode the PNG");
  return writeFileAtomically(path, bytes);
}

} // namespace brdf
