#pragma once
/// \file select.h
/// Model selection: the simplest surface type that fits a region about as well as the general
/// quadric does (docs/quadrics.md, "Model selection").

#include <string>
#include <vector>

#include "quadric/classify.h"
#include "quadric/fit.h"
#include "quadric/moments.h"

namespace qc {

/// Tolerances of select_quadric_model, relative so that they hold at any model size.
struct ModelOptions {
  /// A simpler type is taken when its RMS distance is at most (1 + slack) times the general
  /// fit's, or at most `tolerance` (below).
  double slack = 0.3;
  /// The absolute allowance, for regions the general fit matches almost exactly (an analytic or
  /// finely tessellated surface, where the relative slack allows nothing):
  /// min(extent_tolerance · h, size_tolerance), h the region's RMS radius and size_tolerance in
  /// normalised units (bounding-box diagonal 1). Facets are covered by the slack instead: a flat
  /// facet is as far from the general fit as from the true surface.
  double extent_tolerance = 2e-4;
  double size_tolerance = 1e-4;
  bool enabled = true;  ///< false: the general fit's type, as the thesis does
};

/// One surface considered for a region.
struct ModelCandidate {
  QuadricType type = QuadricType::empty;
  std::string
      family;      ///< "general", "sphere", "circular_cylinder", "elliptic_cylinder", "revolution"
  int rank = 0;    ///< simplicity: 1 sphere, 2 circular cylinder, 3 of revolution, 4 elliptic
                   ///< cylinder, 5 general (lower is simpler)
  double rms = 0;  ///< √(first-order mean squared distance), in the frame of the moments
  CanonicalQuadric surface;
};

/// What select_quadric_model found.
struct ModelChoice {
  bool valid = false;        ///< false: no candidate has a chart (use the plane)
  CanonicalQuadric surface;  ///< the chosen surface
  double error = 0;          ///< its first-order mean squared distance
  std::vector<ModelCandidate>
      candidates;   ///< every candidate with a chart, the chosen one included
  int chosen = -1;  ///< index into candidates
};

/// Fits the simpler families to a region — a sphere; circular and elliptic cylinders and
/// quadrics of revolution (cones, spheroids, hyperboloids and paraboloids) about an axis found by
/// search from the general fit's axes and the region's principal axes — classifies each
/// (classify_quadric), and keeps the simplest whose RMS distance is within ModelOptions of the
/// general fit's. A near-degenerate general quadric (an ellipsoid with one axis far longer than
/// the region, a hyperboloid of a huge waist) thereby snaps to its limit type. A general fit
/// without a chart (a pair of planes, a line, a point, empty) gives no choice (valid false): the
/// region spans a crease and no simpler curved surface should round it.
/// \param m the region's moments (area > 0); \param general its Taubin fit (fit_quadric)
ModelChoice select_quadric_model(const Moments& m, const QuadricFit& general,
                                 const ModelOptions& options = {},
                                 const ClassifyOptions& classify = {});

}  // namespace qc
