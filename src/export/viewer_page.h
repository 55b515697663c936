#pragma once
/// \file viewer_page.h
/// viewer.html: one self-contained page (no network, opens from file://) showing the kit's
/// assembled model (three.js, bundled into the page at build time) beside its pages (SVG),
/// linked: pointing at a piece or an edge label in either view lights up it and its partners
/// in both; a side panel gives the piece's surface, method, stretch and page, and the build
/// order. viewer/src/viewer.js is the page's code; docs/viewer.md its data and test contract.

#include <nlohmann/json.hpp>
#include <string>

#include "cut/cut_pieces.h"
#include "export/assembled_model.h"
#include "io/read_mesh.h"
#include "layout/layout.h"

namespace qc {

/// The page. `report` is the kit's report.json (its "pieces" give each piece's "type",
/// "method", "stretch_p95" and "stretch_max"); `texture` the kit's (kit_texture), empty for a
/// kit without colour, and `textured_pieces` which pieces have colour in it (the others keep
/// their assembled_colour); `title` names the model (HTML-escaped here).
/// Once drawn, the page's <body> carries data-ready="true" and data-pieces="N".
std::string viewer_html(const LoadedMesh& mesh, const PieceSet& pieces, const Layout& layout,
                        const nlohmann::ordered_json& report, const KitTexture& texture,
                        const std::vector<char>& textured_pieces, const std::string& title);

}  // namespace qc
