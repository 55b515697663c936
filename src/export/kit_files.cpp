#include "export/kit_files.h"

#include <cairo-pdf.h>
#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <numbers>
#include <queue>

#include "core/base64.h"
#include "core/errors.h"
#include "core/number_text.h"
#include "io/image.h"
#include "layout/text_metrics.h"

namespace qc {
namespace {

constexpr double kPtPerMm = 72.0 / 25.4;

std::string num(double x) {
  std::string s;
  append_fixed(s, x, 4);
  if (s == "-0.0000") s = "0.0000";
  return s;
}

std::string path_d(const std::vector<Vec2>& p, bool closed) {
  std::string d;
  for (std::size_t i = 0; i < p.size(); ++i)
    d += (i ? " L" : "M") + num(p[i][0]) + " " + num(p[i][1]);
  if (closed) d += " Z";
  return d;
}

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void check(cairo_surface_t* s, const char* what) {
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS)
    throw OutputError(std::string(what) + ": " + cairo_status_to_string(cairo_surface_status(s)));
}

/// Paints a piece's colour image at its place on the page (mm units), pixels as they are.
void paint_raster(cairo_t* cr, const PieceRaster& r) {
  if (r.image.empty()) return;
  const int w = r.image.width, h = r.image.height;
  cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
  check(img, "piece colour");
  cairo_surface_flush(img);
  unsigned char* data = cairo_image_surface_get_data(img);
  const int stride = cairo_image_surface_get_stride(img);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const std::uint8_t* px = &r.image.rgba[4 * (static_cast<std::size_t>(j) * w + i)];
      // Cairo's ARGB32: premultiplied alpha, one native-endian 32-bit word per pixel.
      const std::uint32_t a = px[3];
      const std::uint32_t word =
          (a << 24) | ((px[0] * a / 255) << 16) | ((px[1] * a / 255) << 8) | (px[2] * a / 255);
      std::memcpy(data + static_cast<std::size_t>(j) * stride + 4 * i, &word, 4);
    }
  cairo_surface_mark_dirty(img);
  cairo_save(cr);
  cairo_translate(cr, r.origin[0], r.origin[1]);
  cairo_scale(cr, r.pixel_mm, r.pixel_mm);
  cairo_set_source_surface(cr, img, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_paint(cr);
  cairo_restore(cr);
  cairo_surface_destroy(img);
}

/// Draws one page in mm units onto a Cairo context: each piece's colour (when `colour` has its
/// raster) or, with `shade`, a flat tint; then the cutting and fold lines and the labels, which
/// over colour get a white halo.
void draw_page(cairo_t* cr, const Layout& layout, int page, bool shade,
               const std::vector<PieceRaster>& colour) {
  if (shade) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
  }
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (std::size_t k = 0; k < layout.pieces.size(); ++k) {
    const PlacedPiece& p = layout.pieces[k];
    if (p.page != page) continue;
    const bool coloured = k < colour.size() && !colour[k].image.empty();
    if (coloured) paint_raster(cr, colour[k]);
    if (shade && !coloured) {
      for (const Tab& t : p.tabs) {
        for (std::size_t i = 0; i < t.outline.size(); ++i)
          (i ? cairo_line_to : cairo_move_to)(cr, t.outline[i][0], t.outline[i][1]);
        cairo_close_path(cr);
      }
      cairo_set_source_rgb(cr, 0.93, 0.93, 0.88);
      cairo_fill(cr);
      for (const auto& line : p.cut_lines) {
        for (std::size_t i = 0; i < line.size(); ++i)
          (i ? cairo_line_to : cairo_move_to)(cr, line[i][0], line[i][1]);
        cairo_close_path(cr);
      }
      cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
      cairo_set_source_rgb(cr, 0.86, 0.91, 0.97);
      cairo_fill(cr);
    }
    cairo_set_line_width(cr, 0.25);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_set_source_rgb(cr, 1, 0, 0);
    for (const auto& line : p.cut_lines) {
      for (std::size_t i = 0; i < line.size(); ++i)
        (i ? cairo_line_to : cairo_move_to)(cr, line[i][0], line[i][1]);
      cairo_close_path(cr);
    }
    cairo_stroke(cr);
    const double dash[2] = {1.0, 1.0};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_source_rgb(cr, 0, 0, 1);
    for (const Tab& t : p.tabs) {
      for (int i = 0; i < t.base_points; ++i)
        (i ? cairo_line_to : cairo_move_to)(cr, t.outline[i][0], t.outline[i][1]);
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    for (const Label& l : p.labels) {
      cairo_save(cr);
      cairo_translate(cr, l.at[0], l.at[1]);
      cairo_rotate(cr, l.angle);
      if (coloured) {
        cairo_set_source_rgb(cr, 1, 1, 1);
        draw_text_halo(cr, l.text, l.size_mm * kEmPerCap, 0.5);
      }
      cairo_set_source_rgb(cr, 0, 0, 0);
      draw_text_centred(cr, l.text, l.size_mm * kEmPerCap);
      cairo_restore(cr);
    }
  }
}

}  // namespace

