// Presets (uniforms/preset.h): JSON from disk, possibly hand-edited or from
// someone else, applied to a table of every kind of uniform. Whatever it
// holds, the load reports problems in words; what it wrote back reads again.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "uniforms/preset.h"

namespace {

ps::live::ReflectedUniform uniform(const char* name, GLenum type, int arraySize = 1) {
  ps::live::ReflectedUniform u;
  u.name = name;
  u.type = type;
  u.arraySize = arraySize;
  u.isArray = arraySize > 1;
  if (ps::live::isSampler(type)) u.textureUnits.assign(std::size_t(arraySize), 0);
  return u;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ps::live::UniformTable table;
  table.update({uniform("colour", GL_FLOAT_VEC3), uniform("shininess", GL_FLOAT), uniform("count", GL_INT),
                uniform("flag", GL_BOOL), uniform("mask", GL_BOOL_VEC2), uniform("offsets", GL_FLOAT_VEC2, 3),
                uniform("m", GL_FLOAT_MAT3), uniform("big", GL_UNSIGNED_INT), uniform("tex", GL_SAMPLER_2D)},
               {});
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  (void)ps::live::applyPresetJson(text, "fuzz", table);
  // What the table now holds must survive a round trip.
  const std::string saved = ps::live::presetJson(table);
  ps::live::UniformTable again = table;
  if (!ps::live::applyPresetJson(saved, "round trip", again).ok()) __builtin_trap();
  return 0;
}
