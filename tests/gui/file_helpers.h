#pragma once
// What the GUI tests that feed the window files share: writing and reading a
// file whole, and reading a number from an item-map state line.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace ps::test {

inline void writeFile(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

inline std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// "builds=3 ok=0 errors=2 fallback=0" -> the number after key=, or -1.
inline long long stateField(const std::string& state, const std::string& key) {
  const auto at = state.find(key + "=");
  if (at == std::string::npos) return -1;
  try {
    return std::stoll(state.substr(at + key.size() + 1));
  } catch (const std::exception&) {
    return -1;
  }
}

}  // namespace ps::test
