#include "io/image.h"

#include <jpeglib.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/errors.h"
#include "io/read_file.h"
#include "io/read_mesh.h"

namespace qc {
namespace {

constexpr int kMaxSide = 16384;

[[noreturn]] void image_fail(const std::string& name, const std::string& problem) {
  throw InputError(name + ": " + problem);
}

Image decode_png(const std::string& name, std::string_view bytes) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size()))
    image_fail(name, std::string("bad PNG image (") + png.message + ")");
  if (png.width == 0 || png.height == 0 || png.width > kMaxSide || png.height > kMaxSide) {
    png_image_free(&png);
    image_fail(name, "PNG image of " + std::to_string(png.width) + " × " +
                         std::to_string(png.height) + " pixels (at most " +
                         std::to_string(kMaxSide) + " on a side)");
  }
  png.format = PNG_FORMAT_RGBA;
  Image img;
  img.width = static_cast<int>(png.width);
  img.height = static_cast<int>(png.height);
  img.rgba.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, img.rgba.data(), 0, nullptr))
    image_fail(name, std::string("damaged PNG image (") + png.message + ")");
  return img;
}

struct JpegError {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void jpeg_exit(j_common_ptr cinfo) {
  auto* err = reinterpret_cast<JpegError*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, err->message);
  std::longjmp(err->jump, 1);
}

void jpeg_silence(j_common_ptr) {}

Image decode_jpeg(const std::string& name, std::string_view bytes) {
  jpeg_decompress_struct cinfo;
  JpegError err;
  cinfo.err = jpeg_std_error(&err.mgr);
  err.mgr.error_exit = jpeg_exit;
  err.mgr.output_message = jpeg_silence;
  err.message[0] = 0;
  // Nothing with a destructor lives between setjmp and the longjmp that may come back here.
  Image* img = new Image;
  if (setjmp(err.jump)) {
    jpeg_destroy_decompress(&cinfo);
    delete img;
    image_fail(name, std::string("bad JPEG image (") + err.message + ")");
  }
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, reinterpret_cast<const unsigned char*>(bytes.data()),
               static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&cinfo, TRUE);
  cinfo.out_color_space = JCS_RGB;
  jpeg_start_decompress(&cinfo);
  const bool too_large = cinfo.output_width == 0 || cinfo.output_height == 0 ||
                         cinfo.output_width > kMaxSide || cinfo.output_height > kMaxSide ||
                         cinfo.output_components != 3;
  if (!too_large) {
    img->width = static_cast<int>(cinfo.output_width);
    img->height = static_cast<int>(cinfo.output_height);
    // RGB rows into the front of the buffer, spread to RGBA from the back afterwards.
    const std::size_t n = static_cast<std::size_t>(img->width) * img->height;
    img->rgba.assign(4 * n, 255);
    while (cinfo.output_scanline < cinfo.output_height) {
      unsigned char* rows[1] = {img->rgba.data() + 3ull * cinfo.output_scanline * img->width};
      jpeg_read_scanlines(&cinfo, rows, 1);
    }
    jpeg_finish_decompress(&cinfo);
    for (std::size_t i = n; i-- > 0;) {
      for (int c = 3; c-- > 0;) img->rgba[4 * i + c] = img->rgba[3 * i + c];
      img->rgba[4 * i + 3] = 255;
    }
  }
  const unsigned w = cinfo.output_width, h = cinfo.output_height;
  jpeg_destroy_decompress(&cinfo);
  Image out = std::move(*img);
  delete img;
  if (too_large)
    image_fail(name, "JPEG image of " + std::to_string(w) + " × " + std::to_string(h) +
                         " pixels (at most " + std::to_string(kMaxSide) + " on a side, RGB)");
  return out;
}

}  // namespace

Image decode_image(const std::string& name, std::string_view bytes) {
  static const unsigned char png_magic[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), png_magic, 8) == 0)
    return decode_png(name, bytes);
  if (bytes.size() >= 3 && static_cast<unsigned char>(bytes[0]) == 0xFF &&
      static_cast<unsigned char>(bytes[1]) == 0xD8 && static_cast<unsigned char>(bytes[2]) == 0xFF)
    return decode_jpeg(name, bytes);
  image_fail(name, "not a PNG or JPEG image");
}

