#pragma once
/// \file proxy.h
/// The proxy of a region: a quadric or a plane, chosen with the thesis's plane preference.

#include <vector>

#include "mesh/mesh.h"
#include "quadric/classify.h"
#include "quadric/fit.h"
#include "quadric/moments.h"
#include "quadric/select.h"

namespace qc {

/// Parameters of fit_proxy.
struct ProxyOptions {
  /// δ_plane (thesis §3.2.2, default 0.005 as in its chapter 4): the plane is taken whenever its
  /// RMS distance to the region is below δ_plane, in normalised units (bbox diagonal 1), even if
  /// the quadric fits better. The thesis leaves the unit open; we read it as a distance (RMS),
  /// so 0.005 means half a percent of the model size.
  double delta_plane = 0.005;
  /// ... but not when the region stands across the plane: the area-weighted mean cos² between
  /// the plane's normal and the faces' (normal_agreement) must be at least cos² of this angle,
  /// degrees. A band narrower than δ_plane (a washer's rim, a plate's edge) is that close to a
  /// plane through its middle while every face stands at right angles to it. 80: only such
  /// bands are refused (docs/segmentation.md, "Thin bands"); 90 turns the test off.
  double plane_normal_angle = 80.0;
  ClassifyOptions classify;
  ModelOptions model;  ///< which of the simpler types stands for the quadric (select_quadric_model)
};

/// A region's fitted surface.
struct Proxy {
  CanonicalQuadric surface;  ///< the chosen surface, in canonical form
  Quadric quadric;           ///< the same surface as a general quadric
  bool is_plane = false;     ///< the plane was chosen
  /// The fitting error of the chosen surface: the weighted mean squared first-order distance
  /// ∫ f² / ∫ |∇f|² over the region (units²), from the moments.
  double error = 0;
  double quadric_error =
      0;                   ///< that error for the classified quadric (infinite when there is none)
  double plane_error = 0;  ///< that error for the plane: its exact mean squared distance
  QuadricFit fit;          ///< the raw Taubin fit
  /// The curved surfaces considered (select_quadric_model), the chosen quadric among them at
  /// `chosen_candidate` (-1: none had a chart); the plane is in plane_error.
  std::vector<ModelCandidate> candidates;
  int chosen_candidate = -1;
  PlaneFit plane;  ///< the least-squares plane
};

/// Fits a quadric (Taubin, then the simplest type within tolerance of it: select_quadric_model)
/// and a plane to a region and
/// keeps the plane when its error is no larger than the quadric's or below δ_plane²
/// (thesis §3.2.2). Both errors are the first-order mean squared distance ∫f²/∫|∇f|², which the
/// moments give exactly and in constant time (for the plane it is the exact distance), so a fit
/// costs one pass over the faces' moments. The quadric is also rejected for the plane when the
/// fit is singular or its type is degenerate (a pair of planes, a line, a point, empty), which a
/// single paper piece cannot follow.
/// \param moments per-face moments of the mesh (face_moments)
/// \param faces the region's faces; \param weights empty (all 1) or one weight per face
/// \throw qc::SolverError if the faces have no area
Proxy fit_proxy(const std::vector<Moments>& moments, const std::vector<int>& faces,
                const std::vector<double>& weights, const ProxyOptions& options = {});

/// The same from the region's (weighted) moments directly.
/// \throw qc::SolverError if the moments have no area
Proxy fit_proxy(const Moments& region, const ProxyOptions& options = {});

/// One proxy for a whole mesh (`quadcraft fit`).
struct MeshFit {
  Proxy proxy;       ///< fit_proxy over every face
  double error = 0;  ///< region_error of the proxy's quadric over every face
};

/// Fits one proxy to every face of `mesh` (fit_proxy) and measures it (region_error).
/// \throw qc::SolverError if the mesh has no area
MeshFit fit_mesh(const Mesh& mesh, const ProxyOptions& options = {});

/// ∫ f² / ∫ |∇f|² of a quadric over a region, from the region's moments: the mean squared
/// first-order distance (exact for a plane). Infinite if ∇f vanishes on the region.
double first_order_error(const Quadric& q, const Moments& m);

}  // namespace qc
