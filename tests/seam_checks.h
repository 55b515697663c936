#pragma once
/// \file seam_checks.h
/// A check several stages' tests make of a cut's pieces.
#include <gtest/gtest.h>

#include <array>
#include <map>
#include <set>
#include <string>

#include "cut/cut_pieces.h"
#include "seams/seams.h"

namespace qc::test {

/// Both sides of every seam between two regions have the very same vertex positions, and every
/// such seam has its two sides among the pieces.
inline void expect_matching_seams(const PieceSet& pieces, const SeamNetwork& net,
                                  const std::string& what) {
  std::map<int, std::array<std::multiset<Vec3>, 2>> sides;
  for (const Piece& p : pieces.pieces)
    for (const auto& loop : p.boundary)
      for (const PieceEdge& e : loop)
        if (e.kind == EdgeKind::seam) {
          sides[e.id][e.side].insert(p.mesh.V[e.from]);
          sides[e.id][e.side].insert(p.mesh.V[e.to]);
        }
  int seams = 0;
  for (const Seam& s : net.graph.seams) seams += s.regions[1] >= 0;
  EXPECT_EQ(static_cast<int>(sides.size()), seams) << what;
  for (const auto& [id, two] : sides) {
    EXPECT_FALSE(two[0].empty()) << what << " seam " << id;
    EXPECT_EQ(two[0], two[1]) << what << " seam " << id;
  }
}

}  // namespace qc::test
