// The uniform annotation parser (uniforms/uniform_annotations.h) on any
// shader text: annotations live in the user's comments, half typed while the
// file is saved, so every prefix of every mistake reaches the parser.
#include <cstddef>
#include <cstdint>
#include <string>

#include "uniforms/uniform_annotations.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  (void)ps::live::scanAnnotations({{"fuzz.frag", text}});
  (void)ps::live::parseNumber(text);
  return 0;
}
