#include "base/texture_sampling.h"

#include <cmath>

namespace ps {

std::string_view textureFilterName(TextureFilter filter) {
  switch (filter) {
    case TextureFilter::Nearest: return "nearest";
    case TextureFilter::Linear: return "linear";
    case TextureFilter::Mipmap: return "mipmap";
  }
  return "?";
}

std::string_view textureWrapName(TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::Repeat: return "repeat";
    case TextureWrap::Clamp: return "clamp";
    case TextureWrap::Mirror: return "mirror";
  }
  return "?";
}

std::optional<TextureFilter> textureFilterNamed(std::string_view name) {
  for (auto f : {TextureFilter::Nearest, TextureFilter::Linear, TextureFilter::Mipmap})
    if (textureFilterName(f) == name) return f;
  return std::nullopt;
}

std::optional<TextureWrap> textureWrapNamed(std::string_view name) {
  for (auto w : {TextureWrap::Repeat, TextureWrap::Clamp, TextureWrap::Mirror})
    if (textureWrapName(w) == name) return w;
  return std::nullopt;
}

float srgbToLinear(float encoded) {
  if (encoded <= 0.04045f) return encoded / 12.92f;
  return std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

}  // namespace ps
