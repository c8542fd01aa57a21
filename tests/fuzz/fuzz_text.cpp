// The text sniff (watch/text_file.h) that keeps binary files out of the
// compiler: its UTF-8 walk must stay inside the bytes for any input.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "watch/text_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)ps::live::whyNotText(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
