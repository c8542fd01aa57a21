// The Bezier patch (BPT) parser (render/bpt.h): a user may point the
// program at any teapot-like file; counts in it must not drive allocations
// or reads beyond the text.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "render/bpt.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)ps::render::parseBpt(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.bpt");
  return 0;
}
