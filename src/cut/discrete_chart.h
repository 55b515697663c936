#pragma once
/// \file discrete_chart.h
/// A chart for any region: the region's own mesh faces, cut to a disk and mapped into the plane
/// (LSCM; where that folds or lays one part over another, ARAP from Tutte's embedding; where
/// that fails too, the disk divided in two along a shortest mesh path and each part charted so;
/// last Tutte's embedding), with the region's seam points placed on the image of the mesh chains
/// they follow. The seam-bounded domain is triangulated there and lifted
/// through the mesh onto the region's quadric where the quadric fits the mesh.

#include <string>
#include <vector>

#include "cut/cut_pieces.h"

namespace qc {

/// Where a seam point sits on its mesh chain: on the chain's edge `edge` (from chain[edge] to
/// chain[edge + 1]), at the fraction `t` ∈ [0, 1] of it.
struct ChainPosition {
  int edge = 0;
  double t = 0;
  /// edge + t: increases strictly along the seam
  double at() const { return edge + t; }
};

/// Places each point of a polyline that follows a chain of mesh vertices (a seam beside its
/// chain) on the chain: the nearest chain point within a window around the same share of arc
/// length, never behind the previous point's, and strictly increasing (points that would share a
/// chain position are spread by 10⁻⁴ of an edge). The first point sits at the chain's start.
/// \param chain the chain's points in order (at least two)
/// \param points the polyline's points in order (at least one)
/// \return one position per point
std::vector<ChainPosition> positions_on_chain(const std::vector<Vec3>& chain,
                                              const std::vector<Vec3>& points);

/// The pieces of one region from its discrete chart (see the file comment). Boundary vertices are
/// the seam points themselves (bit for bit) and the vertices of the cuts that make the region a
/// disk (rule "disk": shortest mesh paths between its boundary loops, or a tree through the
/// corners of a closed region), and of the cuts that divide a disk whose chart fails (rule
/// "chart": a shortest interior mesh path between two seam points about halfway round the
/// disk's boundary from each other and as close as can be; at most three divisions deep, so at
/// most eight pieces, each cut with a piece on either side); interior vertices are the mesh points
/// under the chart lifted onto the quadric within `options.surface_tolerance` of it (blended out to
/// twice that, on the mesh beyond). Every boundary edge of the result is a seam edge (two
/// consecutive seam points) or a cut edge. \param region index of the region in `segmentation`
/// \return the pieces (cut ids local to the result), or none and a note saying why not
PieceSet discrete_chart_pieces(const Mesh& mesh, const Segmentation& segmentation,
                               const SeamNetwork& network, int region, const CutOptions& options);

}  // namespace qc
