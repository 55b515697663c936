// Simplification of a 1M-face curved surface to the copy the kit is made from (50 000 faces),
// as make_kit does it for a large scan.
//   quadcraft_bench --benchmark_filter=Mesh
#include <benchmark/benchmark.h>

#include <cmath>

#include "mesh/simplify_mesh.h"
#include "mesh/torus_mesh.h"

namespace {

constexpr int kRings = 1000, kSegments = 500;  // 2 · 1000 · 500 = 1 000 000 triangles

/// A torus (tube radius 0.5) with bumps on its tube, kRings × kSegments quads split in two: a
/// surface whose collapses all cost something, so that their order is the heap's work.
qc::Mesh bumpy_torus() {
  return qc::torus_mesh(
      2, [](double u, double v) { return 0.5 + 0.04 * std::sin(9 * u) * std::sin(5 * v); }, kRings,
      kSegments);
}

void BM_Mesh_Simplify1MTo50k(benchmark::State& state) {
  const qc::Mesh mesh = bumpy_torus();
  qc::SimplifyOptions o;
  o.target_faces = 50000;
  o.max_error = 0.01;  // about 0.5 mm on paper with the torus 150 mm across
  int faces = 0;
  for (auto _ : state) {
    const qc::SimplifiedMesh s = qc::simplify_mesh(mesh, {}, o);
    faces = static_cast<int>(s.mesh.F.size());
    benchmark::DoNotOptimize(faces);
  }
  state.counters["faces"] = static_cast<double>(mesh.F.size());
  state.counters["copy_faces"] = faces;
}
BENCHMARK(BM_Mesh_Simplify1MTo50k)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
