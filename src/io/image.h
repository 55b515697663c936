#pragma once
/// \file image.h
/// Texture images: PNG and JPEG files decoded to 8-bit RGBA (libpng, libjpeg), and sampled.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace qc {

/// An image in memory: `width` × `height` pixels, RGBA, 8 bits per channel, row 0 at the top.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  ///< 4 · width · height bytes
  bool empty() const { return width <= 0 || height <= 0; }
};

/// Decodes a PNG or JPEG image held in memory (told apart by their first bytes). `name` names
/// it in errors (a file path, or "embedded texture 0").
/// \throws InputError "NAME: problem" when the bytes are neither format, are damaged or truncated,
///         or describe an image over 16384 pixels on a side.
Image decode_image(const std::string& name, std::string_view bytes);

/// Reads and decodes an image file (decode_image). \throws InputError as decode_image, and when
/// the file is missing or unreadable.
Image read_image(const std::string& path);

/// The image as a PNG file's bytes (RGBA, 8 bits per channel).
/// \throws InputError when libpng cannot encode it (an empty image, or out of memory)
std::string encode_png(const Image& image);

/// The colour at texture coordinates (u, v) — u from left to right, v from bottom to top, both
/// wrapping around (repeat) — bilinear between the four nearest pixel centres; RGB in [0, 1].
/// \pre !image.empty()
std::array<double, 3> sample_bilinear(const Image& image, double u, double v);

/// Grows the image's opaque pixels (alpha > 0) by up to `steps` pixels into the transparent
/// ones around them: a transparent pixel within `steps` 8-neighbour steps of an opaque one
/// takes the colour of the nearest (breadth first, ties to the earlier pixel in row order).
/// Linear in the number of pixels. For bleed past a printed outline, and texture atlases whose
/// bilinear lookups must not reach the background.
void grow_opaque(Image& image, int steps);

}  // namespace qc
