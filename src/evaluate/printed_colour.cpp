#include "evaluate/printed_colour.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/base64.h"
#include "core/errors.h"
#include "export/piece_raster.h"
#include "io/image.h"

namespace qc {
namespace {

/// An image of a page: its pixels and the rectangle it covers (mm).
struct PageImage {
  Image image;
  double x = 0, y = 0, width = 0, height = 0;
};

/// The value of attribute `name` in the element text `el`, or nothing.
std::optional<std::string> attribute(const std::string& el, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const std::size_t at = el.find(key);
  if (at == std::string::npos) return std::nullopt;
  const std::size_t from = at + key.size(), to = el.find('"', from);
  if (to == std::string::npos) return std::nullopt;
  return el.substr(from, to - from);
}

std::optional<double> number(const std::optional<std::string>& s) {
  if (!s) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s->c_str(), &end);
  if (end == s->c_str() || !std::isfinite(v)) return std::nullopt;
  return v;
}

/// The images of a page's `colour` group, in the order they are drawn.
std::vector<PageImage> read_page_images(const std::string& path) {
  std::ifstream in(path);
  if (!in) return {};
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str();
  const std::size_t g = s.find("<g id=\"colour\"");
  if (g == std::string::npos) return {};
  const std::size_t end = s.find("</g>", g);
  std::vector<PageImage> out;
  for (std::size_t at = s.find("<image", g); at != std::string::npos && at < end;
       at = s.find("<image", at + 1)) {
    const std::size_t close = s.find("/>", at);
    if (close == std::string::npos) throw InputError(path + ": an <image> element is not closed");
    const std::string el = s.substr(at, close - at);
    PageImage img;
    const auto x = number(attribute(el, "x")), y = number(attribute(el, "y"));
    const auto w = number(attribute(el, "width")), h = number(attribute(el, "height"));
    auto href = attribute(el, "href");
    if (!href) href = attribute(el, "xlink:href");
    const std::string prefix = "data:image/png;base64,";
    if (!x || !y || !w || !h || !(*w > 0 && *h > 0) || !href || href->rfind(prefix, 0) != 0)
      throw InputError(
          path + ": an image of the colour group needs x, y, width, height and an embedded PNG");
    const auto bytes = base64_decode(std::string_view(*href).substr(prefix.size()));
    if (!bytes) throw InputError(path + ": an embedded image is not base64");
    img.image = decode_image(path + " (embedded image)", *bytes);
    img.x = *x, img.y = *y, img.width = *w, img.height = *h;
    out.push_back(std::move(img));
  }
  return out;
}

/// The printed colour (0–255) at p: the last image drawn over p with an opaque pixel there.
std::optional<std::array<double, 3>> printed_at(const std::vector<PageImage>& images,
                                                const Vec2& p) {
  for (auto it = images.rbegin(); it != images.rend(); ++it) {
    const double fx = (p[0] - it->x) / it->width, fy = (p[1] - it->y) / it->height;
    if (!(fx >= 0 && fy >= 0 && fx < 1 && fy < 1)) continue;
    const int i = std::min(it->image.width - 1, static_cast<int>(fx * it->image.width));
    const int j = std::min(it->image.height - 1, static_cast<int>(fy * it->image.height));
    const std::uint8_t* px =
        &it->image.rgba[4 * (static_cast<std::size_t>(j) * it->image.width + i)];
    if (px[3] < 128) continue;
    return std::array<double, 3>{double(px[0]), double(px[1]), double(px[2])};
  }
  return std::nullopt;
}

}  // namespace

PrintedColour measure_printed_colour(const std::string& dir, int pages,
                                     const std::vector<PrintedPoint>& points,
                                     const LoadedMesh& input) {
  PrintedColour out;
  out.input_has_colour = input.colour.any();
  if (!out.input_has_colour) return out;
  std::vector<std::vector<PageImage>> images(std::max(0, pages));
  for (int p = 0; p < pages; ++p) {
    char name[32];
    std::snprintf(name, sizeof name, "page-%02d.svg", p + 1);
    images[p] = read_page_images((std::filesystem::path(dir) / name).string());
    out.images += static_cast<int>(images[p].size());
  }
  const SurfaceColourSampler sampler(input);
  std::vector<double> errors;
  for (const PrintedPoint& q : points) {
    const auto want = sampler.colour_near(input.normalization.to_normalized(q.point));
    if (!want) continue;
    ++out.samples;
    const auto got =
        q.page >= 0 && q.page < pages ? printed_at(images[q.page], q.at_mm) : std::nullopt;
    if (!got) {
      ++out.uncovered;
      continue;
    }
    double e = 0;
    for (int k = 0; k < 3; ++k) e = std::max(e, std::abs((*got)[k] - 255 * (*want)[k]));
    errors.push_back(e);
  }
  if (!errors.empty()) {
    std::sort(errors.begin(), errors.end());
    out.within_30 =
        static_cast<double>(std::upper_bound(errors.begin(), errors.end(), 30.0) - errors.begin()) /
        errors.size();
    out.median_error = errors[errors.size() / 2];
    out.p95_error = errors[std::min(errors.size() - 1, errors.size() * 95 / 100)];
  }
  return out;
}

}  // namespace qc
