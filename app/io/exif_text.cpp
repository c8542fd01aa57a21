#include "io/exif_text.h"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace ps::io::detail {

namespace {

constexpr std::pair<std::uint16_t, const char*> kTags[] = {
    {0x010D, "DocumentName"}, {0x010E, "ImageDescription"}, {0x010F, "Make"},   {0x0110, "Model"},
    {0x0131, "Software"},     {0x0132, "DateTime"},         {0x013B, "Artist"}, {0x013C, "HostComputer"},
    {0x8298, "Copyright"},
};
constexpr std::uint16_t kAscii = 2;
constexpr char kHeader[] = {'E', 'x', 'i', 'f', 0, 0};

const char* nameOf(std::uint16_t tag) {
  for (const auto& [t, name] : kTags)
    if (t == tag) return name;
  return nullptr;
}

void put16(std::string& out, std::uint16_t v) {
  out += char(v & 0xff);
  out += char(v >> 8);
}
void put32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out += char((v >> (8 * i)) & 0xff);
}

// Reads a TIFF structure in either byte order, refusing anything outside it.
struct Tiff {
  const unsigned char* data;
  std::size_t size;
  bool big;
  bool has(std::size_t at, std::size_t n) const { return at <= size && n <= size - at; }
  std::uint32_t get(std::size_t at, int bytes) const {
    std::uint32_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= std::uint32_t(data[at + (big ? bytes - 1 - i : i)]) << (8 * i);
    return v;
  }
};

}  // namespace

std::string exifSegment(const Metadata& metadata) {
  std::vector<std::pair<std::uint16_t, const std::string*>> entries;
  for (const auto& [tag, name] : kTags)
    for (const auto& [n, value] : metadata)
      if (n == name) entries.emplace_back(tag, &value);
  std::string out(kHeader, sizeof kHeader);
  if (entries.empty()) return {};
  out += "II";
  put16(out, 42);
  put32(out, 8);  // the IFD follows the header
  put16(out, std::uint16_t(entries.size()));
  std::uint32_t dataAt = std::uint32_t(8 + 2 + 12 * entries.size() + 4);
  std::string values;
  for (const auto& [tag, value] : entries) {
    const std::uint32_t count = std::uint32_t(value->size() + 1);  // with its NUL
    put16(out, tag);
    put16(out, kAscii);
    put32(out, count);
    if (count <= 4) {
      std::string inlined = *value;
      inlined.resize(4, '\0');
      out += inlined;
    } else {
      put32(out, dataAt + std::uint32_t(values.size()));
      values += *value;
      values += '\0';
      if (values.size() % 2 != 0) values += '\0';  // TIFF keeps offsets even
    }
  }
  put32(out, 0);  // no next IFD
  return out + values;
}

std::map<std::string, std::string> exifText(const unsigned char* data, std::size_t size) {
  std::map<std::string, std::string> out;
  if (size < sizeof kHeader + 8 || !std::equal(kHeader, kHeader + sizeof kHeader, data)) return out;
  const Tiff t{data + sizeof kHeader, size - sizeof kHeader, data[sizeof kHeader] == 'M'};
  if (t.get(2, 2) != 42) return out;
  const std::uint32_t ifd = t.get(4, 4);
  if (!t.has(ifd, 2)) return out;
  const std::uint32_t count = t.get(ifd, 2);
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::size_t entry = ifd + 2 + 12 * std::size_t(i);
    if (!t.has(entry, 12)) break;
    const char* name = nameOf(std::uint16_t(t.get(entry, 2)));
    const std::uint32_t length = t.get(entry + 4, 4);
    if (name == nullptr || t.get(entry + 2, 2) != kAscii) continue;
    const std::size_t at = length <= 4 ? entry + 8 : t.get(entry + 8, 4);
    if (!t.has(at, length)) continue;
    std::string value(reinterpret_cast<const char*>(t.data + at), length);
    value = value.substr(0, value.find('\0'));
    out[name] = value;
  }
  return out;
}

}  // namespace ps::io::detail
