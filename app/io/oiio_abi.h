#pragma once
// What the program and the OpenImageIO plugin (app/oiio, the module
// ps_oiio.so) say to each other. The program dlopen()s the module only when a
// file needs a format the small codecs (png_codec.h, jpeg_codec.h) do not
// read, so OpenImageIO and the hundreds of libraries it pulls in are neither
// mapped nor initialised at start (issue 14).
//
// The functions take C++ types: the module is built in the same build, by the
// same compiler and standard library, as the program that loads it, and
// kOiioAbiVersion turns away a module of another layout.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include "base/image.h"
#include "base/output_spec.h"
#include "base/result.h"
#include "io/image_io.h"

namespace ps::io::plugin {

// 2: ps::Image says whether the file stored floats.
inline constexpr int kOiioAbiVersion = 2;
// The symbol the module exports, extern "C" so dlsym finds it by this name.
inline constexpr const char* kOiioEntryPoint = "ps_oiio_backend";

// Pixels as the file will store them, already clamped, rounded and in the
// file's channel order (pixel_pack.h): 8- or 16-bit integers or 32-bit floats.
// Half-float EXR arrives as floats and is converted by OpenImageIO.
enum class Storage { UInt8, UInt16, Half, Float };

struct WriteRequest {
  std::filesystem::path file;  // the temporary file; its extension picks the format
  ImageFormat format = ImageFormat::Exr;
  int width = 0;
  int height = 0;
  int channels = 0;
  Storage storage = Storage::Float;
  const void* pixels = nullptr;  // width * height * channels values of the storage type (float for Half)
  int jpegQuality = 95;
  const Metadata* metadata = nullptr;  // as the format will hold it (metadata_packing.h)
};

struct OiioBackend {
  int abiVersion;
  // Any format OpenImageIO reads; the same contract as io::loadImage, and
  // header sizes are checked against kMaxImageSide before anything is
  // allocated. Errors are the part after "cannot read <file>: ".
  Result<ps::Image> (*load)(const std::filesystem::path& file);
  // The file's string attributes as OpenImageIO reports them (not unpacked).
  Result<std::map<std::string, std::string>> (*readText)(const std::filesystem::path& file);
  // Writes the whole file; errors are OpenImageIO's words.
  Status (*write)(const WriteRequest& request);
};

}  // namespace ps::io::plugin

extern "C" {
using PsOiioEntryPoint = const ps::io::plugin::OiioBackend* (*)();
}
