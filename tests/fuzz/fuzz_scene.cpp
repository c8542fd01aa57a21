// Scene files (scene/scene_file.h) may be a stranger's: any text either
// fails in words or gives a scene whose written JSON reads back to the same
// text.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "scene/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto scene = ps::scene::parseSceneFile(text, "/fuzz/scene.json");
  if (!scene) return 0;
  const std::string json = ps::scene::sceneFileJson(*scene);
  auto again = ps::scene::parseSceneFile(json, "/fuzz/scene.json");
  if (!again || ps::scene::sceneFileJson(*again) != json) __builtin_trap();
  return 0;
}
