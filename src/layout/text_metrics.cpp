#include "layout/text_metrics.h"

#include <cairo.h>
#include <pango/pangocairo.h>

#include "core/errors.h"

namespace qc {
namespace {

/// Text is set at this many units to the em and scaled to its size: Pango's glyph positions
/// are whole device units, which at a few millimetres to the em would be far too coarse.
constexpr double kReferenceEm = 1000;

/// Outlines as designed: no hinting of shapes or metrics (they would snap to whole units).
void set_unhinted(PangoContext* ctx) {
  cairo_font_options_t* fo = cairo_font_options_create();
  cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
  pango_cairo_context_set_font_options(ctx, fo);
  cairo_font_options_destroy(fo);
  pango_context_set_round_glyph_positions(ctx, FALSE);
}

/// A layout of `text` at the reference size in `ctx`.
PangoLayout* reference_layout(PangoContext* ctx, const std::string& text) {
  PangoLayout* layout = pango_layout_new(ctx);
  PangoFontDescription* font = pango_font_description_from_string(kLabelFont);
  pango_font_description_set_absolute_size(font, kReferenceEm * PANGO_SCALE);
  pango_layout_set_font_description(layout, font);
  pango_font_description_free(font);
  pango_layout_set_text(layout, text.data(), static_cast<int>(text.size()));
  return layout;
}

TextExtent extent_of(PangoLayout* layout, double em_mm) {
  PangoRectangle ink, logical;
  pango_layout_get_extents(layout, &ink, &logical);
  const double s = em_mm / (kReferenceEm * PANGO_SCALE);
  TextExtent e;
  e.width = s * ink.width;
  e.height = s * ink.height;
  e.logical_width = s * logical.width;
  e.logical_height = s * logical.height;
  e.ink_x = s * (ink.x + 0.5 * ink.width - (logical.x + 0.5 * logical.width));
  e.ink_y = s * (ink.y + 0.5 * ink.height - (logical.y + 0.5 * logical.height));
  return e;
}

}  // namespace

struct TextMetrics::Pango {
  PangoFontMap* map = nullptr;
  PangoContext* ctx = nullptr;
};

TextMetrics::TextMetrics() : pango_(std::make_unique<Pango>()) {
  pango_->map = pango_cairo_font_map_new();
  pango_->ctx = pango_font_map_create_context(pango_->map);
  if (!pango_->ctx) throw OutputError("text: Pango has no font map");
  set_unhinted(pango_->ctx);
}

TextMetrics::~TextMetrics() {
  if (pango_->ctx) g_object_unref(pango_->ctx);
  if (pango_->map) g_object_unref(pango_->map);
}

const TextExtent& TextMetrics::measure(const std::string& text, double em_mm) {
  const auto key = std::make_pair(text, em_mm);
  if (auto it = cache_.find(key); it != cache_.end()) return it->second;
  PangoLayout* layout = reference_layout(pango_->ctx, text);
  const TextExtent e = extent_of(layout, em_mm);
  g_object_unref(layout);
  return cache_.emplace(key, e).first->second;
}

TextExtent measure_text(const std::string& text, double em_mm) {
  TextMetrics m;
  return m.measure(text, em_mm);
}

namespace {

/// Draws the layout of `text` with its logical box's top-left corner at (x, y) of a frame
/// scaled to the reference size, after `place` has moved cairo's origin.
/// With halo_mm > 0, strokes the glyphs' outlines that wide (round joins) instead of filling them.
void draw_reference(cairo_t* cr, const std::string& text, double em_mm, bool centred, double x,
                    double y, double halo_mm = 0) {
  cairo_save(cr);
  cairo_translate(cr, x, y);
  const double s = em_mm / kReferenceEm;
  cairo_scale(cr, s, s);
  PangoContext* ctx = pango_cairo_create_context(cr);
  set_unhinted(ctx);
  PangoLayout* layout = reference_layout(ctx, text);
  PangoRectangle logical;
  pango_layout_get_extents(layout, nullptr, &logical);
  const double w = static_cast<double>(logical.width) / PANGO_SCALE,
               h = static_cast<double>(logical.height) / PANGO_SCALE;
  const double baseline = static_cast<double>(pango_layout_get_baseline(layout)) / PANGO_SCALE;
  if (centred)
    cairo_move_to(cr, -0.5 * w - static_cast<double>(logical.x) / PANGO_SCALE,
                  -0.5 * h - static_cast<double>(logical.y) / PANGO_SCALE);
  else
    cairo_move_to(cr, 0, -baseline);
  if (halo_mm > 0) {
    pango_cairo_layout_path(cr, layout);
    cairo_set_line_width(cr, halo_mm / s);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_stroke(cr);
  } else {
    pango_cairo_show_layout(cr, layout);
  }
  g_object_unref(layout);
  g_object_unref(ctx);
  cairo_restore(cr);
}

}  // namespace

void draw_text_centred(cairo_t* cr, const std::string& text, double em_mm) {
  draw_reference(cr, text, em_mm, true, 0, 0);
}

void draw_text_halo(cairo_t* cr, const std::string& text, double em_mm, double halo_mm) {
  draw_reference(cr, text, em_mm, true, 0, 0, halo_mm);
}

void draw_text_at(cairo_t* cr, const std::string& text, double em_mm, double x, double y) {
  draw_reference(cr, text, em_mm, false, x, y);
}

}  // namespace qc
