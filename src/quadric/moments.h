#pragma once
/// \file moments.h
/// Surface moments ∫ x^a y^b z^c dA of degree ≤ 4: everything a Taubin quadric fit and a plane
/// fit need, computed once per triangle and summed (with weights) per region.

#include <array>
#include <vector>

#include "mesh/mesh.h"

namespace qc {

/// The 35 moments μ_abc = ∫ x^a y^b z^c dA with a + b + c ≤ 4, of a triangle or a weighted set
/// of triangles, in the mesh's frame. Index with `moment_index(a, b, c)`.
struct Moments {
  std::array<double, 35> mu{};
  /// ∫ n nᵀ dA of the faces' unit normals (xx, xy, xz, yy, yz, zz): how the surface faces,
  /// which positions alone cannot tell (a thin upright band and a narrow flat ring have nearly
  /// the same position moments). All 0 when built without normals.
  std::array<double, 6> nn{};

  double area() const { return mu[0]; }
  double operator()(int a, int b, int c) const;
  /// this += w · other
  void add(const Moments& other, double w = 1.0);
};

/// How well a plane of unit normal `n` faces the way the region does: the area-weighted mean
/// of cos² between n and the faces' normals, nᵀ (∫ n nᵀ dA) n / A, in [0, 1] (1: every face
/// parallel to the plane). 1 when the moments hold no normals.
double normal_agreement(const Moments& m, const Vec3& n);

/// Position of μ_abc in Moments::mu (degree-major, then lexicographic), a + b + c ≤ 4.
int moment_index(int a, int b, int c);

/// Exact moments of one triangle: the Dunavant degree-4 six-point rule integrates polynomials of
/// degree ≤ 4 exactly (up to rounding).
Moments triangle_moments(const Vec3& p0, const Vec3& p1, const Vec3& p2);

/// Moments of every face of a mesh (#F entries), computed in parallel.
std::vector<Moments> face_moments(const Mesh& mesh);

/// Σ_f w_f · moments[f] over the listed faces; `weights` is empty (all 1) or one per listed face.
/// The sum is computed in a fixed order, so the result does not depend on thread scheduling.
Moments region_moments(const std::vector<Moments>& moments, const std::vector<int>& faces,
                       const std::vector<double>& weights = {});

/// Sums of face moments over lists of faces, for a loop that sums many large lists of the same
/// faces (the segmentation's refits and merges). The faces are grouped once into runs: patches
/// of up to kRun faces grown breadth first across edges, so each is compact on the surface. The
/// moments of every run are summed once, and a list that holds a whole run adds that run's sum
/// in one step: a large region holds most of its runs whole, and its sum reads about a kRun-th
/// of the moments (plus the faces of the runs its boundary cuts). The sums equal
/// region_moments' up to rounding (the terms are grouped by runs); they depend on the list and
/// its order only, not on thread scheduling. Keeps a reference to `moments`, which must
/// outlive it; sum() may be called from several threads at once.
class RunMoments {
 public:
  static constexpr int kRun = 32;
  /// \param moments one entry per face; \param across each face's neighbours across its three
  /// edges, −1 on a border (FaceAdjacency::across), one entry per face.
  RunMoments(const std::vector<Moments>& moments, const std::vector<std::array<int, 3>>& across);
  /// Σ moments[f] over `faces`. Precondition: no face listed twice.
  Moments sum(const std::vector<int>& faces) const;

 private:
  const std::vector<Moments>& moments_;
  std::vector<int> run_of_;    ///< per face: its run
  std::vector<int> run_size_;  ///< per run: how many faces it holds
  std::vector<Moments> runs_;  ///< per run: the sum of its faces' moments
};

/// The Taubin fitting matrices of a region (10×10, row-major, monomial order of qc::Quadric):
/// M = ∫ v vᵀ dA and N = ∫ (v_x v_xᵀ + v_y v_yᵀ + v_z v_zᵀ) dA, from its moments.
void taubin_matrices(const Moments& m, std::array<double, 100>& M, std::array<double, 100>& N);

}  // namespace qc
