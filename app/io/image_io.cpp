#include "io/image_io.h"

#include "io/image_format.h"
#include "io/metadata_packing.h"

#include <OpenImageIO/imageio.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <thread>
#include <type_traits>
#include <vector>

namespace ps::io {

namespace fs = std::filesystem;

namespace {

// OpenImageIO's messages sometimes end in newlines, and an empty one would
// leave the user with "cannot read x: ".
std::string tidy(std::string message) {
  while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back()))) message.pop_back();
  return message.empty() ? std::string("unknown OpenImageIO error") : message;
}

// The storage type for the format at the requested depth, or a message
// saying why that format cannot hold it.
Result<OIIO::TypeDesc> pickFormat(ImageFormat format, int bits) {
  switch (format) {
    case ImageFormat::Exr:
      if (bits == 0 || bits == 16) return OIIO::TypeDesc(OIIO::TypeDesc::HALF);
      if (bits == 32) return OIIO::TypeDesc(OIIO::TypeDesc::FLOAT);
      break;
    case ImageFormat::Hdr:
      if (bits == 0 || bits == 32) return OIIO::TypeDesc(OIIO::TypeDesc::FLOAT);
      break;
    case ImageFormat::Jpeg:
      if (bits == 0 || bits == 8) return OIIO::TypeDesc(OIIO::TypeDesc::UINT8);
      break;
    case ImageFormat::Png:
      if (bits == 0 || bits == 8) return OIIO::TypeDesc(OIIO::TypeDesc::UINT8);
      if (bits == 16) return OIIO::TypeDesc(OIIO::TypeDesc::UINT16);
      break;
    case ImageFormat::Tiff:
      if (bits == 0 || bits == 8) return OIIO::TypeDesc(OIIO::TypeDesc::UINT8);
      if (bits == 16) return OIIO::TypeDesc(OIIO::TypeDesc::UINT16);
      if (bits == 32) return OIIO::TypeDesc(OIIO::TypeDesc::FLOAT);
      break;
  }
  return fail(std::to_string(bits) + " bits per channel is not supported for " + formatName(format) + " files");
}

// A name no other writer uses: hidden, in the target's directory (so the
// final rename cannot cross file systems), ending in the real extension so
// OpenImageIO picks the right format.
fs::path temporaryPath(const fs::path& target) {
  const auto stamp = std::uint64_t(std::chrono::steady_clock::now().time_since_epoch().count());
  std::uint64_t n = stamp ^ std::hash<std::thread::id>{}(std::this_thread::get_id());
  fs::path candidate;
  std::error_code ec;  // an unreadable directory shows up when writing, with a better message
  do {
    const std::string name = "." + target.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                             std::to_string(n++) + target.extension().string();
    candidate = target.parent_path() / name;
  } while (fs::exists(candidate, ec));
  return candidate;
}

// The channels a format can hold, as indices into the image's: JPEG keeps
// grey or RGB and drops alpha; Radiance HDR holds RGB only, so grey is
// repeated into it.
std::vector<int> channelsFor(ImageFormat format, int channels) {
  const bool hasAlpha = channels == 2 || channels == 4;
  if (format == ImageFormat::Hdr) return channels >= 3 ? std::vector<int>{0, 1, 2} : std::vector<int>{0, 0, 0};
  if (format == ImageFormat::Jpeg && hasAlpha) channels -= 1;
  std::vector<int> map(channels);
  for (int c = 0; c < channels; ++c) map[c] = c;
  return map;
}

// The selected channels in the storage type T; integers are clamped and
// rounded here so the rule does not depend on OpenImageIO.
template <class T>
std::vector<T> pack(const ps::Image& image, const std::vector<int>& map) {
  std::vector<T> out(std::size_t(image.width) * image.height * map.size());
  std::size_t o = 0;
  for (std::size_t p = 0; p < std::size_t(image.width) * image.height; ++p)
    for (int c : map) {
      const float v = image.pixels[p * image.channels + c];
      if constexpr (std::is_same_v<T, float>) {
        out[o++] = v;
      } else {
        constexpr float kMax = float(std::numeric_limits<T>::max());
        out[o++] = T(std::clamp(std::isnan(v) ? 0.0f : v, 0.0f, 1.0f) * kMax + 0.5f);
      }
    }
  return out;
}

// Writes the whole file at `tmp`; returns OpenImageIO's complaint on failure.
Status writeFile(OIIO::ImageOutput& out, const fs::path& tmp, const ps::Image& image,
                 const std::vector<int>& map, const OIIO::ImageSpec& spec) {
  if (!out.open(tmp.string(), spec)) return fail(tidy(out.geterror()));
  bool written = false;
  if (spec.format == OIIO::TypeDesc::UINT8) {
    written = out.write_image(spec.format, pack<std::uint8_t>(image, map).data());
  } else if (spec.format == OIIO::TypeDesc::UINT16) {
    written = out.write_image(spec.format, pack<std::uint16_t>(image, map).data());
  } else {
    written = out.write_image(OIIO::TypeDesc::FLOAT, pack<float>(image, map).data());
  }
  std::string message = written ? std::string() : tidy(out.geterror());
  if (!out.close() && written) message = tidy(out.geterror());
  if (!message.empty()) return fail(message);
  return {};
}


