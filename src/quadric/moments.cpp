#include "quadric/moments.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "core/errors.h"

namespace qc {
namespace {

struct MomentTable {
  int index[5][5][5];
  int exps[35][3];
  MomentTable() {
    int k = 0;
    for (int d = 0; d <= 4; ++d)
      for (int a = d; a >= 0; --a)
        for (int b = d - a; b >= 0; --b) {
          const int c = d - a - b;
          index[a][b][c] = k;
          exps[k][0] = a;
          exps[k][1] = b;
          exps[k][2] = c;
          ++k;
        }
  }
};

const MomentTable& table() {
  static const MomentTable t;
  return t;
}

// Exponents of the ten monomials of qc::Quadric: 1, x, y, z, x², xy, xz, y², yz, z².
constexpr int kMonomial[10][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {2, 0, 0},
                                  {1, 1, 0}, {1, 0, 1}, {0, 2, 0}, {0, 1, 1}, {0, 0, 2}};

}  // namespace

int moment_index(int a, int b, int c) { return table().index[a][b][c]; }

double Moments::operator()(int a, int b, int c) const { return mu[moment_index(a, b, c)]; }

void Moments::add(const Moments& other, double w) {
  for (int i = 0; i < 35; ++i) mu[i] += w * other.mu[i];
  for (int i = 0; i < 6; ++i) nn[i] += w * other.nn[i];
}

double normal_agreement(const Moments& m, const Vec3& n) {
  const auto& a = m.nn;
  const double trace = a[0] + a[3] + a[5];
  if (!(trace > 0) || !(m.area() > 0)) return 1.0;
  const double q = n[0] * n[0] * a[0] + n[1] * n[1] * a[3] + n[2] * n[2] * a[5] +
                   2 * (n[0] * n[1] * a[1] + n[0] * n[2] * a[2] + n[1] * n[2] * a[4]);
  return std::clamp(q / trace, 0.0, 1.0);
}

Moments triangle_moments(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  // Dunavant (1985) degree-4 rule: two orbits of three points, exact for degree ≤ 4.
  constexpr double w1 = 0.223381589678011466, a1 = 0.445948490915964886;
  constexpr double w2 = 0.109951743655321868, a2 = 0.091576213509770743;
  const double area = 0.5 * norm(cross(p1 - p0, p2 - p0));
  const double bary[6][3] = {{1 - 2 * a1, a1, a1}, {a1, 1 - 2 * a1, a1}, {a1, a1, 1 - 2 * a1},
                             {1 - 2 * a2, a2, a2}, {a2, 1 - 2 * a2, a2}, {a2, a2, 1 - 2 * a2}};
  const double weight[6] = {w1, w1, w1, w2, w2, w2};
  Moments m;
  for (int q = 0; q < 6; ++q) {
    const Vec3 p = bary[q][0] * p0 + bary[q][1] * p1 + bary[q][2] * p2;
    const double x = p[0], y = p[1], z = p[2];
    // The 35 monomials in moment_index order, degree by degree: the degree-d list is
    // x · (degree d−1 list), then y · (its x-free tail), then z^d.
    double v[35];
    v[0] = 1;
    v[1] = x, v[2] = y, v[3] = z;
    v[4] = x * x, v[5] = x * y, v[6] = x * z, v[7] = y * y, v[8] = y * z, v[9] = z * z;
    for (int i = 0; i < 6; ++i) v[10 + i] = x * v[4 + i];
    for (int i = 0; i < 3; ++i) v[16 + i] = y * v[7 + i];
    v[19] = z * v[9];
    for (int i = 0; i < 10; ++i) v[20 + i] = x * v[10 + i];
    for (int i = 0; i < 4; ++i) v[30 + i] = y * v[16 + i];
    v[34] = z * v[19];
    const double w = weight[q] * area;
    for (int k = 0; k < 35; ++k) m.mu[k] += w * v[k];
  }
  if (area > 0) {
    const Vec3 c = cross(p1 - p0, p2 - p0);
    const Vec3 n = (1.0 / norm(c)) * c;
    m.nn = {area * n[0] * n[0], area * n[0] * n[1], area * n[0] * n[2],
            area * n[1] * n[1], area * n[1] * n[2], area * n[2] * n[2]};
  }
  return m;
}

std::vector<Moments> face_moments(const Mesh& mesh) {
  std::vector<Moments> out(mesh.F.size());
  table();  // build the static table before the parallel loop
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.F.size(), 4096),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t f = r.begin(); f != r.end(); ++f) {
                        const Tri& t = mesh.F[f];
                        out[f] = triangle_moments(mesh.V[t[0]], mesh.V[t[1]], mesh.V[t[2]]);
                      }
                    });
  return out;
}

