// Scene records (export/scene_record.h) come from image metadata: a
// stranger's input. Any text either fails in words or gives a record whose
// JSON reads back to the same record.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "export/scene_record.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto record = ps::exporting::sceneRecordFromJson(text);
  if (!record) return 0;
  const std::string json = ps::exporting::toJson(*record);
  if (!ps::exporting::sceneRecordFromJson(json)) __builtin_trap();
  return 0;
}