// Moves the finished temporary file to its name. Without overwrite the
// kernel refuses, in the same step, a name that is taken, so a file that
// appears meanwhile is never replaced; where the file system lacks
// RENAME_NOREPLACE, link() gives the same guarantee.
Status moveIntoPlace(const fs::path& tmp, const fs::path& target, bool overwrite) {
  if (overwrite) {
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) return fail(ec.message());
    return {};
  }
  if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, target.c_str(), RENAME_NOREPLACE) == 0) return {};
  int error = errno;
  if (error == EINVAL || error == ENOSYS || error == ENOTSUP) {
    if (::link(tmp.c_str(), target.c_str()) == 0) {
      ::unlink(tmp.c_str());
      return {};
    }
    error = errno;
  }
  if (error == EEXIST) return fail(target.string() + " already exists");
  return fail(std::strerror(error));
}

// OpenImageIO reports a full disk as a failed write of pixel data, naming
// the temporary file; say what the user can act on when space is the cause.
// Uncompressed size is the most the file could need.
std::string spaceHint(const fs::path& dir, const ps::Image& image) {
  std::error_code ec;
  const fs::space_info space = fs::space(dir, ec);
  const double needed = double(image.pixels.size()) * sizeof(float);
  if (ec || double(space.available) >= needed) return {};
  return " (the disk is full: " + std::to_string(space.available / 1024) + " KiB free in " + dir.string() + ")";
}

}  // namespace

bool isFloatFormat(const fs::path& file) {
  const auto format = formatForPath(file);
  return format && holdsFloats(*format);
}

Result<ps::Image> loadImage(const fs::path& file) {
  const std::string name = file.string();
  // Keep straight (unassociated) alpha as stored; by default OpenImageIO
  // would premultiply PNG and TIFF colours by it.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  std::error_code ec;
  if (!fs::exists(file, ec)) return fail("cannot read " + name + ": no such file");
  if (fs::is_directory(file, ec)) return fail("cannot read " + name + ": it is a directory");
  auto in = OIIO::ImageInput::open(name, &config);
  if (!in) return fail("cannot read " + name + ": " + tidy(OIIO::geterror()));
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    return fail("cannot read " + name + ": the image has no pixels");
  if (spec.depth > 1) return fail("cannot read " + name + ": volume images are not supported");
  const int channels = std::min(spec.nchannels, 4);
  // Refuse what we could not allocate rather than dying in the attempt.
  if (double(spec.width) * spec.height * channels > double(std::size_t(1) << 30))
    return fail("cannot read " + name + ": " + std::to_string(spec.width) + "x" +
                std::to_string(spec.height) + " is too large");
  ps::Image image(spec.width, spec.height, channels);
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, image.pixels.data()))
    return fail("cannot read " + name + ": " + tidy(in->geterror()));
  in->close();
  return image;
}

Status writeImage(const fs::path& file, const ps::Image& image, const WriteOptions& options) {
  assert(image.pixels.size() == std::size_t(image.width) * image.height * image.channels);
  const std::string name = file.string();
  if (image.empty()) return fail("cannot write " + name + ": the image is empty");
  const auto chosen = formatForPath(file);
  if (!chosen) return fail("cannot write " + name + ": " + chosen.error());
  auto format = pickFormat(*chosen, options.bitsPerChannel);
  if (!format) return fail("cannot write " + name + ": " + format.error());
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
  auto out = OIIO::ImageOutput::create(name);
  if (!out) {
    (void)OIIO::geterror();  // "could not find a format writer", which says less than we do
    return fail("cannot write " + name + ": this OpenImageIO has no " + formatName(*chosen) + " writer");
  }
  const std::vector<int> map = channelsFor(*chosen, image.channels);
  OIIO::ImageSpec spec(image.width, image.height, int(map.size()), *format);
  spec.attribute("oiio:UnassociatedAlpha", 1);
  if (*chosen == ImageFormat::Jpeg)
    spec.attribute("Compression", "jpeg:" + std::to_string(std::clamp(options.jpegQuality, 1, 100)));
  for (const auto& [key, value] : *metadata) spec.attribute(key, value);

  const fs::path tmp = temporaryPath(file);
  Status written = writeFile(*out, tmp, image, map, spec);
  out.reset();
  if (written.ok()) written = moveIntoPlace(tmp, file, options.overwrite);
  if (!written.ok()) {
    fs::remove(tmp, ec);
    return fail("cannot write " + name + ": " + written.error() + spaceHint(dir, image));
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
  std::error_code ec;
  if (!fs::exists(file, ec)) return fail("cannot read " + name + ": no such file");
  if (fs::is_directory(file, ec)) return fail("cannot read " + name + ": it is a directory");
  auto in = OIIO::ImageInput::open(name);
  if (!in) return fail("cannot read " + name + ": " + tidy(OIIO::geterror()));
  std::map<std::string, std::string> out;
  for (const OIIO::ParamValue& p : in->spec().extra_attribs)
    if (p.type() == OIIO::TypeDesc::STRING) out[p.name().string()] = p.get_string();
  in->close();
  detail::unpackCarrier(out);
  return out;
}

}  // namespace ps::io
