// The driver-log parser (shader/diagnostics.h) on any bytes: a log is the
// driver's text, which varies by vendor and version, so nothing in it may
// crash the parser or make it read past the text.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "shader/diagnostics.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view log(reinterpret_cast<const char*>(data), size);
  for (const auto& d : ps::live::parseDriverLog(log, {"root.frag", "common.glsl", "lights.glsl"}))
    (void)ps::live::formatDiagnostic(d);
  (void)ps::live::parseDriverLog(log, {});
  return 0;
}
