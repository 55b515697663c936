#include "export/viewer_page.h"

#include <cmath>
#include <string_view>

#include "core/base64.h"
#include "core/errors.h"
#include "export/kit_files.h"
#include "layout/text_metrics.h"

// The page's template and its script (viewer/src/viewer.html, and viewer/src/viewer.js bundled
// with three.js by esbuild at build time), linked into the program.
#ifndef QC_VIEWER_TEMPLATE
#error "QC_VIEWER_TEMPLATE (the path of viewer/src/viewer.html) must be defined"
#endif
#ifndef QC_VIEWER_SCRIPT
#error "QC_VIEWER_SCRIPT (the path of the bundled viewer script) must be defined"
#endif
#define QC_EMBED(name, path)            \
  __asm__(                              \
      ".section .rodata\n"              \
      ".global " #name "_begin\n" #name \
      "_begin:\n"                       \
      ".incbin \"" path                 \
      "\"\n"                            \
      ".global " #name "_end\n" #name   \
      "_end:\n"                         \
      ".previous\n");                   \
  extern "C" const char name##_begin[]; \
  extern "C" const char name##_end[];
QC_EMBED(qc_viewer_template, QC_VIEWER_TEMPLATE)
QC_EMBED(qc_viewer_script, QC_VIEWER_SCRIPT)

namespace qc {
namespace {

/// x rounded to 1e-4 (mm on paper; model units are rounded relative to the model's size by the
/// caller), so that the page's numbers stay short.
double r4(double x) { return std::round(x * 1e4) / 1e4; }

nlohmann::json flat_points(const std::vector<Vec2>& pts) {
  nlohmann::json a = nlohmann::json::array();
  for (const Vec2& p : pts) a.push_back(r4(p[0])), a.push_back(r4(p[1]));
  return a;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

/// Text put inside a <script> element: "</" written as "<\/" so that it cannot close it (in
/// JSON and in JavaScript strings both mean the same).
std::string script_safe(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '<' && i + 1 < s.size() && s[i + 1] == '/') {
      out += "<\\/";
      ++i;
    } else {
      out += s[i];
    }
  }
  return out;
}

/// One piece as the page's script reads it.
nlohmann::json piece_data(const LoadedMesh& mesh, const Piece& piece, const PlacedPiece& placed,
                          const nlohmann::json& entry, const KitTexture& texture, bool textured,
                          std::size_t k) {
  nlohmann::json p;
  p["name"] = placed.name;
  p["page"] = placed.page;
  p["type"] = entry.value("type", "");
  p["method"] = entry.value("method", "");
  p["stretch_p95"] = entry.value("stretch_p95", 0.0);
  p["stretch_max"] = entry.value("stretch_max", 0.0);
  p["area_mm2"] = r4(placed.area_mm2);
  const auto c = assembled_colour(k);
  p["colour"] = {r4(c[0]), r4(c[1]), r4(c[2])};
  // Model coordinates in input units, to 1e-6 of the model's size.
  const double unit = 1e-6 / mesh.normalization.scale;
  nlohmann::json pos = nlohmann::json::array(), tri = nlohmann::json::array();
  for (const Vec3& v : piece.mesh.V) {
    const Vec3 q = mesh.normalization.to_input(v);
    for (int d = 0; d < 3; ++d) pos.push_back(std::round(q[d] / unit) * unit);
  }
  for (const Tri& t : piece.mesh.F) tri.push_back(t[0]), tri.push_back(t[1]), tri.push_back(t[2]);
  p["positions"] = std::move(pos);
  p["triangles"] = std::move(tri);
  if (textured && placed.uv.size() == piece.mesh.V.size() && placed.page >= 0) {
    nlohmann::json tex = nlohmann::json::array();
    for (const Vec2& uv : placed.uv) {
      const Vec2 t = texture.coordinate(placed.page, uv);
      tex.push_back(std::round(t[0] * 1e6) / 1e6), tex.push_back(std::round(t[1] * 1e6) / 1e6);
    }
    p["tex"] = std::move(tex);
  }
  nlohmann::json cut = nlohmann::json::array(), folds = nlohmann::json::array(),
                 labels = nlohmann::json::array(), edges = nlohmann::json::array();
  for (const auto& loop : placed.cut_lines) cut.push_back(flat_points(loop));
  for (const Tab& t : placed.tabs)
    folds.push_back(flat_points(std::vector<Vec2>(
        t.outline.begin(),
        t.outline.begin() + std::min<std::size_t>(t.base_points, t.outline.size()))));
  for (const Label& l : placed.labels)
    labels.push_back({{"text", l.text},
                      {"x", r4(l.at[0])},
                      {"y", r4(l.at[1])},
                      {"angle", r4(l.angle)},
                      {"em", r4(l.size_mm * kEmPerCap)},
                      {"glue", l.glue}});
  for (const GluePart& g : placed.edges)
    edges.push_back({{"glue", g.glue},
                     {"side", g.side},
                     {"vertices", g.vertices},
                     {"poly", flat_points(g.poly)}});
  p["cut"] = std::move(cut);
  p["folds"] = std::move(folds);
  p["labels"] = std::move(labels);
  p["edges"] = std::move(edges);
  return p;
}

}  // namespace

