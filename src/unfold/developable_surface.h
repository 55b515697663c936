#pragma once
/// \file developable_surface.h
/// The shape a piece of paper takes when its outline is glued where the model has it: a
/// developable surface through the piece's boundary, as near the model as the rounds find.
/// Its unfolding has no stretch at all; the shape error becomes a distance instead.

#include <limits>
#include <vector>

#include "core/types.h"
#include "mesh/mesh.h"

namespace qc {

/// Options of developable_surface.
struct DevelopableOptions {
  int max_iterations = 60;  ///< Levenberg–Marquardt rounds at most
  /// Stop when every interior vertex's angle defect is at most this, radians.
  double defect_tolerance = 1e-5;
  /// The first round's damping μ, relative to trace(JᵀJ) / trace(L); later rounds divide it
  /// by 3 after a step taken and multiply it by 4 after one refused.
  double damping = 1e-3;
  /// No round may close a triangle's corner below this share of the model's smallest one.
  double least_angle_share = 0.5;
  /// The rounds move each vertex along its normal (one unknown per vertex instead of three: a
  /// system 9 times smaller), the normals taken anew every round; where that stalls, free
  /// rounds (three unknowns per vertex) go on in a piece of at most max_free_vertices interior
  /// vertices: their factorisation's fill grows fast with the piece (docs/unfold.md has the
  /// figures). 0: never.
  int max_free_vertices = 1000;
  /// Where no free rounds follow, the rounds along the normals stop after this many rounds in a
  /// row whose least damped step gained under a tenth of ‖K‖² and was refused only for closing
  /// a corner below least_angle_share (the outline holds a cone point: the steps let through
  /// only creep towards it; report `cone`). 0: never.
  int cone_rounds = 2;
  /// Give up (stop, report `gave_up`) once a vertex has moved farther than this from the
  /// model, in the mesh's length unit: a piece its caller would refuse anyway.
  double max_displacement = std::numeric_limits<double>::infinity();
};

/// What one developable_surface run did.
struct DevelopableReport {
  int iterations = 0;
  double initial_defect = 0;  ///< the largest |angle defect| of an interior vertex before, radians
  double defect = 0;          ///< the same after
  /// The farthest any vertex moved, in the mesh's length unit: an upper bound of the result's
  /// distance from the surface the piece was cut from (whose vertices lie on it).
  double max_displacement = 0;
  bool gave_up = false;  ///< stopped by DevelopableOptions::max_displacement
  /// Stopped short of the tolerance where the rounds pressed on a cone point the outline holds
  /// (a piece too large for free rounds; docs/unfold.md): the piece needs a dart, not more rounds.
  bool cone = false;
};

/// Bends a piece into a developable surface through its outline.
///
/// A triangle mesh is developable (it unfolds onto the plane with every triangle kept) where
/// each interior vertex's angles add up to 2π: the angle defects K_v = 2π − Σ θ are its
/// discrete Gaussian curvature. With the boundary vertices held, the interior vertices move
/// until every K_v is 0: Gauss–Newton rounds on the constraints K(x) = 0, each the least-norm
/// step of their linearisation, dx = −Jᵀ (J Jᵀ)⁻¹ K (J the n × 3n Jacobian of the defects; J Jᵀ
/// has the pattern of the 2-ring and is factorised every round), halved until it lowers the
/// largest defect without closing a corner below least_angle_share of the smallest. Least-norm
/// steps from the model's surface end on the developable surface nearest to it that they
/// reach; an unfolding of it (bff) keeps every length, inside and on the outline.
///
/// \param mesh a topological disk (#V positions, #F counter-clockwise triangles, any length unit)
/// \return #V positions: the boundary's as in `mesh`, the interior's moved (unchanged when the
///         piece has no interior vertex)
/// \throws SolverError if the mesh is not a disk or the result is not finite
std::vector<Vec3> developable_surface(const Mesh& mesh, const DevelopableOptions& options = {},
                                      DevelopableReport* report = nullptr);

}  // namespace qc
