#pragma once
/// \file kit_files.h
/// The printable kit as files: pattern pages (SVG per page, one PDF, a PNG preview), the
/// assembled model (OBJ + MTL), and the layout's part of report.json.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cut/cut_pieces.h"
#include "export/piece_raster.h"
#include "io/read_mesh.h"
#include "layout/layout.h"
#include "unfold/flatten_pieces.h"

namespace qc {

/// One page as SVG in mm (viewBox = the page), for printing and cutting machines: group
/// `cut` (red: outlines of pieces with their tabs), group `score` (blue, dashed: tab fold
/// lines), group `labels` (black text). Numbers printed to 0.0001 mm, so the file depends only
/// on the layout.
/// With `colour` (one raster per piece, colour_pieces), group `colour` first holds each
/// piece's colour as an embedded PNG image under its lines, and the labels get a white halo.
/// \param page 0-based
std::string page_svg(const Layout& layout, int page, const std::vector<PieceRaster>& colour = {});

/// Every page in one vector PDF (Cairo), and after them, when `legend` is not empty, a page
/// listing its lines.
/// With `colour`, each piece's colour image is printed under its lines (labels with a white halo).
std::string patterns_pdf(const Layout& layout, const std::vector<std::string>& legend,
                         const std::vector<PieceRaster>& colour = {});

/// One page as a PNG image at `px_per_mm`, pieces shaded, or in their colour where `colour`
/// has their raster.
std::string page_png(const Layout& layout, int page, double px_per_mm,
                     const std::vector<PieceRaster>& colour = {});

/// The order to build the model in: from the largest piece, neighbour by neighbour (breadth
/// first over glued pairs, longer shared edges first).
std::vector<int> build_order(const Layout& layout);

/// The legend page's lines: pieces with their quadric types, pages, areas and stretch on paper
/// (95th percentile and largest, %), then the build order.
std::vector<std::string> legend_lines(const Layout& layout, const FlatSet& flat);

/// Adds to `report`: "pages", "paper" {"width_mm", "height_mm", "margin_mm"}, "utilisation",
/// each piece's "page" (1-based, as in page-NN.svg) and "name", "seams" [{"id", "kind",
/// "label", "pieces", "tabs", "length_mm"}] (every glued pair, seams and cuts; "label" as
/// printed), "pairs_without_tab" (glued pairs of pieces, or of a piece with itself, whose
/// every shared seam and cut has a tab on neither side: evaluate's count), "seams_without_tab"
/// (the entries of "seams" with a tab on neither side), "labels_omitted" (edge
/// labels with no room clear of the outline and the other labels), "names_omitted" (pieces too
/// small for their name) and "layout_notes".
void add_layout_report(nlohmann::ordered_json& report, const Layout& layout);

}  // namespace qc