std::string page_svg(const Layout& layout, int page, const std::vector<PieceRaster>& colour) {
  const double w = layout.paper.width_mm, h = layout.paper.height_mm;
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(w) + "mm\" height=\"" + num(h) +
       "mm\" viewBox=\"0 0 " + num(w) + " " + num(h) + "\">\n";
  s += "<title>quadcraft page " + std::to_string(page + 1) + " of " + std::to_string(layout.pages) +
       "</title>\n";
  bool coloured = false;
  for (std::size_t i = 0; i < layout.pieces.size() && i < colour.size(); ++i) {
    const PieceRaster& r = colour[i];
    if (layout.pieces[i].page != page || r.image.empty()) continue;
    if (!coloured) s += "<g id=\"colour\">\n";
    coloured = true;
    s += "<image x=\"" + num(r.origin[0]) + "\" y=\"" + num(r.origin[1]) + "\" width=\"" +
         num(r.pixel_mm * r.image.width) + "\" height=\"" + num(r.pixel_mm * r.image.height) +
         "\" preserveAspectRatio=\"none\" href=\"data:image/png;base64," +
         base64_encode(encode_png(r.image)) + "\"/>\n";
  }
  if (coloured) s += "</g>\n";
  s += "<g id=\"cut\" fill=\"none\" stroke=\"#ff0000\" stroke-width=\"0.25\" "
       "stroke-linejoin=\"round\">\n";
  for (std::size_t i = 0; i < layout.pieces.size(); ++i) {
    const PlacedPiece& p = layout.pieces[i];
    if (p.page != page) continue;
    for (std::size_t l = 0; l < p.cut_lines.size(); ++l)
      s += "<path id=\"" + p.name + (l ? "-" + std::to_string(l) : std::string()) + "\" d=\"" +
           path_d(p.cut_lines[l], true) + "\"/>\n";
  }
  s += "</g>\n<g id=\"score\" fill=\"none\" stroke=\"#0000ff\" stroke-width=\"0.25\" "
       "stroke-dasharray=\"1 1\">\n";
  for (const PlacedPiece& p : layout.pieces) {
    if (p.page != page) continue;
    for (const Tab& t : p.tabs)
      s += "<path d=\"" +
           path_d(std::vector<Vec2>(t.outline.begin(), t.outline.begin() + t.base_points), false) +
           "\"/>\n";
  }
  s += std::string("</g>\n<g id=\"labels\" font-family=\"") + kLabelFont +
       "\" fill=\"#000000\" text-anchor=\"middle\"" +
       (coloured ? " stroke=\"#ffffff\" stroke-width=\"0.5\" stroke-linejoin=\"round\" "
                   "paint-order=\"stroke\""
                 : "") +
       ">\n";
  for (const PlacedPiece& p : layout.pieces) {
    if (p.page != page) continue;
    for (const Label& l : p.labels) {
      const double deg = l.angle * 180 / std::numbers::pi;
      s += "<text x=\"" + num(l.at[0]) + "\" y=\"" + num(l.at[1]) + "\" font-size=\"" +
           num(l.size_mm * kEmPerCap) + "\" dominant-baseline=\"central\" transform=\"rotate(" +
           num(deg) + " " + num(l.at[0]) + " " + num(l.at[1]) + ")\">" + l.text + "</text>\n";
    }
  }
  s += "</g>\n</svg>\n";
  return s;
}

