#pragma once
/// \file classify.h
/// Quadric type, canonical frame and parameters (thesis §3.5.1–3.5.2, tables 3.1–3.4 corrected).

#include <string>
#include <vector>

#include "quadric/fit.h"
#include "quadric/moments.h"
#include "quadric/quadric.h"

namespace qc {

/// Every real quadric surface type, and the degenerate and empty cases. `to_string` gives the
/// exact names used in all JSON output.
enum class QuadricType {
  plane,
  ellipsoid,
  hyperboloid1,  ///< one sheet
  hyperboloid2,  ///< two sheets
  elliptic_cone,
  elliptic_paraboloid,
  hyperbolic_paraboloid,
  elliptic_cylinder,
  hyperbolic_cylinder,
  parabolic_cylinder,
  intersecting_planes,
  parallel_planes,
  coincident_planes,  ///< a double plane (n·x + d)² = 0
  line,               ///< x²/a² + y²/b² = 0: a real line only
  point,              ///< x²/a² + y²/b² + z²/c² = 0: a real point only
  empty,              ///< no real points
};

const char* to_string(QuadricType t);
/// All enumerators, in declaration order (for tests and parsing).
const std::vector<QuadricType>& all_quadric_types();

/// A quadric in its canonical frame: q = Rᵀ (p − center) satisfies the type's textbook equation
///
/// | type | canonical equation | `axes` |
/// |---|---|---|
/// | plane | z = 0 | [] |
/// | ellipsoid | x²/a² + y²/b² + z²/c² = 1 | [a, b, c] |
/// | hyperboloid1 | x²/a² + y²/b² − z²/c² = 1 | [a, b, c] |
/// | hyperboloid2 | x²/a² + y²/b² − z²/c² = −1 | [a, b, c] |
/// | elliptic_cone | x²/a² + y²/b² = z² | [a, b] (slopes, no unit) |
/// | elliptic_paraboloid | z = x²/a² + y²/b² | [a, b] |
/// | hyperbolic_paraboloid | z = x²/a² − y²/b² | [a, b] |
/// | elliptic_cylinder | x²/a² + y²/b² = 1 | [a, b] |
/// | hyperbolic_cylinder | x²/a² − y²/b² = 1 | [a, b] |
/// | parabolic_cylinder | z = x²/a² | [a] |
/// | intersecting_planes | x²/a² = y²/b² | [a, b] |
/// | parallel_planes | x² = a² | [a] |
/// | coincident_planes | x = 0 | [] |
/// | line | x²/a² + y²/b² = 0 | [a, b] |
/// | point, empty | (no surface) | [] |
///
/// Lengths are in the units of the frame it was computed in (for paraboloids a has units of
/// √length: see `axes_in_units`). For the ellipsoid, z is the axis of (near) rotational
/// symmetry: the semi-axis that differs most from the other two.
struct CanonicalQuadric {
  QuadricType type = QuadricType::empty;
  Mat3 rotation{};  ///< columns are the canonical x, y, z axes; a rotation (det +1)
  Vec3 center{};    ///< canonical origin (centre, apex or vertex; near the region when
                    ///< the type has a free direction)
  std::vector<double> axes;
  /// Which part of a two-part surface the region lies on: the sign of canonical z for
  /// hyperboloid2 (sheet) and elliptic_cone (nappe), of x for hyperbolic_cylinder (branch).
  double branch = 1;

  Vec3 to_canonical(const Vec3& p) const;
  Vec3 from_canonical(const Vec3& q) const;
  /// The canonical equation's left side minus right side at canonical point q.
  double canonical_value(const Vec3& q) const;
  /// The same surface as a general quadric in the original frame.
  Quadric to_quadric() const;
  /// `axes` for a frame scaled by 1/scale (e.g. normalised → input units with the
  /// normalisation scale): lengths divide by scale, paraboloid parameters by √scale, slopes
  /// stay.
  std::vector<double> axes_in_units(double scale) const;
};

/// Tolerances of classify_quadric.
///
/// A term of the quadric (an eigenvalue of A, a linear term along a null axis, the constant of
/// a central quadric) counts as zero when replacing it by its tangent at the region's centroid
/// moves the surface, over the region, by less than relative_tolerance · h, with h the region's
/// RMS radius. The fit's residual is deliberately not used: a region that one quadric fits
/// poorly (a whole snowman) has a large residual from misfit, not noise, and would lose real
/// terms. Noise of 1e-4 of the model size moves a term's estimate far less than 1e-3 · h.
struct ClassifyOptions {
  double relative_tolerance = 1e-3;
};

/// Classifies a fitted quadric and puts it in canonical form.
///
/// A = R D Rᵀ, e = Rᵀ b; each eigenvalue d_i is tested for significance by how far the surface
/// moves over the region if d_i y_i² is replaced by its tangent at the region's centroid
/// (≈ |d_i| σ_i² / g, with σ_i² the region's variance along axis i and g its RMS gradient norm);
/// likewise linear terms along null axes and the constant of rank-3 forms (ClassifyOptions). The
/// type then follows from the signs (Eberly's decision table, the thesis's tables corrected): see
/// docs/quadrics.md. \param q the fitted quadric (in the frame of `region`) \param region the
/// moments of the region it was fitted to (for the significance tests)
CanonicalQuadric classify_quadric(const Quadric& q, const Moments& region,
                                  const ClassifyOptions& options = {});

/// The canonical form of a fitted plane: origin at the region centroid, x and y along the
/// region's in-plane principal axes, z the normal.
CanonicalQuadric canonical_plane(const PlaneFit& plane);

}  // namespace qc
