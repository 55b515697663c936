// Moment accumulation and region fitting.
//   quadcraft_bench --benchmark_filter=Quadric
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "io/read_mesh.h"
#include "quadric/moments.h"
#include "quadric/proxy.h"

namespace {

/// An ellipsoid grid with about 2 · rings · segments triangles, normalised like read_mesh.
qc::Mesh ellipsoid_mesh(int rings, int segments) {
  qc::Mesh m;
  const double pi = std::numbers::pi;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double v = -pi / 2 + pi * (i + 0.5) / (rings + 1), u = 2 * pi * j / segments;
      m.V.push_back(
          {3 * std::cos(v) * std::cos(u), 2 * std::cos(v) * std::sin(u), 1.2 * std::sin(v)});
    }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const int a = i * segments + j, b = i * segments + (j + 1) % segments;
      m.F.push_back({a, b, b + segments});
      m.F.push_back({a, b + segments, a + segments});
    }
  qc::normalize_mesh(m);
  return m;
}

void BM_Quadric_FaceMoments1M(benchmark::State& state) {
  const qc::Mesh m = ellipsoid_mesh(500, 1000);  // 1,000,000 triangles
  for (auto _ : state) {
    auto moments = qc::face_moments(m);
    benchmark::DoNotOptimize(moments.data());
  }
  state.counters["faces"] = static_cast<double>(m.F.size());
}

void BM_Quadric_RegionFit100k(benchmark::State& state) {
  const qc::Mesh m = ellipsoid_mesh(250, 200);  // 100,000 triangles
  const auto moments = qc::face_moments(m);
  std::vector<int> faces(m.F.size());
  for (std::size_t f = 0; f < faces.size(); ++f) faces[f] = static_cast<int>(f);
  for (auto _ : state) {
    qc::Proxy p = qc::fit_proxy(moments, faces, {});
    benchmark::DoNotOptimize(p.error);
  }
  state.counters["faces"] = static_cast<double>(faces.size());
}

void BM_Quadric_RegionMomentsAndSolveOnly100k(benchmark::State& state) {
  const qc::Mesh m = ellipsoid_mesh(250, 200);
  const auto moments = qc::face_moments(m);
  std::vector<int> faces(m.F.size());
  for (std::size_t f = 0; f < faces.size(); ++f) faces[f] = static_cast<int>(f);
  for (auto _ : state) {
    const qc::Moments r = qc::region_moments(moments, faces);
    qc::QuadricFit fit = qc::fit_quadric(r);
    benchmark::DoNotOptimize(fit.lambda);
  }
}

BENCHMARK(BM_Quadric_FaceMoments1M)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_Quadric_RegionFit100k)->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(BM_Quadric_RegionMomentsAndSolveOnly100k)->Unit(benchmark::kMillisecond)->Iterations(20);

}  // namespace
