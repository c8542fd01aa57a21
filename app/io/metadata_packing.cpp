#include "io/metadata_packing.h"

#include <algorithm>
#include <cctype>
#include <iterator>
#include <optional>
#include <set>
#include <string_view>

namespace ps::io::detail {

// What OpenImageIO 2.4 keeps was found by writing each name alone and
// reading it back.

Container containerOf(ImageFormat format) {
  switch (format) {
    case ImageFormat::Png: return Container::Png;
    case ImageFormat::Exr: return Container::Exr;
    case ImageFormat::Tiff: return Container::Tiff;
    case ImageFormat::Jpeg: return Container::Jpeg;
    case ImageFormat::Hdr: break;
  }
  return Container::None;
}

namespace {

constexpr const char* kCarrier = "ImageDescription";
constexpr std::string_view kPackedHeader = "ProgrammableShading metadata 1 (netstrings: name, value)\n";
// OpenImageIO's TIFF reader returns at most 64 KiB of one text; libjpeg ends
// the whole process on a marker segment over 64 KiB, and Exif shares one
// segment among the names JPEG keeps, so JPEG gets a margin for its headers.
constexpr std::size_t kTiffTextLimit = 65536;
constexpr std::size_t kJpegTextLimit = 60000;

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

// Plain names each format stores and returns unchanged. Others are renamed
// (PNG turns Title into DocumentName, every format Description into
// ImageDescription), dropped (TIFF and JPEG keep no names of their own
// choosing), or read as settings (compression).
bool keepsPlainName(Container c, std::string_view name) {
  static constexpr std::string_view everywhere[] = {"ImageDescription", "Software", "Artist", "Copyright", "Make", "Model"};
  static constexpr std::string_view pngExr[] = {"Comment", "DocumentName", "HostComputer", "Keywords"};
  static constexpr std::string_view tiff[] = {"DocumentName", "HostComputer"};
  auto in = [name](const auto& list) { return std::find(std::begin(list), std::end(list), name) != std::end(list); };
  if (in(everywhere)) return true;
  if (c == Container::Png || c == Container::Exr) return in(pngExr);
  return c == Container::Tiff && in(tiff);
}

// "Owner:name" with an owner nobody else claims. OpenImageIO reads a prefix
// naming a format as that format's own ("png:x" is dropped from EXR,
// "openexr:lineOrder" is a setting), and oiio:, Exif:, IPTC: and the like
// are its own metadata blocks, so only other owners' names go in as they are.
bool hasOwnNamespace(std::string_view name) {
  const auto colon = name.find(':');
  if (colon == 0 || colon == std::string_view::npos) return false;
  const std::string owner(name.substr(0, colon));
  static constexpr std::string_view claimed[] = {"oiio", "openexr", "exr", "tiff", "png", "jpeg", "Exif", "GPS",
                                                 "IPTC", "XMP", "photoshop", "smpte", "ICCProfile"};
  for (std::string_view c : claimed)
    if (iequals(owner, c)) return false;
  return !isOiioFormatName(owner);
}

bool storedAsIs(Container c, std::string_view name) {
  // PNG keywords are 1-79 printable Latin-1 characters; longer ones are cut.
  const bool plain = name.size() <= 79 && std::all_of(name.begin(), name.end(), [](char ch) {
                       return ch >= 0x20 && ch <= 0x7e;
                     });
  if (!plain) return false;
  if (keepsPlainName(c, name)) return true;
  return (c == Container::Png || c == Container::Exr) && hasOwnNamespace(name);
}

void appendNetstring(std::string& out, std::string_view text) {
  out += std::to_string(text.size());
  out += ':';
  out += text;
  out += ',';
}

std::string pack(const Metadata& entries) {
  std::string out(kPackedHeader);
  for (const auto& [name, value] : entries) {
    appendNetstring(out, name);
    appendNetstring(out, value);
    out += '\n';
  }
  return out;
}

std::optional<std::string> readNetstring(std::string_view text, std::size_t& pos) {
  std::size_t length = 0;
  const std::size_t start = pos;
  while (pos < text.size() && std::isdigit(static_cast<unsigned char>(text[pos])) && pos - start < 12)
    length = length * 10 + std::size_t(text[pos++] - '0');
  if (pos == start || pos >= text.size() || text[pos] != ':' || text.size() - pos - 1 < length + 1) return std::nullopt;
  std::string out(text.substr(pos + 1, length));
  pos += 1 + length;
  if (text[pos++] != ',') return std::nullopt;
  return out;
}

// The entries pack() wrote, or nothing when the text is not such a packing.
std::optional<Metadata> unpack(std::string_view text) {
  if (text.substr(0, kPackedHeader.size()) != kPackedHeader) return std::nullopt;
  Metadata out;
  std::size_t pos = kPackedHeader.size();
  while (pos < text.size()) {
    auto name = readNetstring(text, pos);
    auto value = name ? readNetstring(text, pos) : std::nullopt;
    if (!value || pos >= text.size() || text[pos++] != '\n') return std::nullopt;
    out.emplace_back(std::move(*name), std::move(*value));
  }
  return out;
}

}  // namespace

// OpenImageIO 2.4.7's format names as Debian builds it (oiiotool --help, input
// and output); a unit test compares them with the library's own list.
bool isOiioFormatName(std::string_view name) {
  static constexpr std::string_view kNames[] = {
      "bmp",  "cineon", "dds", "dicom", "dpx", "ffmpeg", "fits",      "gif",  "hdr",  "heif",  "ico",
      "iff",  "jpeg",   "jpeg2000", "null", "openexr", "openvdb", "png", "pnm", "psd", "raw", "rla",
      "sgi",  "softimage", "targa", "term", "tiff", "webp", "zfile"};
  return std::any_of(std::begin(kNames), std::end(kNames), [&](std::string_view n) { return iequals(n, name); });
}

// The entries as the format will hold them: as they are, plus the packing
// of the rest under ImageDescription. Fails when they cannot be stored whole.
Result<Metadata> storedForm(Container c, const Metadata& metadata) {
  Metadata asIs, packed;
  std::set<std::string, std::less<>> names;
  for (const auto& [name, value] : metadata) {
    if (name.empty()) return fail("a metadata name is empty");
    if (name.find('\0') != std::string::npos || value.find('\0') != std::string::npos)
      return fail("metadata '" + name.substr(0, name.find('\0')) + "' holds a NUL byte, which image files cannot store");
    if (!names.insert(name).second) return fail("metadata '" + name + "' is given twice");
    (storedAsIs(c, name) ? asIs : packed).emplace_back(name, value);
  }
  if (!packed.empty()) {
    // ImageDescription carries the packing, so the caller's own one goes in it.
    auto own = std::find_if(asIs.begin(), asIs.end(), [](const auto& e) { return e.first == kCarrier; });
    if (own != asIs.end()) {
      packed.insert(packed.begin(), *own);
      asIs.erase(own);
    }
    asIs.emplace_back(kCarrier, pack(packed));
  }
  std::size_t total = 0;
  for (const auto& [name, value] : asIs) {
    total += value.size();
    if (c == Container::Tiff && value.size() > kTiffTextLimit)
      return fail("metadata '" + name + "' takes " + std::to_string(value.size()) +
                  " bytes; TIFF text holds at most " + std::to_string(kTiffTextLimit));
  }
  if (c == Container::Jpeg && total > kJpegTextLimit)
    return fail("the metadata takes " + std::to_string(total) + " bytes; a JPEG file holds at most " +
                std::to_string(kJpegTextLimit));
  return asIs;
}

// Replaces ImageDescription by the entries packed in it.
void unpackCarrier(std::map<std::string, std::string>& metadata) {
  const auto carrier = metadata.find(kCarrier);
  if (carrier == metadata.end()) return;
  auto entries = unpack(carrier->second);
  if (!entries) return;
  const std::string packing = carrier->second;
  // JPEG repeats the description as IPTC:Caption: another copy of the packing.
  std::erase_if(metadata, [&](const auto& entry) { return entry.second == packing; });
  for (auto& [name, value] : *entries) metadata[name] = std::move(value);
}

}  // namespace ps::io::detail
