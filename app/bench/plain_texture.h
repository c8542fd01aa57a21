#pragma once
// The image the benchmarks sample instead of the shipped normal map and
// light probe: a flat 4x4 tangent-space normal, (0, 0, 1). The travelling
// binary carries no image decoder, and `bench frames` gives its raw-GL floor
// the same texels, so both draws sample the same thing on every machine.
#include <filesystem>

#include "base/image.h"
#include "base/result.h"

namespace ps::bench {

inline constexpr int kPlainTextureSize = 4;

// Every texel is (0.5, 0.5, 1, 1); the path is ignored (a live::ImageLoader).
Result<Image> plainTexture(const std::filesystem::path& ignored);

}  // namespace ps::bench
