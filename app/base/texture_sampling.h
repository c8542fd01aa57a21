#pragma once
// How a user texture is sampled (a sampler2D uniform's texture slot): the
// filter, the wrap mode and whether its values are sRGB-encoded. Plain
// values, so that the annotations (@filter, @wrap, @srgb), the renderer and
// the Uniforms panel share one spelling (shaders/README.md, "Annotations").
#include <optional>
#include <string>
#include <string_view>

namespace ps {

enum class TextureFilter {
  Nearest,  // the nearest texel, no mip-maps: texels stay sharp squares
  Linear,   // bilinear between the four nearest texels, no mip-maps
  Mipmap,   // trilinear over mip-maps (the default)
};

enum class TextureWrap {
  Repeat,  // uv 1.25 reads as 0.25 (the default)
  Clamp,   // outside [0,1] the edge texels continue
  Mirror,  // every other repeat is mirrored
};

struct TextureSampling {
  TextureFilter filter = TextureFilter::Mipmap;
  TextureWrap wrap = TextureWrap::Repeat;
  // The file's integer values are sRGB-encoded and are decoded to linear
  // before the shader sees them. Float files (EXR, HDR) are linear already
  // and ignore it.
  bool srgb = false;

  bool operator==(const TextureSampling&) const = default;
};

// "nearest", "linear", "mipmap"; "repeat", "clamp", "mirror".
std::string_view textureFilterName(TextureFilter filter);
std::string_view textureWrapName(TextureWrap wrap);
// The value of that name (lower case, as above); nullopt for any other text.
std::optional<TextureFilter> textureFilterNamed(std::string_view name);
std::optional<TextureWrap> textureWrapNamed(std::string_view name);

// The sRGB transfer function's inverse (IEC 61966-2-1): an encoded value in
// [0,1] to linear light.
float srgbToLinear(float encoded);

}  // namespace ps
