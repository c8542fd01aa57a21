// The #include expander (shader/shader_source.h) on a little file system
// made from the input: the bytes are cut at each "\n//@file\n" into a.frag,
// b.glsl, c.glsl, ... so includes may name each other, themselves, missing
// files or nonsense, and the limits (depth, size, strings) are reached.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include "shader/shader_source.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::map<std::string, std::string> files;
  const std::string_view cut = "\n//@file\n";
  std::size_t start = 0;
  for (int n = 0; start <= input.size(); ++n) {
    const std::size_t end = std::min(input.find(cut, start), input.size());
    const std::string name = n == 0 ? "a.frag" : std::string(1, char('a' + n % 26)) + ".glsl";
    files["dir/" + name] = std::string(input.substr(start, end - start));
    start = end + cut.size();
  }
  const ps::live::FileReader read = [&](const std::filesystem::path& p) -> ps::Result<std::string> {
    const auto it = files.find(p.lexically_normal().string());
    if (it == files.end()) return ps::fail("no such file");
    return it->second;
  };
  ps::live::IncludeLimits limits;
  limits.maxTotalBytes = 1 << 16;  // small, so the fuzzer reaches the limit often
  limits.maxStrings = 64;
  if (auto e = ps::live::expandIncludes("dir/a.frag", read, limits)) {
    std::size_t lines = 0;
    for (const auto& s : e->strings) lines += static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
    // Every line of the expanded text has its origin.
    if (lines != e->lines.size()) __builtin_trap();
  }
  return 0;
}
