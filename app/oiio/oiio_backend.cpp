// The OpenImageIO plugin: EXR, TIFF, Radiance HDR and every other format
// OpenImageIO reads, behind io/oiio_abi.h. Built as a module (ps_oiio.so)
// that the program dlopen()s on first need, so OpenImageIO is mapped only
// into processes that use one of these formats.
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <string>

#include "io/header_limits.h"
#include "io/oiio_abi.h"

namespace {

namespace fs = std::filesystem;
using ps::fail;
using ps::Result;
using ps::Status;
namespace plugin = ps::io::plugin;

// OpenImageIO's messages sometimes end in newlines, and an empty one would
// leave the user with "cannot read x: ".
std::string tidy(std::string message) {
  while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back()))) message.pop_back();
  return message.empty() ? std::string("unknown OpenImageIO error") : message;
}

Result<ps::Image> load(const fs::path& file) {
  // Keep straight (unassociated) alpha as stored; by default OpenImageIO
  // would premultiply PNG and TIFF colours by it.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(file.string(), &config);
  if (!in) return fail(tidy(OIIO::geterror()));
  const OIIO::ImageSpec& spec = in->spec();
  if (Status size = ps::io::checkHeaderSize(spec.width, spec.height, spec.nchannels); !size) return fail(size.error());
  if (spec.depth > 1) return fail("volume images are not supported");
  const int channels = std::min(spec.nchannels, 4);
  ps::Image image(spec.width, spec.height, channels);
  image.floats = spec.format.is_floating_point();
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, image.pixels.data())) return fail(tidy(in->geterror()));
  in->close();
  return image;
}

Result<std::map<std::string, std::string>> readText(const fs::path& file) {
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) return fail(tidy(OIIO::geterror()));
  std::map<std::string, std::string> out;
  for (const OIIO::ParamValue& p : in->spec().extra_attribs)
    if (p.type() == OIIO::TypeDesc::STRING) out[p.name().string()] = p.get_string();
  in->close();
  return out;
}

OIIO::TypeDesc storedType(plugin::Storage storage) {
  switch (storage) {
    case plugin::Storage::UInt8: return OIIO::TypeDesc::UINT8;
    case plugin::Storage::UInt16: return OIIO::TypeDesc::UINT16;
    case plugin::Storage::Half: return OIIO::TypeDesc::HALF;
    case plugin::Storage::Float: break;
  }
  return OIIO::TypeDesc::FLOAT;
}

Status write(const plugin::WriteRequest& r) {
  const std::string name = r.file.string();
  auto out = OIIO::ImageOutput::create(name);
  if (!out) {
    (void)OIIO::geterror();  // "could not find a format writer", which says less than we do
    return fail("this OpenImageIO has no writer for " + r.file.extension().string() + " files");
  }
  const OIIO::TypeDesc stored = storedType(r.storage);
  OIIO::ImageSpec spec(r.width, r.height, r.channels, stored);
  spec.attribute("oiio:UnassociatedAlpha", 1);
  if (r.format == ps::ImageFormat::Jpeg) spec.attribute("Compression", "jpeg:" + std::to_string(r.jpegQuality));
  if (r.metadata != nullptr)
    for (const auto& [key, value] : *r.metadata) spec.attribute(key, value);
  if (!out->open(name, spec)) return fail(tidy(out->geterror()));
  // Half arrives as floats; OpenImageIO converts.
  const OIIO::TypeDesc given = r.storage == plugin::Storage::Half ? OIIO::TypeDesc::FLOAT : stored;
  const bool written = out->write_image(given, r.pixels);
  std::string message = written ? std::string() : tidy(out->geterror());
  if (!out->close() && written) message = tidy(out->geterror());
  if (!message.empty()) return fail(message);
  return {};
}

constexpr plugin::OiioBackend kBackend{plugin::kOiioAbiVersion, load, readText, write};

}  // namespace

extern "C" __attribute__((visibility("default"))) const ps::io::plugin::OiioBackend* ps_oiio_backend() {
  return &kBackend;
}