std::string patterns_pdf(const Layout& layout, const std::vector<std::string>& legend,
                         const std::vector<PieceRaster>& colour) {
  std::string out;
  const double w = layout.paper.width_mm, h = layout.paper.height_mm;
  cairo_surface_t* surface =
      cairo_pdf_surface_create_for_stream(append_to_string, &out, w * kPtPerMm, h * kPtPerMm);
  check(surface, "patterns.pdf");
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_TITLE, "quadcraft patterns");
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, "quadcraft");
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, kPtPerMm, kPtPerMm);
  for (int page = 0; page < layout.pages; ++page) {
    draw_page(cr, layout, page, false, colour);
    cairo_show_page(cr);
  }
  if (!legend.empty()) {
    const double line = 5, top = layout.paper.margin_mm + 5;
    const int per_page = std::max(1, static_cast<int>((h - 2 * layout.paper.margin_mm - 5) / line));
    cairo_set_source_rgb(cr, 0, 0, 0);
    for (std::size_t i = 0; i < legend.size(); ++i) {
      const int row = static_cast<int>(i % per_page);
      draw_text_at(cr, legend[i], 3.2 * kEmPerCap, layout.paper.margin_mm, top + row * line);
      if (row == per_page - 1 || i + 1 == legend.size()) cairo_show_page(cr);
    }
  }
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  check(surface, "patterns.pdf");
  cairo_surface_destroy(surface);
  return out;
}

std::string page_png(const Layout& layout, int page, double px_per_mm,
                     const std::vector<PieceRaster>& colour) {
  const int w = static_cast<int>(std::ceil(layout.paper.width_mm * px_per_mm));
  const int h = static_cast<int>(std::ceil(layout.paper.height_mm * px_per_mm));
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  check(surface, "preview.png");
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, px_per_mm, px_per_mm);
  draw_page(cr, layout, page, true, colour);
  cairo_destroy(cr);
  std::string out;
  cairo_surface_write_to_png_stream(surface, append_to_string, &out);
  check(surface, "preview.png");
  cairo_surface_destroy(surface);
  return out;
}

std::vector<int> build_order(const Layout& layout) {
  const int n = static_cast<int>(layout.pieces.size());
  std::vector<std::map<int, double>> shared(n);
  for (const GlueEdge& g : layout.glue) {
    const int a = g.pieces[0], b = g.pieces[1];
    if (a < 0 || b < 0 || a == b) continue;
    shared[a][b] += g.length_mm[0];
    shared[b][a] += g.length_mm[1];
  }
  std::vector<char> seen(n, 0);
  std::vector<int> order;
  while (static_cast<int>(order.size()) < n) {
    int start = -1;
    for (int i = 0; i < n; ++i)
      if (!seen[i] && (start < 0 || layout.pieces[i].area_mm2 > layout.pieces[start].area_mm2))
        start = i;
    std::queue<int> q;
    q.push(start);
    seen[start] = 1;
    while (!q.empty()) {
      const int a = q.front();
      q.pop();
      order.push_back(a);
      std::vector<std::pair<double, int>> next;
      for (const auto& [b, len] : shared[a])
        if (!seen[b]) next.push_back({-len, b});
      std::sort(next.begin(), next.end());
      for (const auto& [len, b] : next) seen[b] = 1, q.push(b);
    }
  }
  return order;
}

