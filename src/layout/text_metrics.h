#pragma once
/// \file text_metrics.h
/// The size of printed text, laid out by Pango in the kit's font: what the label placement
/// keeps apart, and what the PDF pages draw. Lengths in millimetres.

#include <map>
#include <memory>
#include <string>
#include <utility>

typedef struct _cairo cairo_t;  // cairo.h's own declaration

namespace qc {

/// The font of every label and legend line, in the PDF and named in the SVG pages (Debian's
/// fonts-dejavu-core).
inline constexpr const char* kLabelFont = "DejaVu Sans";
/// Font size (the em, mm) per mm of text height (a capital's height: DejaVu Sans's capitals
/// are 0.729 em high).
inline constexpr double kEmPerCap = 1 / 0.729;

/// A line of text as Pango sets it. The origin is the centre of its logical box (its advance
/// width by the font's ascent plus descent): where a label's `at` is, as SVG's
/// text-anchor="middle" with dominant-baseline="central" places it.
struct TextExtent {
  double width = 0, height = 0;  ///< the ink box (what is printed), mm
  double ink_x = 0, ink_y = 0;   ///< the ink box's centre from the origin, mm (y down)
  double logical_width = 0, logical_height = 0;
};

/// Measures text in kLabelFont at font size em_mm, with hinting off (the outlines as designed,
/// at any scale). Results are cached per text and size. Not thread-safe: one per thread.
/// \throw qc::OutputError when Pango finds no font at all
class TextMetrics {
 public:
  TextMetrics();
  ~TextMetrics();
  TextMetrics(const TextMetrics&) = delete;
  TextMetrics& operator=(const TextMetrics&) = delete;

  const TextExtent& measure(const std::string& text, double em_mm);

 private:
  struct Pango;
  std::unique_ptr<Pango> pango_;
  std::map<std::pair<std::string, double>, TextExtent> cache_;
};

/// One-off: measure_text("S12.3", 3 * kEmPerCap) is the ink box of that label 3 mm high.
TextExtent measure_text(const std::string& text, double em_mm);

/// Draws text in kLabelFont at font size em_mm (cairo user units) with the centre of its
/// logical box at cairo's current origin, set as TextMetrics measures it.
void draw_text_centred(cairo_t* cr, const std::string& text, double em_mm);

/// The outline of the text draw_text_centred draws, stroked `halo_mm` wide in the current
/// source (a halo that keeps it legible over a picture, drawn before the text).
void draw_text_halo(cairo_t* cr, const std::string& text, double em_mm, double halo_mm);

/// Draws text with the left end of its baseline at (x, y).
void draw_text_at(cairo_t* cr, const std::string& text, double em_mm, double x, double y);

}  // namespace qc
