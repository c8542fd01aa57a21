#include "io/png_codec.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <vector>

#include "io/atomic_file.h"
#include "io/header_limits.h"

namespace ps::io::detail {

namespace fs = std::filesystem;

namespace {

// libpng reports errors by calling back and never returning; the message is
// kept here and control comes back to the setjmp of the step that failed.
// The steps (below) hold no C++ objects across setjmp.
void onError(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}
void onWarning(png_structp, png_const_charp) {}

bool littleEndian() {
  const std::uint16_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

struct Reader {
  std::FILE* file = nullptr;
  png_structp png = nullptr;
  png_infop info = nullptr;
  std::string error;
  ~Reader() {
    if (png != nullptr) png_destroy_read_struct(&png, info != nullptr ? &info : nullptr, nullptr);
    if (file != nullptr) std::fclose(file);
  }
};

bool readInfo(Reader& r) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_init_io(r.png, r.file);
  png_read_info(r.png, r.info);
  return true;
}

// As OpenImageIO: palette to RGB, 1-, 2- and 4-bit grey to 8 bits, tRNS to
// an alpha channel; 16-bit samples to this machine's byte order.
bool expand(Reader& r) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_set_expand(r.png);
  if (png_get_bit_depth(r.png, r.info) == 16 && littleEndian()) png_set_swap(r.png);
  png_read_update_info(r.png, r.info);
  return true;
}

bool readRows(Reader& r, png_bytep* rows) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_read_image(r.png, rows);
  png_read_end(r.png, nullptr);
  return true;
}

std::string damaged(const std::string& why) { return "not a readable PNG file (" + why + ")"; }

// Opens the file and reads up to the pixel data.
Status open(Reader& r, const fs::path& file) {
  r.file = std::fopen(file.c_str(), "rb");
  if (r.file == nullptr) return fail(std::strerror(errno));
  r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &r.error, onError, onWarning);
  if (r.png != nullptr) r.info = png_create_info_struct(r.png);
  if (r.info == nullptr) return fail("out of memory for libpng");
  if (!readInfo(r)) return fail(damaged(r.error));
  return {};
}

// The names OpenImageIO gives PNG's own keywords.
std::string attributeName(const char* keyword) {
  if (strcasecmp(keyword, "Description") == 0) return "ImageDescription";
  if (strcasecmp(keyword, "Author") == 0) return "Artist";
  if (strcasecmp(keyword, "Title") == 0) return "DocumentName";
  return keyword;
}

const char* keywordFor(const std::string& name) {
  if (name == "ImageDescription") return "Description";
  if (name == "Artist") return "Author";
  if (name == "DocumentName") return "Title";
  return name.c_str();
}

}  // namespace

bool hasPngSignature(const unsigned char* bytes, std::size_t size) {
  return size >= 8 && png_sig_cmp(bytes, 0, 8) == 0;
}

Result<ps::Image> readPng(const fs::path& file) {
  Reader r;
  if (Status opened = open(r, file); !opened) return fail(opened.error());
  const int width = int(std::min<png_uint_32>(png_get_image_width(r.png, r.info), 1u << 30));
  const int height = int(std::min<png_uint_32>(png_get_image_height(r.png, r.info), 1u << 30));
  if (Status size = checkHeaderSize(width, height, png_get_channels(r.png, r.info)); !size) return fail(size.error());
  if (!expand(r)) return fail(damaged(r.error));
  const int channels = png_get_channels(r.png, r.info);
  const bool wide = png_get_bit_depth(r.png, r.info) == 16;
  if (channels < 1 || channels > 4) return fail(damaged(std::to_string(channels) + " channels"));
  const std::size_t rowBytes = png_get_rowbytes(r.png, r.info);
  if (rowBytes != std::size_t(width) * channels * (wide ? 2 : 1)) return fail(damaged("unexpected row size"));
  std::vector<unsigned char> data(rowBytes * height);
  std::vector<png_bytep> rows(height);
  for (int y = 0; y < height; ++y) rows[y] = data.data() + rowBytes * y;
  if (!readRows(r, rows.data())) return fail(damaged(r.error));

  // OpenImageIO's conversion: multiply by the float 1/max.
  ps::Image image(width, height, channels);
  if (wide) {
    constexpr float kScale = 1.0f / 65535.0f;
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
      std::uint16_t v;
      std::memcpy(&v, data.data() + 2 * i, 2);
      image.pixels[i] = float(v) * kScale;
    }
  } else {
    constexpr float kScale = 1.0f / 255.0f;
    for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = float(data[i]) * kScale;
  }
  return image;
}

