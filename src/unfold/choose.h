#pragma once
/// \file choose.h
/// Every unfolding method on one piece, and the rule that picks one (`--unfold best`).

#include <string>
#include <utility>
#include <vector>

#include "core/types.h"
#include "mesh/mesh.h"
#include "unfold/abf.h"
#include "unfold/arap.h"
#include "unfold/bff.h"
#include "unfold/measure.h"
#include "unfold/method.h"

namespace qc {

/// Options of every method, and of the choice.
struct UnfoldOptions {
  AbfOptions abf;
  BffOptions bff;
  ArapOptions arap;
  /// Boundary errors (UnfoldQuality::boundary_error, relative) within this of the smallest
  /// count as equal, and the stretch decides between them.
  double boundary_tie = 1e-4;
};

/// One method's attempt on a piece.
struct UnfoldCandidate {
  UnfoldMethod method = UnfoldMethod::lscm;
  bool ok = false;        ///< the method returned a map (else `error` says why)
  std::string error;      ///< the SolverError message when !ok
  UnfoldQuality quality;  ///< measures of the map when ok
  double seconds = 0;     ///< wall time of the method (measuring not included)
};

/// The chosen flattening and what every method achieved.
struct UnfoldChoice {
  UnfoldMethod method = UnfoldMethod::lscm;  ///< the winner (never `best`)
  std::vector<Vec2> uv;                      ///< its #V 2D positions, the mesh's length unit
  UnfoldQuality quality;                     ///< its measures
  /// lscm, abf, bff, arap in that order; arap starts from the better of lscm and bff (from abf
  /// only if both failed).
  std::vector<UnfoldCandidate> candidates;
};

/// The choice rule, on measured candidates: among those that returned a map, keep the valid
/// ones (no flipped triangle, simple outline) if there are any; among those, keep the ones whose
/// boundary_error is within `boundary_tie` of the smallest, and of these the ones whose
/// max_boundary_error is within `boundary_tie` of their smallest (a glued edge is checked on
/// its own, so the worst edge counts, not only the mean); of these, the smallest mean_stretch
/// wins, the earlier candidate on a tie.
/// \return index into `candidates`, or -1 if none is ok
int pick_unfolding(const std::vector<UnfoldCandidate>& candidates, double boundary_tie);

/// Runs LSCM, ABF++ and BFF, measures each, runs ARAP from the better of LSCM and BFF by
/// `pick_unfolding` (from ABF++ if both failed), measures it, and returns the best of all four.
/// ABF++ runs beside LSCM, BFF and ARAP; the result does not depend on the thread count.
/// \param mesh a topological disk: #V positions, #F counter-clockwise triangles, any length unit
/// \throws SolverError if the mesh is not a disk or every method failed
/// \param known_bff a BFF map of this mesh made beforehand with options.bff, with its measures:
///        taken as the bff candidate instead of making it again (nullptr: made here)
UnfoldChoice choose_unfolding(
    const Mesh& mesh, const UnfoldOptions& options = {},
    const std::pair<std::vector<Vec2>, UnfoldQuality>* known_bff = nullptr);

/// One method by name; `best` is choose_unfolding, `arap` starts as in choose_unfolding (ABF++
/// is made only if LSCM and BFF both fail).
/// \return #V 2D positions in the mesh's length unit
std::vector<Vec2> unfold(const Mesh& mesh, UnfoldMethod method, const UnfoldOptions& options = {});

}  // namespace qc
