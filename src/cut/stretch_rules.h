#pragma once
/// \file stretch_rules.h
/// The thesis's cutting rules sized by a stretch budget (docs/cut.md, "Stretch paper can
/// take"): how many gores an ellipsoid region gets and where the level cuts of hyperboloids and
/// paraboloids go, so that the flat pieces strain no more than paper takes.
///
/// A flat map whose boundary keeps its 3D lengths (what glues exactly) strains its inside by
/// about |K| w² / 8 across a strip of width w on a surface of Gaussian curvature K, and by
/// |K| ρ² / 4 at the middle of a cap of geodesic radius ρ. Both fall with the square of the
/// piece's width, so the rules choose widths, not counts.

#include <vector>

#include "core/types.h"
#include "quadric/classify.h"

namespace qc {

/// |K| w² / 8: the strain of a boundary-exact flat map of a strip of width w (any length unit,
/// K in its inverse square).
double strip_strain(double gaussian_curvature, double width);

/// |K| ρ² / 4: the strain at the middle of a boundary-exact flat map of a cap of geodesic
/// radius ρ.
double cap_strain(double gaussian_curvature, double radius);

/// The largest strip strain of an ellipsoid region cut into `gores` gores evenly spaced in u:
/// the maximum over the region's points (u, v) of strip_strain(K, (2π / gores) |∂X/∂u|), each
/// gore as wide as the meridians around it are apart.
/// \param q an ellipsoid; \param uv points of the region in q's chart (from_uv)
double gore_strain(const CanonicalQuadric& q, const std::vector<Vec2>& uv, int gores);

/// The fewest gores (1 … max_gores) whose gore_strain is at most `strain`; max_gores when
/// none is.
int gores_for_strain(const CanonicalQuadric& q, const std::vector<Vec2>& uv, double strain,
                     int max_gores);

/// The same ellipsoid in the frame whose z axis (the gores' axis: meridians run from pole to
/// pole about it) makes its gores strain least over `points` (3D points of the region): on a
/// triaxial ellipsoid a gore about the long axis is narrow where the surface is most curved,
/// one about the short axis wide there. Another frame only when its gore_strain at the same
/// count is under three quarters of q's own, so that a near-sphere keeps its frame, and only one
/// about which every loop of `loops` (the region's boundary loops, 3D points in order) winds as
/// many times as about q's axis: a band stays a band, a cap a cap.
CanonicalQuadric gore_frame(const CanonicalQuadric& q, const std::vector<Vec3>& points,
                            const std::vector<std::vector<Vec3>>& loops = {});

/// Where the level cuts v = const go on a hyperboloid or paraboloid region so that every band
/// between two of them (or a region end) strains at most `strain`: the region's points are
/// binned by v over [v_lo, v_hi]; each bin's width on the surface (the largest |∂X/∂v| of its
/// points times its v span) is weighed by √|K| (the largest of its points); the bands then
/// share the weighed height evenly, a band taking 2√(2 strain) of it (strip_strain) and a cap
/// about a pole in `poles` (one of v_lo, v_hi) 2√strain (cap_strain). At most max_levels,
/// sorted; none where the region needs none.
/// \param q a surface with a chart; \param uv points of the region in its chart
std::vector<double> levels_for_strain(const CanonicalQuadric& q, const std::vector<Vec2>& uv,
                                      double v_lo, double v_hi, const std::vector<double>& poles,
                                      double strain, int max_levels);

}  // namespace qc