std::string viewer_html(const LoadedMesh& mesh, const PieceSet& pieces, const Layout& layout,
                        const nlohmann::ordered_json& report, const KitTexture& texture,
                        const std::vector<char>& textured_pieces, const std::string& title) {
  nlohmann::json kit;
  kit["title"] = html_escape(title);
  kit["up_axis"] = mesh.up_axis;
  kit["paper"] = {{"width_mm", layout.paper.width_mm}, {"height_mm", layout.paper.height_mm}};
  kit["pages"] = layout.pages;
  const bool textured = !texture.image.empty();
  if (textured)
    kit["texture"] = {{"png", base64_encode(encode_png(texture.image))},
                      {"columns", texture.columns},
                      {"px_per_mm", texture.px_per_mm},
                      {"page_px", {texture.page_px[0], texture.page_px[1]}},
                      {"width", texture.image.width},
                      {"height", texture.image.height}};
  else
    kit["texture"] = nullptr;
  const nlohmann::json entries =
      report.contains("pieces") ? nlohmann::json(report["pieces"]) : nlohmann::json::array();
  nlohmann::json ps = nlohmann::json::array();
  for (std::size_t k = 0; k < pieces.pieces.size() && k < layout.pieces.size(); ++k) {
    const nlohmann::json entry = k < entries.size() ? entries[k] : nlohmann::json::object();
    // A piece without colour of its own keeps its flat colour in a textured kit.
    const bool coloured =
        textured && k < textured_pieces.size() && textured_pieces[k] && layout.pieces[k].page >= 0;
    ps.push_back(piece_data(mesh, pieces.pieces[k], layout.pieces[k], entry, texture, coloured, k));
  }
  kit["pieces"] = std::move(ps);
  nlohmann::json glue = nlohmann::json::array();
  for (const GlueEdge& g : layout.glue)
    glue.push_back(
        {{"label", g.label}, {"pieces", {g.pieces[0], g.pieces[1]}}, {"closed", g.closed}});
  kit["glue"] = std::move(glue);
  kit["build_order"] = build_order(layout);

  std::string page(qc_viewer_template_begin, qc_viewer_template_end);
  // The keys in the template's order, each looked for after the text put in before it (which
  // may hold anything, the keys included).
  std::size_t from = 0;
  auto put = [&page, &from](const std::string& key, const std::string& value) {
    const std::size_t at = page.find(key, from);
    QC_CHECK(at != std::string::npos, "viewer template lacks " + key);
    page.replace(at, key.size(), value);
    from = at + value.size();
  };
  put("@TITLE@", html_escape(title));
  put("@DATA@", script_safe(kit.dump()));
  put("@SCRIPT@", script_safe(std::string_view(qc_viewer_script_begin,
                                               qc_viewer_script_end - qc_viewer_script_begin)));
  return page;
}

}  // namespace qc
