#pragma once
// Analytic quadric patches for the quadric tests: a triangulated (u,v) grid of each type's
// textbook parametrization, moved by a random rigid motion, optionally with noise.

#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "quadric/classify.h"

namespace qc::test {

/// A small deterministic random generator (the same numbers on every platform).
class Rng {
 public:
  explicit Rng(unsigned long long seed)
      : state_(seed * 6364136223846793005ull + 1442695040888963407ull) {}
  /// Uniform in [0, 1).
  double uniform() {
    state_ = state_ * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state_ >> 11) * (1.0 / 9007199254740992.0);
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  unsigned long long state_;
};

/// A uniformly random rotation (from a random unit quaternion).
Mat3 random_rotation(Rng& rng);

/// One analytic test surface.
struct QuadricFixture {
  std::string name;
  QuadricType type;
  std::vector<double> axes;  ///< canonical parameters, in fixture units
  Mesh mesh;                 ///< the patch, moved by `rotation` and `translation`
  Mat3 rotation{};
  Vec3 translation{};
};

/// All fixtures: sphere, ellipsoid, both hyperboloids, cone, three cylinders, both paraboloids,
/// plane. Each is moved by a rigid motion drawn from `rng`; with `noise` > 0 every vertex is
/// displaced by a uniform random vector of at most noise × (bbox diagonal) in each coordinate.
std::vector<QuadricFixture> quadric_fixtures(Rng& rng, double noise);

}  // namespace qc::test