Moments region_moments(const std::vector<Moments>& moments, const std::vector<int>& faces,
                       const std::vector<double>& weights) {
  Moments sum;
  const bool weighted = !weights.empty();
  for (std::size_t i = 0; i < faces.size(); ++i)
    sum.add(moments[faces[i]], weighted ? weights[i] : 1.0);
  return sum;
}

RunMoments::RunMoments(const std::vector<Moments>& moments,
                       const std::vector<std::array<int, 3>>& across)
    : moments_(moments), run_of_(moments.size(), -1) {
  QC_CHECK(across.size() == moments.size(), "one adjacency entry per face");
  // Runs grown breadth first from the lowest face not yet in one, over faces not yet in one.
  std::vector<int> queue;
  for (std::size_t f0 = 0; f0 < moments.size(); ++f0) {
    if (run_of_[f0] >= 0) continue;
    const int run = static_cast<int>(run_size_.size());
    queue.assign(1, static_cast<int>(f0));
    run_of_[f0] = run;
    for (std::size_t q = 0; q < queue.size() && queue.size() < kRun; ++q)
      for (int g : across[static_cast<std::size_t>(queue[q])])
        if (g >= 0 && run_of_[static_cast<std::size_t>(g)] < 0 && queue.size() < kRun) {
          run_of_[static_cast<std::size_t>(g)] = run;
          queue.push_back(g);
        }
    run_size_.push_back(static_cast<int>(queue.size()));
  }
  runs_.resize(run_size_.size());
  for (std::size_t f = 0; f < moments.size(); ++f)
    runs_[static_cast<std::size_t>(run_of_[f])].add(moments_[f]);
}

Moments RunMoments::sum(const std::vector<int>& faces) const {
  Moments sum;
  if (faces.size() < 2 * static_cast<std::size_t>(kRun)) {
    for (int f : faces) sum.add(moments_[static_cast<std::size_t>(f)]);
    return sum;
  }
  // Per run, how many of the listed faces it holds (all 0 between calls); a whole run is added
  // at its first face and marked −1, its other faces skipped; then the counts are cleared.
  thread_local std::vector<int> count;
  if (count.size() < runs_.size()) count.resize(runs_.size(), 0);
  for (int f : faces) ++count[static_cast<std::size_t>(run_of_[static_cast<std::size_t>(f)])];
  for (int f : faces) {
    const auto run = static_cast<std::size_t>(run_of_[static_cast<std::size_t>(f)]);
    if (count[run] == run_size_[run]) {
      sum.add(runs_[run]);
      count[run] = -1;
    } else if (count[run] > 0) {
      sum.add(moments_[static_cast<std::size_t>(f)]);
    }
  }
  for (int f : faces) count[static_cast<std::size_t>(run_of_[static_cast<std::size_t>(f)])] = 0;
  return sum;
}

void taubin_matrices(const Moments& m, std::array<double, 100>& M, std::array<double, 100>& N) {
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      M[i * 10 + j] = m(kMonomial[i][0] + kMonomial[j][0], kMonomial[i][1] + kMonomial[j][1],
                        kMonomial[i][2] + kMonomial[j][2]);
  // ∂v/∂x_k as (coefficient, exponent) per monomial: d/dx_k of x^e is e · x^(e - 1_k).
  N.fill(0);
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 10; ++i) {
      const int ei = kMonomial[i][k];
      if (ei == 0) continue;
      for (int j = 0; j < 10; ++j) {
        const int ej = kMonomial[j][k];
        if (ej == 0) continue;
        int e[3];
        for (int d = 0; d < 3; ++d) e[d] = kMonomial[i][d] + kMonomial[j][d] - (d == k ? 2 : 0);
        N[i * 10 + j] += ei * ej * m(e[0], e[1], e[2]);
      }
    }
}

}  // namespace qc
