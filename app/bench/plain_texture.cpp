#include "bench/plain_texture.h"

namespace ps::bench {

Result<Image> plainTexture(const std::filesystem::path&) {
  Image image(kPlainTextureSize, kPlainTextureSize, 4);
  for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
    image.pixels[i] = 0.5f;
    image.pixels[i + 1] = 0.5f;
    image.pixels[i + 2] = 1.0f;
    image.pixels[i + 3] = 1.0f;
  }
  return image;
}

}  // namespace ps::bench
