#include "io/jpeg_codec.h"

#include <csetjmp>
#include <cstdio>
// jpeglib.h needs size_t and FILE declared first.
#include <jpeglib.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "io/exif_text.h"
#include "io/atomic_file.h"
#include "io/header_limits.h"

namespace ps::io::detail {

namespace fs = std::filesystem;

namespace {

// libjpeg's error_exit must not return; it jumps back to the setjmp of the
// step that failed with the library's own message kept. The steps below hold
// no C++ objects across setjmp.
struct ErrorManager {
  jpeg_error_mgr base;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void onError(j_common_ptr info) {
  auto* e = reinterpret_cast<ErrorManager*>(info->err);
  (*info->err->format_message)(info, e->message);
  std::longjmp(e->jump, 1);
}
void onMessage(j_common_ptr) {}  // warnings, such as a missing end marker, do not stop the decode

struct Reader {
  std::FILE* file = nullptr;
  jpeg_decompress_struct info{};
  ErrorManager error{};
  bool created = false;
  ~Reader() {
    if (created) jpeg_destroy_decompress(&info);
    if (file != nullptr) std::fclose(file);
  }
};

bool readHeader(Reader& r, bool markers) {
  r.info.err = jpeg_std_error(&r.error.base);
  r.error.base.error_exit = onError;
  r.error.base.output_message = onMessage;
  if (setjmp(r.error.jump)) return false;
  jpeg_create_decompress(&r.info);
  r.created = true;
  jpeg_stdio_src(&r.info, r.file);
  if (markers) {
    jpeg_save_markers(&r.info, JPEG_COM, 0xffff);
    jpeg_save_markers(&r.info, JPEG_APP0 + 1, 0xffff);
  }
  jpeg_read_header(&r.info, TRUE);
  return true;
}

bool decode(Reader& r, unsigned char* data, std::size_t rowBytes) {
  if (setjmp(r.error.jump)) return false;
  r.info.out_color_space = r.info.num_components == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_start_decompress(&r.info);
  while (r.info.output_scanline < r.info.output_height) {
    JSAMPROW row = data + rowBytes * r.info.output_scanline;
    jpeg_read_scanlines(&r.info, &row, 1);
  }
  jpeg_finish_decompress(&r.info);
  return true;
}

std::string damaged(const char* why) { return std::string("not a readable JPEG file (") + why + ")"; }

Status open(Reader& r, const fs::path& file, bool markers) {
  r.file = std::fopen(file.c_str(), "rb");
  if (r.file == nullptr) return fail(std::strerror(errno));
  if (!readHeader(r, markers)) return fail(damaged(r.error.message));
  return {};
}

bool plainColour(const jpeg_decompress_struct& info) {
  return (info.jpeg_color_space == JCS_GRAYSCALE && info.num_components == 1) ||
         ((info.jpeg_color_space == JCS_YCbCr || info.jpeg_color_space == JCS_RGB) && info.num_components == 3);
}

}  // namespace

bool hasJpegSignature(const unsigned char* bytes, std::size_t size) {
  return size >= 3 && bytes[0] == 0xff && bytes[1] == 0xd8 && bytes[2] == 0xff;
}

Result<ps::Image> readJpeg(const fs::path& file) {
  Reader r;
  if (Status opened = open(r, file, false); !opened) return fail(opened.error());
  if (!plainColour(r.info)) return fail(kJpegNeedsPlugin);
  const int width = int(std::min<JDIMENSION>(r.info.image_width, 1u << 30));
  const int height = int(std::min<JDIMENSION>(r.info.image_height, 1u << 30));
  const int channels = r.info.num_components;
  if (Status size = checkHeaderSize(width, height, channels); !size) return fail(size.error());
  const std::size_t rowBytes = std::size_t(width) * channels;
  std::vector<unsigned char> data(rowBytes * height);
  if (!decode(r, data.data(), rowBytes)) return fail(damaged(r.error.message));
  ps::Image image(width, height, channels);
  constexpr float kScale = 1.0f / 255.0f;  // OpenImageIO's conversion
  for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = float(data[i]) * kScale;
  return image;
}

Status checkJpegHeader(const fs::path& file) {
  Reader r;
  if (Status opened = open(r, file, false); !opened) return opened;
  const int width = int(std::min<JDIMENSION>(r.info.image_width, 1u << 30));
  const int height = int(std::min<JDIMENSION>(r.info.image_height, 1u << 30));
  return checkHeaderSize(width, height, r.info.num_components);
}

Result<std::map<std::string, std::string>> readJpegText(const fs::path& file) {
  Reader r;
  if (Status opened = open(r, file, true); !opened) return fail(opened.error());
  std::map<std::string, std::string> out;
  std::string comment;
  for (jpeg_saved_marker_ptr m = r.info.marker_list; m != nullptr; m = m->next) {
    if (m->marker == JPEG_COM) comment.assign(reinterpret_cast<const char*>(m->data), m->data_length);
    if (m->marker == JPEG_APP0 + 1) out.merge(exifText(m->data, m->data_length));
  }
  comment = comment.substr(0, comment.find('\0'));
  if (!comment.empty() && out.count("ImageDescription") == 0) out["ImageDescription"] = comment;
  if (r.info.num_components == 3) {
    const int h = r.info.comp_info[0].h_samp_factor, v = r.info.comp_info[0].v_samp_factor;
    if (h == 2 && v == 2) out["jpeg:subsampling"] = "4:2:0";
    else if (h == 2 && v == 1) out["jpeg:subsampling"] = "4:2:2";
    else if (h == 4 && v == 1) out["jpeg:subsampling"] = "4:1:1";
    else if (h == 1 && v == 1) out["jpeg:subsampling"] = "4:4:4";
  }
  out["oiio:ColorSpace"] = "sRGB";
  return out;
}

namespace {

struct Writer {
  std::FILE* file = nullptr;
  jpeg_compress_struct info{};
  ErrorManager error{};
  bool created = false;
  ~Writer() {
    if (created) jpeg_destroy_compress(&info);
    if (file != nullptr) std::fclose(file);
  }
};

// libjpeg's defaults at the quality asked for (4:2:0, standard Huffman
// tables, a JFIF header), as OpenImageIO wrote them.
bool encode(Writer& w, const PackedPixels& p, int quality, const std::string& exif) {
  w.info.err = jpeg_std_error(&w.error.base);
  w.error.base.error_exit = onError;
  w.error.base.output_message = onMessage;
  if (setjmp(w.error.jump)) return false;
  jpeg_create_compress(&w.info);
  w.created = true;
  jpeg_stdio_dest(&w.info, w.file);
  w.info.image_width = JDIMENSION(p.width);
  w.info.image_height = JDIMENSION(p.height);
  w.info.input_components = p.channels;
  w.info.in_color_space = p.channels == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_set_defaults(&w.info);
  jpeg_set_quality(&w.info, quality, TRUE);
  jpeg_start_compress(&w.info, TRUE);
  if (!exif.empty())
    jpeg_write_marker(&w.info, JPEG_APP0 + 1, reinterpret_cast<const JOCTET*>(exif.data()), unsigned(exif.size()));
  const std::size_t rowBytes = std::size_t(p.width) * p.channels;
  auto* bytes = static_cast<unsigned char*>(const_cast<void*>(p.data));
  while (w.info.next_scanline < w.info.image_height) {
    JSAMPROW row = bytes + rowBytes * w.info.next_scanline;
    jpeg_write_scanlines(&w.info, &row, 1);
  }
  jpeg_finish_compress(&w.info);
  return true;
}

}  // namespace

Status writeJpeg(const fs::path& file, const PackedPixels& p, int quality, const Metadata& metadata) {
  if ((p.channels != 1 && p.channels != 3) || p.bits != 8) return fail("JPEG holds 1 or 3 channels of 8 bits");
  const std::string exif = exifSegment(metadata);
  if (exif.size() > 65533) return fail("the metadata takes more than a JPEG marker holds (65533 bytes)");
  Writer w;
  w.file = std::fopen(file.c_str(), "wb");
  if (w.file == nullptr) return fail(std::strerror(errno));
  if (!encode(w, p, quality, exif)) return fail(w.error.message);
  std::FILE* f = w.file;
  w.file = nullptr;
  return closeWritten(f);
}

}  // namespace ps::io::detail
