#include "io/image_io.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string_view>
#include <system_error>

#include "io/atomic_file.h"
#include "io/image_format.h"
#include "io/jpeg_codec.h"
#include "io/metadata_packing.h"
#include "io/oiio_plugin.h"
#include "io/pixel_pack.h"
#include "io/png_codec.h"

namespace ps::io {

namespace fs = std::filesystem;

namespace {

// Which decoder a file needs, by its first bytes (a JPEG named .png still
// reads), and for the others the format's name for a message.
struct Kind {
  enum { Png, Jpeg, Other } codec;
  std::string name;
};

std::string nameByContent(const unsigned char* b, std::size_t n, const fs::path& file) {
  if (n >= 4 && b[0] == 0x76 && b[1] == 0x2f && b[2] == 0x31 && b[3] == 0x01) return "OpenEXR";
  if (n >= 4 && ((b[0] == 'I' && b[1] == 'I' && b[2] == 42 && b[3] == 0) || (b[0] == 'M' && b[1] == 'M' && b[2] == 0 && b[3] == 42)))
    return "TIFF";
  if (n >= 2 && b[0] == '#' && b[1] == '?') return "Radiance HDR";
  const std::string ext = file.extension().string();
  return ext.empty() ? std::string("a format other than PNG and JPEG") : "a " + ext + " file";
}

// The checks every reader makes first, in the words they always used.
Result<Kind> kindOf(const fs::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (!fs::exists(file, ec)) return fail("cannot read " + name + ": no such file");
  if (fs::is_directory(file, ec)) return fail("cannot read " + name + ": it is a directory");
  std::FILE* f = std::fopen(file.c_str(), "rb");
  if (f == nullptr) return fail("cannot read " + name + ": " + std::strerror(errno));
  unsigned char head[8] = {};
  const std::size_t n = std::fread(head, 1, sizeof head, f);
  std::fclose(f);
  // A save in progress or a failed download: say so, instead of letting a
  // decoder call it "not a PNG file".
  if (n == 0) return fail("cannot read " + name + ": the file is empty (0 bytes)");
  if (detail::hasPngSignature(head, n)) return Kind{Kind::Png, "PNG"};
  if (detail::hasJpegSignature(head, n)) return Kind{Kind::Jpeg, "JPEG"};
  return Kind{Kind::Other, nameByContent(head, n, file)};
}

Result<const plugin::OiioBackend*> backendFor(const std::string& need) { return detail::oiioBackend(need); }

// Writes the packed pixels at `tmp` through the codec for the format.
Status encode(ImageFormat format, const fs::path& tmp, const ps::Image& image, int bits, const WriteOptions& options,
              const Metadata& metadata) {
  const std::vector<int> map = detail::channelsFor(format, image.channels);
  const int channels = int(map.size());
  const int quality = std::clamp(options.jpegQuality, 1, 100);
  if (format == ImageFormat::Png || format == ImageFormat::Jpeg) {
    const auto data8 = bits == 8 ? detail::pack<std::uint8_t>(image, map) : std::vector<std::uint8_t>();
    const auto data16 = bits == 16 ? detail::pack<std::uint16_t>(image, map) : std::vector<std::uint16_t>();
    const detail::PackedPixels p{image.width, image.height, channels, bits,
                                 bits == 8 ? static_cast<const void*>(data8.data()) : data16.data()};
    return format == ImageFormat::Png ? detail::writePng(tmp, p, metadata)
                                      : detail::writeJpeg(tmp, p, quality, metadata);
  }
  auto backend = backendFor("writing " + formatName(format));
  if (!backend) return fail(backend.error());
  plugin::WriteRequest request{tmp, format, image.width, image.height, channels, plugin::Storage::Float,
                               nullptr, quality, &metadata};
  std::vector<std::uint8_t> data8;
  std::vector<std::uint16_t> data16;
  std::vector<float> data32;
  if (bits == 8) {
    data8 = detail::pack<std::uint8_t>(image, map);
    request.storage = plugin::Storage::UInt8;
    request.pixels = data8.data();
  } else if (bits == 16 && format != ImageFormat::Exr) {
    data16 = detail::pack<std::uint16_t>(image, map);
    request.storage = plugin::Storage::UInt16;
    request.pixels = data16.data();
  } else {
    data32 = detail::pack<float>(image, map);
    request.storage = bits == 16 ? plugin::Storage::Half : plugin::Storage::Float;
    request.pixels = data32.data();
  }
  return (*backend)->write(request);
}

// The depth the format stores, or why it cannot hold the one asked for.
Result<int> pickBits(ImageFormat format, int bits) {
  const int depth = bits == 0 ? defaultBits(format) : bits;
  const bool ok = format == ImageFormat::Exr    ? (depth == 16 || depth == 32)
                  : format == ImageFormat::Hdr  ? depth == 32
                  : format == ImageFormat::Jpeg ? depth == 8
                  : format == ImageFormat::Png  ? (depth == 8 || depth == 16)
                                                : (depth == 8 || depth == 16 || depth == 32);
  if (!ok) return fail(std::to_string(bits) + " bits per channel is not supported for " + formatName(format) + " files");
  return depth;
}

}  // namespace

bool isFloatFormat(const fs::path& file) {
  const auto format = formatForPath(file);
  return format && holdsFloats(*format);
}

Result<ps::Image> loadImage(const fs::path& file) {
  const std::string name = file.string();
  auto kind = kindOf(file);
  if (!kind) return fail(kind.error());
  std::string need = kind->name;
  if (kind->codec == Kind::Png) {
    auto image = detail::readPng(file);
    if (!image) return fail("cannot read " + name + ": " + image.error());
    return image;
  }
  if (kind->codec == Kind::Jpeg) {
    auto image = detail::readJpeg(file);
    if (image || image.error() != detail::kJpegNeedsPlugin) {
      if (!image) return fail("cannot read " + name + ": " + image.error());
      return image;
    }
    need = detail::kJpegNeedsPlugin;
  }
  auto backend = backendFor("reading " + need);
  if (!backend) return fail("cannot read " + name + ": " + backend.error());
  auto image = (*backend)->load(file);
  if (!image) return fail("cannot read " + name + ": " + image.error());
  return image;
}

Status checkImage(const fs::path& file) {
  auto kind = kindOf(file);
  if (!kind) return fail(kind.error());
  if (kind->codec == Kind::Other) {
    auto image = loadImage(file);
    if (!image) return fail(image.error());
    return {};
  }
  Status header = kind->codec == Kind::Png ? detail::checkPngHeader(file) : detail::checkJpegHeader(file);
  if (!header) return fail("cannot read " + file.string() + ": " + header.error());
  return {};
}

Status writeImage(const fs::path& file, const ps::Image& image, const WriteOptions& options) {
  assert(image.pixels.size() == std::size_t(image.width) * image.height * image.channels);
  const std::string name = file.string();
  if (image.empty()) return fail("cannot write " + name + ": the image is empty");
  const auto chosen = formatForPath(file);
  if (!chosen) return fail("cannot write " + name + ": " + chosen.error());
  const auto bits = pickBits(*chosen, options.bitsPerChannel);
  if (!bits) return fail("cannot write " + name + ": " + bits.error());
  const detail::Container container = detail::containerOf(*chosen);
  auto metadata =
      detail::storedForm(container, container == detail::Container::None ? Metadata{} : options.metadata);
  if (!metadata) return fail("cannot write " + name + ": " + metadata.error());
  const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  std::error_code ec;
  if (!fs::exists(dir, ec))
    return fail("cannot write " + name + ": directory " + dir.string() + " does not exist");
  if (!fs::is_directory(dir, ec))
    return fail("cannot write " + name + ": " + dir.string() + " is not a directory");
  // Saves the work of writing; moveIntoPlace still refuses one that appears meanwhile.
  if (!options.overwrite && fs::exists(fs::symlink_status(file, ec)))
    return fail("cannot write " + name + ": " + name + " already exists");
  if (*chosen != ImageFormat::Png && *chosen != ImageFormat::Jpeg) {
    // Before any temporary file: a missing plugin is the whole answer.
    auto backend = backendFor("writing " + formatName(*chosen));
    if (!backend) return fail("cannot write " + name + ": " + backend.error());
  }
  const fs::path tmp = detail::temporaryPath(file);
  Status written = encode(*chosen, tmp, image, *bits, options, *metadata);
  if (written.ok()) written = detail::moveIntoPlace(tmp, file, options.overwrite);
  if (!written.ok()) {
    fs::remove(tmp, ec);
    return fail("cannot write " + name + ": " + written.error() + detail::spaceHint(dir, image));
  }
  return {};
}

bool existsError(const Status& status) {
  if (status.ok()) return false;
  // The message is "cannot write F: F already exists", F repeated.
  constexpr std::string_view kStart = "cannot write ", kEnd = " already exists";
  std::string_view m = status.error();
  if (m.size() < kStart.size() + kEnd.size() || m.substr(0, kStart.size()) != kStart ||
      m.substr(m.size() - kEnd.size()) != kEnd)
    return false;
  m = m.substr(kStart.size(), m.size() - kStart.size() - kEnd.size());
  if (m.size() < 2 || m.size() % 2 != 0) return false;
  const std::size_t half = (m.size() - 2) / 2;
  return m.substr(half, 2) == ": " && m.substr(0, half) == m.substr(half + 2);
}

Result<std::map<std::string, std::string>> readImageMetadata(const fs::path& file) {
  const std::string name = file.string();
  auto kind = kindOf(file);
  if (!kind) return fail(kind.error());
  Result<std::map<std::string, std::string>> text = fail("");
  if (kind->codec == Kind::Png) {
    text = detail::readPngText(file);
  } else if (kind->codec == Kind::Jpeg) {
    text = detail::readJpegText(file);
  } else {
    auto backend = backendFor("reading the metadata of " + kind->name);
    if (!backend) return fail("cannot read " + name + ": " + backend.error());
    text = (*backend)->readText(file);
  }
  if (!text) return fail("cannot read " + name + ": " + text.error());
  detail::unpackCarrier(*text);
  return text;
}

}  // namespace ps::io