Status checkPngHeader(const fs::path& file) {
  Reader r;
  if (Status opened = open(r, file); !opened) return opened;
  const int width = int(std::min<png_uint_32>(png_get_image_width(r.png, r.info), 1u << 30));
  const int height = int(std::min<png_uint_32>(png_get_image_height(r.png, r.info), 1u << 30));
  return checkHeaderSize(width, height, png_get_channels(r.png, r.info));
}

Result<std::map<std::string, std::string>> readPngText(const fs::path& file) {
  Reader r;
  if (Status opened = open(r, file); !opened) return fail(opened.error());
  std::map<std::string, std::string> out;
  int intent = 0;
  double gamma = 0.0;
  if (png_get_sRGB(r.png, r.info, &intent) != 0) out["oiio:ColorSpace"] = "sRGB";
  else if (png_get_gAMA(r.png, r.info, &gamma) != 0) out["oiio:ColorSpace"] = gamma == 1.0 ? "Linear" : "GammaCorrected";
  else out["oiio:ColorSpace"] = "sRGB";
  png_timep time = nullptr;
  if (png_get_tIME(r.png, r.info, &time) != 0 && time != nullptr) {
    char text[32];
    std::snprintf(text, sizeof text, "%4d:%02d:%02d %02d:%02d:%02d", time->year, time->month, time->day, time->hour,
                  time->minute, time->second);
    out["DateTime"] = text;
  }
  png_uint_32 resx = 0, resy = 0;
  int unit = 0;
  if (png_get_pHYs(r.png, r.info, &resx, &resy, &unit) != 0)
    out["ResolutionUnit"] = unit == PNG_RESOLUTION_METER ? "inch" : "none";
  png_textp text = nullptr;
  const int count = png_get_text(r.png, r.info, &text, nullptr);
  for (int i = 0; i < count; ++i)
    out[attributeName(text[i].key)] = text[i].text;  // a C string, as OpenImageIO took it
  return out;
}

namespace {

struct Writer {
  std::FILE* file = nullptr;
  png_structp png = nullptr;
  png_infop info = nullptr;
  std::string error;
  ~Writer() {
    if (png != nullptr) png_destroy_write_struct(&png, info != nullptr ? &info : nullptr);
    if (file != nullptr) std::fclose(file);
  }
};

bool writeAll(Writer& w, const PackedPixels& p, png_textp texts, int textCount, png_bytepp rows) {
  static constexpr int kColourType[] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA, PNG_COLOR_TYPE_RGB,
                                        PNG_COLOR_TYPE_RGB_ALPHA};
  if (setjmp(png_jmpbuf(w.png))) return false;
  png_init_io(w.png, w.file);
  png_set_IHDR(w.png, w.info, png_uint_32(p.width), png_uint_32(p.height), p.bits, kColourType[p.channels - 1],
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (textCount > 0) png_set_text(w.png, w.info, texts, textCount);
  png_write_info(w.png, w.info);
  if (p.bits == 16 && littleEndian()) png_set_swap(w.png);
  png_write_image(w.png, rows);
  png_write_end(w.png, nullptr);
  return true;
}

}  // namespace

Status writePng(const fs::path& file, const PackedPixels& p, const Metadata& metadata) {
  if (p.channels < 1 || p.channels > 4 || (p.bits != 8 && p.bits != 16))
    return fail("PNG holds 1 to 4 channels of 8 or 16 bits");
  Writer w;
  w.file = std::fopen(file.c_str(), "wb");
  if (w.file == nullptr) return fail(std::strerror(errno));
  w.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &w.error, onError, onWarning);
  if (w.png != nullptr) w.info = png_create_info_struct(w.png);
  if (w.info == nullptr) return fail("out of memory for libpng");
  // Uncompressed tEXt chunks, as OpenImageIO wrote them.
  std::vector<png_text> texts(metadata.size());
  for (std::size_t i = 0; i < metadata.size(); ++i) {
    texts[i].compression = PNG_TEXT_COMPRESSION_NONE;
    texts[i].key = const_cast<char*>(keywordFor(metadata[i].first));
    texts[i].text = const_cast<char*>(metadata[i].second.c_str());
    texts[i].text_length = metadata[i].second.size();
  }
  const std::size_t rowBytes = std::size_t(p.width) * p.channels * (p.bits / 8);
  std::vector<png_bytep> rows(p.height);
  auto* bytes = static_cast<unsigned char*>(const_cast<void*>(p.data));
  for (int y = 0; y < p.height; ++y) rows[y] = bytes + rowBytes * y;
  if (!writeAll(w, p, texts.data(), int(texts.size()), rows.data())) return fail(w.error);
  std::FILE* f = w.file;
  w.file = nullptr;
  return closeWritten(f);
}

}  // namespace ps::io::detail
