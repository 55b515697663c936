#include "cut/piece_split.h"

#include <map>
#include <set>

#include "cut/split_mesh.h"

namespace qc {

std::vector<Piece> split_piece(const Piece& piece, const std::vector<int>& path, int cut_id) {
  std::map<std::pair<int, int>, bool> on_path;  // undirected → runs along the path's direction
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const int a = path[i], b = path[i + 1];
    on_path[{std::min(a, b), std::max(a, b)}] = a < b;
  }
  std::map<std::pair<int, int>, PieceEdge> old_boundary;
  for (const auto& loop : piece.boundary)
    for (const PieceEdge& e : loop) old_boundary[{e.from, e.to}] = e;
  const SplitMesh split = split_along_edges(piece.mesh.F, [&](int a, int b) {
    return on_path.count({std::min(a, b), std::max(a, b)}) > 0;
  });
  int count = 0;
  const std::vector<int> comp = triangle_components(split.F, count);
  std::vector<Piece> out;
  for (int c = 0; c < count; ++c) {
    Piece p;
    p.region = piece.region;
    p.surface = piece.surface;
    p.notes = piece.notes;
    std::map<int, int> local;
    std::vector<int> orig;
    for (std::size_t f = 0; f < split.F.size(); ++f) {
      if (comp[f] != c) continue;
      Tri t;
      for (int k = 0; k < 3; ++k) {
        auto it = local.find(split.F[f][k]);
        if (it == local.end()) {
          it = local.emplace(split.F[f][k], static_cast<int>(p.mesh.V.size())).first;
          const int o = split.origin[split.F[f][k]];
          orig.push_back(o);
          p.mesh.V.push_back(piece.mesh.V[o]);
          p.uv.push_back(piece.uv[o]);
        }
        t[k] = it->second;
      }
      p.mesh.F.push_back(t);
    }
    p.boundary = labelled_boundary(p.mesh.F, [&](int a, int b) {
      PieceEdge e;
      const int oa = orig[a], ob = orig[b];
      auto it = old_boundary.find({oa, ob});
      if (it != old_boundary.end()) {
        e = it->second;
      } else {
        auto pe = on_path.find({std::min(oa, ob), std::max(oa, ob)});
        e.kind = EdgeKind::cut;
        e.id = cut_id;
        e.side = pe != on_path.end() && ((oa < ob) == pe->second) ? 0 : 1;
      }
      return e;
    });
    p.cuts = boundary_cuts(p);
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<std::vector<PieceEdge>> labelled_boundary(const std::vector<Tri>& F,
                                                      const std::function<PieceEdge(int, int)>& label) {
  std::set<std::pair<int, int>> directed;
  for (const Tri& t : F)
    for (int k = 0; k < 3; ++k) directed.insert({t[k], t[(k + 1) % 3]});
  std::multimap<int, PieceEdge> outgoing;
  for (const auto& [a, b] : directed) {
    if (directed.count({b, a})) continue;
    PieceEdge e = label(a, b);
    e.from = a, e.to = b;
    outgoing.insert({a, e});
  }
  std::vector<std::vector<PieceEdge>> loops;
  while (!outgoing.empty()) {
    std::vector<PieceEdge> loop;
    auto it = outgoing.begin();
    const int start = it->first;
    while (it != outgoing.end()) {
      const PieceEdge e = it->second;
      outgoing.erase(it);
      loop.push_back(e);
      if (e.to == start) break;
      it = outgoing.find(e.to);
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

long long euler_characteristic(const Piece& p) {
  long long boundary = 0;
  for (const auto& l : p.boundary) boundary += static_cast<long long>(l.size());
  const long long faces = static_cast<long long>(p.mesh.F.size());
  return static_cast<long long>(p.mesh.V.size()) - (3 * faces + boundary) / 2 + faces;
}

std::vector<int> boundary_cuts(const Piece& p) {
  std::set<int> cuts;
  for (const auto& l : p.boundary)
    for (const PieceEdge& e : l)
      if (e.kind == EdgeKind::cut) cuts.insert(e.id);
  return {cuts.begin(), cuts.end()};
}

}  // namespace qc
