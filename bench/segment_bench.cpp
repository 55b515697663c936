// Segmentation at 20 proxies on ~100k, ~400k and ~1.5M faces (the whole mesh, and coarse to
// fine above 200k), against CGAL's planar VSA on the same mesh with the same proxy and
// iteration counts.
//   quadcraft_bench --benchmark_filter=Segment
#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <string>

#include "cgal_vsa.h"
#include "io/read_mesh.h"
#include "mesh/mesh_facts.h"
#include "segment/segmentation.h"

namespace {

/// spot.obj split 1→4 `levels` times (midpoint subdivision: same shape, 4^levels as many faces).
const qc::Mesh& spot(int levels) {
  static std::map<int, qc::Mesh> cache;
  auto it = cache.find(levels);
  if (it != cache.end()) return it->second;
  qc::Mesh m = qc::read_mesh(std::string(QC_EXAMPLES_DIR) + "/spot.obj").mesh;
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto f = mid.find(key);
      if (f != mid.end()) return f->second;
      const int id = static_cast<int>(m.V.size());
      const qc::Vec3 p = qc::operator*(0.5, qc::operator+(m.V[a], m.V[b]));
      m.V.push_back(p);
      mid[key] = id;
      return id;
    };
    std::vector<qc::Tri> F;
    for (const qc::Tri& t : m.F) {
      const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      F.push_back({t[0], ab, ca});
      F.push_back({ab, t[1], bc});
      F.push_back({ca, bc, t[2]});
      F.push_back({ab, bc, ca});
    }
    m.F = std::move(F);
  }
  return cache[levels] = std::move(m);
}

/// 20 proxies at most 20 iterations per relaxation; `coarse_above` 0 segments the whole mesh,
/// the default goes coarse to fine above 200 000 faces.
void segment_spot(benchmark::State& state, int coarse_above) {
  const qc::Mesh& m = spot(static_cast<int>(state.range(0)));
  const qc::MeshFacts facts = qc::compute_mesh_facts(m);
  const auto moments = qc::face_moments(m);
  qc::SegmentOptions o;
  o.proxies = 20;
  o.iterations = 20;
  o.coarse_above = coarse_above;
  qc::Segmentation s;
  double seconds = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    s = qc::segment_quadrics(m, facts, moments, o);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    benchmark::DoNotOptimize(s.total_error);
  }
  state.counters["faces"] = static_cast<double>(m.F.size());
  state.counters["lloyd_iterations"] = s.iterations;
  // Everything (seeding by splits, relaxations, teleports) divided by the Lloyd iterations run.
  state.counters["ms_per_iteration"] = 1e3 * seconds / s.iterations;
  state.counters["regions"] = static_cast<double>(s.regions.size());
  // The Lloyd iterations alone (flood, refits, seeds; on the mesh itself), as CGAL's run(n)/n.
  state.counters["lloyd_iterations_on_mesh"] = s.lloyd_iterations;
  state.counters["lloyd_ms_per_iteration"] =
      s.lloyd_iterations > 0 ? 1e3 * s.lloyd_seconds / s.lloyd_iterations : 0.0;
  if (s.coarse_faces > 0) {
    // On the mesh itself: everything after the copy's segmentation (carrying, refits, banded
    // iterations) divided by the iterations run there.
    state.counters["coarse_faces"] = s.coarse_faces;
    state.counters["coarse_ms"] = 1e3 * s.coarse_seconds;
    state.counters["fine_iterations"] = s.fine_iterations;
    state.counters["fine_ms_per_iteration"] =
        s.fine_iterations > 0 ? 1e3 * s.fine_seconds / s.fine_iterations : 0.0;
  }
}

void BM_Segment_Quadcraft20(benchmark::State& state) { segment_spot(state, 0); }
void BM_Segment_Quadcraft20CoarseToFine(benchmark::State& state) {
  segment_spot(state, qc::SegmentOptions{}.coarse_above);
}

void BM_Segment_CgalVsaPlanar20(benchmark::State& state) {
  const qc::Mesh& m = spot(static_cast<int>(state.range(0)));
  const int iterations = 20;
  qc::bench::VsaTiming t;
  for (auto _ : state) t = qc::bench::time_cgal_vsa(m, 20, iterations);
  state.counters["faces"] = static_cast<double>(m.F.size());
  state.counters["seeding_ms"] = 1e3 * t.seeding_seconds;
  state.counters["ms_per_iteration"] = 1e3 * t.iterations_seconds / iterations;
}

BENCHMARK(BM_Segment_Quadcraft20)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Segment_Quadcraft20CoarseToFine)
    ->Arg(3)
    ->Arg(4)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(BM_Segment_CgalVsaPlanar20)
    ->Arg(2)
    ->Arg(3)
    ->Arg(4)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