Image read_image(const std::string& path) { return decode_image(path, read_file_bytes(path)); }

std::string encode_png(const Image& image) {
  if (image.empty() || image.rgba.size() != 4ull * image.width * image.height)
    throw InputError("encode_png: an empty image, or one whose pixels do not match its size");
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGBA;
  // Speed over size: no row filters and zlib level 3 (libpng's own choice for the flag). The
  // textured cow's kit is written in 0.52 s instead of 0.78, its files 6 % larger.
  png.flags = PNG_IMAGE_FLAG_FAST;
  // Into a memory stream that grows as it is written: one pass of the compressor (asking
  // png_image_write_to_memory for the size first compresses the whole image twice).
  char* data = nullptr;
  std::size_t size = 0;
  std::FILE* stream = open_memstream(&data, &size);
  if (!stream) throw InputError("encode_png: cannot open a memory stream");
  const bool ok = png_image_write_to_stdio(&png, stream, 0, image.rgba.data(), 0, nullptr) != 0;
  const bool closed = std::fclose(stream) == 0;
  std::string out;
  if (ok && closed) out.assign(data, size);
  std::free(data);
  if (!ok) throw InputError(std::string("encode_png: ") + png.message);
  if (!closed) throw InputError("encode_png: the memory stream could not be closed");
  return out;
}

std::array<double, 3> sample_bilinear(const Image& image, double u, double v) {
  const int w = image.width, h = image.height;
  u = std::isfinite(u) ? u - std::floor(u) : 0.0;
  v = std::isfinite(v) ? v - std::floor(v) : 0.0;
  // Pixel centres at (i + 0.5) / w; v = 1 is the top row.
  const double x = u * w - 0.5, y = (1.0 - v) * h - 0.5;
  const double fx = std::floor(x), fy = std::floor(y);
  const double tx = x - fx, ty = y - fy;
  auto wrap = [](long long i, int n) { return static_cast<int>(((i % n) + n) % n); };
  const int x0 = wrap(static_cast<long long>(fx), w), x1 = wrap(static_cast<long long>(fx) + 1, w);
  const int y0 = wrap(static_cast<long long>(fy), h), y1 = wrap(static_cast<long long>(fy) + 1, h);
  std::array<double, 3> c{};
  for (int k = 0; k < 3; ++k) {
    auto at = [&](int px, int py) {
      return image.rgba[4 * (static_cast<std::size_t>(py) * w + px) + k] / 255.0;
    };
    c[k] = (1 - ty) * ((1 - tx) * at(x0, y0) + tx * at(x1, y0)) +
           ty * ((1 - tx) * at(x0, y1) + tx * at(x1, y1));
  }
  return c;
}

void grow_opaque(Image& image, int steps) {
  const int w = image.width, h = image.height;
  if (steps <= 0 || image.empty()) return;
  const auto at = [w](int i, int j) { return 4 * (static_cast<std::size_t>(j) * w + i); };
  // Breadth first from every opaque pixel, one ring of neighbours per step.
  std::vector<std::uint8_t> reached(static_cast<std::size_t>(w) * h, 0);
  std::vector<std::array<int, 2>> ring, next;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      if (image.rgba[at(i, j) + 3]) {
        reached[static_cast<std::size_t>(j) * w + i] = 1;
        ring.push_back({i, j});
      }
  for (int s = 0; s < steps && !ring.empty(); ++s) {
    next.clear();
    for (const auto& [i, j] : ring)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int x = i + di, y = j + dj;
          if (x < 0 || y < 0 || x >= w || y >= h || reached[static_cast<std::size_t>(y) * w + x])
            continue;
          reached[static_cast<std::size_t>(y) * w + x] = 1;
          std::copy_n(&image.rgba[at(i, j)], 4, &image.rgba[at(x, y)]);
          next.push_back({x, y});
        }
    ring.swap(next);
  }
}

}  // namespace qc
