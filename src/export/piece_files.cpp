#include "export/piece_files.h"

#include <functional>

#include "core/number_text.h"

namespace qc {
namespace {

/// One `o piece-<id>` per piece: `v` in input units, `vt` from `uv_of(piece index)` scaled by
/// `uv_scale`, `f v/vt`.
std::string pieces_as_obj(const LoadedMesh& m, const PieceSet& ps, const std::string& header,
                          const std::function<const std::vector<Vec2>&(std::size_t)>& uv_of,
                          double uv_scale) {
  std::string out = header;
  std::size_t base = 1;
  for (std::size_t i = 0; i < ps.pieces.size(); ++i) {
    const Piece& p = ps.pieces[i];
    out += "o piece-" + std::to_string(i) + "\n";
    for (const Vec3& v : p.mesh.V) {
      const Vec3 q = m.normalization.to_input(v);
      out += 'v';
      for (int k = 0; k < 3; ++k) out += ' ', append_general(out, q[k], 17);
      out += '\n';
    }
    for (const Vec2& t : uv_of(i)) {
      out += "vt";
      for (int k = 0; k < 2; ++k) out += ' ', append_general(out, uv_scale * t[k], 17);
      out += '\n';
    }
    for (const Tri& t : p.mesh.F) {
      out += 'f';
      for (int k = 0; k < 3; ++k) {
        out += ' ';
        append_decimal(out, base + t[k]);
        out += '/';
        append_decimal(out, base + t[k]);
      }
      out += '\n';
    }
    base += p.mesh.V.size();
  }
  return out;
}

}  // namespace

std::string pieces3d_obj(const LoadedMesh& m, const PieceSet& ps) {
  return pieces_as_obj(
      m, ps, "# quadcraft pieces: 3D on their quadrics (input units); vt = the quadric's (u, v)\n",
      [&](std::size_t i) -> const std::vector<Vec2>& { return ps.pieces[i].uv; }, 1.0);
}

nlohmann::ordered_json pieces_report(const LoadedMesh& m, const PieceSet& ps) {
  const Normalization& n = m.normalization;
  nlohmann::ordered_json j;
  {
    // The mesh the kit was made from (after repair, input units): evaluate checks it.
    Vec3 lo = n.to_input(m.mesh.V.at(0)), hi = lo;
    for (const Vec3& v : m.mesh.V) {
      const Vec3 p = n.to_input(v);
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
    }
    j["input"] = {{"vertices", m.mesh.V.size()},
                  {"faces", m.mesh.F.size()},
                  {"bbox", {{"min", lo}, {"max", hi}}}};
  }
  nlohmann::ordered_json pieces = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < ps.pieces.size(); ++i) {
    const Piece& p = ps.pieces[i];
    double area = 0;
    for (const Tri& t : p.mesh.F)
      area += 0.5 * norm(cross(p.mesh.V[t[1]] - p.mesh.V[t[0]], p.mesh.V[t[2]] - p.mesh.V[t[0]]));
    pieces.push_back({{"id", i},
                      {"region", p.region},
                      {"type", to_string(p.surface.type)},
                      {"triangles", p.mesh.F.size()},
                      {"vertices", p.mesh.V.size()},
                      {"cuts", p.cuts},
                      {"boundary_loops", p.boundary.size()},
                      {"area", n.area_to_input(area)},
                      {"notes", p.notes}});
  }
  j["pieces"] = pieces;
  nlohmann::ordered_json cuts = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < ps.cuts.size(); ++i) {
    const CutLine& c = ps.cuts[i];
    cuts.push_back({{"id", i},
                    {"region", c.region},
                    {"rule", c.rule},
                    {"parameter", c.parameter},
                    {"pieces", {c.pieces[0], c.pieces[1]}},
                    {"length", n.length_to_input(c.length)},
                    {"closed", c.closed}});
  }
  j["cuts"] = cuts;
  j["cut_notes"] = ps.notes;
  return j;
}

std::string pieces_obj(const LoadedMesh& m, const FlatSet& fs, double mm) {
  return pieces_as_obj(
      m, fs.pieces,
      "# quadcraft pieces: v = 3D (input units), vt = flat on paper (mm, true size)\n",
      [&](std::size_t i) -> const std::vector<Vec2>& { return fs.flat[i].uv; }, mm);
}

std::string pieces_on_pages_obj(const LoadedMesh& m, const PieceSet& ps,
                                const std::vector<std::vector<Vec2>>& page_uv) {
  return pieces_as_obj(
      m, ps,
      "# quadcraft pieces: v = 3D (input units), vt = on the piece's page (mm, true size, origin "
      "at "
      "the page's top-left, y down)\n",
      [&](std::size_t i) -> const std::vector<Vec2>& { return page_uv[i]; }, 1.0);
}

nlohmann::ordered_json flat_pieces_report(const LoadedMesh& m, const FlatSet& fs, double mm) {
  nlohmann::ordered_json j = pieces_report(m, fs.pieces);
  for (std::size_t i = 0; i < fs.flat.size(); ++i) {
    const FlatPiece& f = fs.flat[i];
    auto& jp = j["pieces"][i];
    jp["method"] = to_string(f.method);
    // At print scale: paper lengths over model lengths, both at true size.
    jp["stretch_p95"] = f.quality.strain_p95;
    jp["stretch_max"] = f.quality.strain_max;
    jp["stretch_mean"] = f.quality.mean_stretch;
    jp["boundary_error"] = f.quality.boundary_error;
    jp["D"] = mm * f.quality.D;
    jp["splits"] = f.splits;
    jp["original_piece"] = f.original;
    jp["max_boundary_error"] = f.quality.max_boundary_error;
    jp["flipped"] = f.quality.flipped;
    jp["overlap"] = f.quality.overlap;
    jp["area_ratio"] = f.quality.area_ratio;
    // The surface the piece is printed for: the model's own, or a developable one through its
    // outline that lies within shape_error_mm of it.
    jp["developable"] = fs.pieces.pieces[i].shape_error > 0;
    jp["shape_error_mm"] = mm * fs.pieces.pieces[i].shape_error;
  }
  return j;
}

}  // namespace qc