std::vector<std::string> legend_lines(const Layout& layout, const FlatSet& flat) {
  const PieceSet& ps = flat.pieces;
  std::vector<std::string> lines{"quadcraft kit: " + std::to_string(layout.pieces.size()) +
                                     " pieces on " + std::to_string(layout.pages) + " pages",
                                 "stretch on paper: 95th percentile / largest of each piece", ""};
  char buf[200];
  for (std::size_t i = 0; i < layout.pieces.size(); ++i) {
    const UnfoldQuality& q = flat.flat[i].quality;
    const int n =
        std::snprintf(buf, sizeof buf, "%-6s page %-3d %-14s %8.0f mm2  stretch %.1f / %.1f %%",
                      layout.pieces[i].name.c_str(), layout.pieces[i].page + 1,
                      to_string(ps.pieces[i].surface.type), layout.pieces[i].area_mm2,
                      100 * q.strain_p95, 100 * q.strain_max);
    if (ps.pieces[i].shape_error > 0 && n > 0 && n < static_cast<int>(sizeof buf))
      std::snprintf(buf + n, sizeof buf - n, "  developable, within %.1f mm",
                    layout.mm_per_unit * ps.pieces[i].shape_error);
    lines.push_back(buf);
  }
  lines.push_back("");
  lines.push_back("Build order (each piece glues to one before it):");
  std::string row;
  for (int p : build_order(layout)) {
    const std::string item = layout.pieces[p].name + " ";
    if (row.size() + item.size() > 80) lines.push_back(row), row.clear();
    row += item;
  }
  if (!row.empty()) lines.push_back(row);
  return lines;
}

void add_layout_report(nlohmann::ordered_json& report, const Layout& layout) {
  report["pages"] = layout.pages;
  report["paper"] = {{"width_mm", layout.paper.width_mm},
                     {"height_mm", layout.paper.height_mm},
                     {"margin_mm", layout.paper.margin_mm}};
  report["utilisation"] = layout.utilisation;
  report["utilisation_with_tabs"] = layout.utilisation_with_tabs;
  for (std::size_t i = 0; i < layout.pieces.size() && i < report["pieces"].size(); ++i) {
    report["pieces"][i]["page"] = layout.pieces[i].page + 1;
    report["pieces"][i]["name"] = layout.pieces[i].name;
  }
  nlohmann::ordered_json seams = nlohmann::ordered_json::array();
  for (const GlueEdge& g : layout.glue)
    seams.push_back({{"id", g.id},
                     {"kind", to_string(g.kind)},
                     {"label", g.label},
                     {"pieces", {g.pieces[0], g.pieces[1]}},
                     {"tabs", {g.tabs[0], g.tabs[1]}},
                     {"closed", g.closed},
                     {"length_mm", {g.length_mm[0], g.length_mm[1]}}});
  report["seams"] = seams;
  // Glued pairs as evaluate counts them: two pieces (or a piece and itself) glued along one
  // or more seams or cuts, bare when none of these has a tab on either side, unlabelled when
  // none has its label printed on both sides; and the seams and cut parts so.
  std::vector<int> label_sides(layout.glue.size(), 0);
  for (const PlacedPiece& p : layout.pieces)
    for (const Label& l : p.labels)
      if (l.glue >= 0) ++label_sides[l.glue];
  int bare_seams = 0, unlabelled_seams = 0;
  std::map<std::pair<int, int>, std::array<bool, 2>> pair_has;  // piece pair → tab, label
  for (std::size_t k = 0; k < layout.glue.size(); ++k) {
    const GlueEdge& g = layout.glue[k];
    if (g.closed || g.pieces[0] < 0 || g.pieces[1] < 0) continue;
    const bool tab = g.tabs[0] + g.tabs[1] > 0, labelled = label_sides[k] >= 2;
    bare_seams += !tab;
    unlabelled_seams += !labelled;
    auto& has = pair_has[std::minmax(g.pieces[0], g.pieces[1])];
    has[0] |= tab;
    has[1] |= labelled;
  }
  int bare_pairs = 0, unlabelled_pairs = 0;
  for (const auto& [pair, has] : pair_has) bare_pairs += !has[0], unlabelled_pairs += !has[1];
  report["pairs_without_tab"] = bare_pairs;
  report["seams_without_tab"] = bare_seams;
  report["pairs_without_label"] = unlabelled_pairs;
  report["seams_without_label"] = unlabelled_seams;
  report["labels_omitted"] = layout.labels_omitted;
  report["names_omitted"] = layout.names_omitted;
  report["layout_notes"] = layout.notes;
}

}  // namespace qc
