#pragma once
// The values a scene and an output may take, in one place: the command
// line checks its options against them, and a scene record read from an
// image (a stranger's input) is checked against the same ones.
#include <vector>

#include "base/image.h"

namespace ps {

inline const std::vector<int> kSampleChoices{0, 1, 2, 4, 8, 16};
inline const std::vector<int> kSupersampleChoices{1, 2, 4};
inline constexpr int kMaxPlaneQuads = 2048;
// An image side runs from 1 to kMaxImageSide (base/image.h).

}  // namespace ps
