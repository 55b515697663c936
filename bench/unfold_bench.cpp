// Every unfolding method on an open ellipsoid patch of ~10k, ~40k and ~160k triangles, against
// CGAL's LSCM_parameterizer_3 and ARAP_parameterizer_3 on the same pieces.
//   quadcraft_bench --benchmark_filter=Unfold
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <numbers>

#include "cgal_param.h"
#include "unfold/abf.h"
#include "unfold/arap.h"
#include "unfold/bff.h"
#include "unfold/lscm.h"
#include "unfold/measure.h"

namespace {

constexpr double kPi = std::numbers::pi;

/// The ellipsoid with semi-axes (1, 0.7, 0.5), polar angle 0.2π–0.8π, azimuth 0–1.5π: a doubly
/// curved disk. `rows` × 3·rows quads, two triangles each (size 1: 41 rows, 10,086 triangles;
/// 2: 82 rows, 40,344; 3: 163 rows, 159,414).
const qc::Mesh& ellipsoid_patch(int size) {
  static std::map<int, qc::Mesh> cache;
  auto it = cache.find(size);
  if (it != cache.end()) return it->second;
  const int rows = size == 1 ? 41 : size == 2 ? 82 : 163, cols = 3 * rows;
  qc::Mesh m;
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i <= cols; ++i) {
      const double th = kPi * (0.2 + 0.6 * j / rows), ph = 1.5 * kPi * i / cols;
      m.V.push_back(
          {std::sin(th) * std::cos(ph), 0.7 * std::sin(th) * std::sin(ph), 0.5 * std::cos(th)});
    }
  auto id = [&](int i, int j) { return j * (cols + 1) + i; };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      m.F.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
      m.F.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
    }
  return cache[size] = std::move(m);
}

void report(benchmark::State& state, const qc::Mesh& m, std::vector<qc::Vec2> uv) {
  qc::UnfoldQuality q = qc::measure_unfolding(m, uv);
  if (2 * q.flipped > static_cast<int>(m.F.size())) {  // a mirror image: measure it unmirrored
    for (qc::Vec2& p : uv) p[0] = -p[0];
    q = qc::measure_unfolding(m, uv);
  }
  state.counters["faces"] = static_cast<double>(m.F.size());
  state.counters["D_mean"] = q.D_mean;
  state.counters["boundary_err"] = q.boundary_error;
  state.counters["mean_stretch"] = q.mean_stretch;
  state.counters["flipped"] = q.flipped;
  state.counters["overlap"] = q.overlap;
}

void BM_Unfold_Lscm(benchmark::State& state) {
  const qc::Mesh& m = ellipsoid_patch(static_cast<int>(state.range(0)));
  std::vector<qc::Vec2> uv;
  for (auto _ : state) uv = qc::lscm(m);
  report(state, m, uv);
}

void BM_Unfold_Abf(benchmark::State& state) {
  const qc::Mesh& m = ellipsoid_patch(static_cast<int>(state.range(0)));
  std::vector<qc::Vec2> uv;
  qc::AbfReport r;
  for (auto _ : state) uv = qc::abf_plus_plus(m, {}, &r);
  report(state, m, uv);
  state.counters["newton"] = r.iterations;
  state.counters["factorizations"] = r.factorizations;
}

void BM_Unfold_Bff(benchmark::State& state) {
  const qc::Mesh& m = ellipsoid_patch(static_cast<int>(state.range(0)));
  std::vector<qc::Vec2> uv;
  for (auto _ : state) uv = qc::bff(m);
  report(state, m, uv);
}

/// ARAP only, from our LSCM map (computed outside the timed loop).
void BM_Unfold_Arap(benchmark::State& state) {
  const qc::Mesh& m = ellipsoid_patch(static_cast<int>(state.range(0)));
  const std::vector<qc::Vec2> start = qc::lscm(m);
  std::vector<qc::Vec2> uv;
  qc::ArapReport r;
  for (auto _ : state) uv = qc::arap(m, start, {}, &r);
  report(state, m, uv);
  state.counters["rounds"] = r.iterations;
}

/// LSCM, then ARAP from it: what CGAL's ARAP_parameterizer_3 does (its first step is LSCM).
void BM_Unfold_LscmArap(benchmark::State& state) {
  const qc::Mesh& m = ellipsoid_patch(static_cast<int>(state.range(0)));
  std::vector<qc::Vec2> uv;
  qc::ArapReport r;
  for (auto _ : state) uv = qc::arap(m, qc::lscm(m), {}, &r);
  report(state, m, uv);
  state.counters["rounds"] = r.iterations;
}

void BM_Unfold_CgalLscm(benchmark::State& state) {
  const qc::Mesh& m = ellipsoid_patch(static_cast<int>(state.range(0)));
  qc::bench::ParamRun r;
  for (auto _ : state) {
    r = qc::bench::cgal_lscm(m);
    state.SetIterationTime(r.seconds);
  }
  if (!r.ok) state.SkipWithError(r.status.c_str());
  report(state, m, r.uv);
}

void BM_Unfold_CgalArap(benchmark::State& state) {
  const qc::Mesh& m = ellipsoid_patch(static_cast<int>(state.range(0)));
  qc::bench::ParamRun r;
  for (auto _ : state) {
    r = qc::bench::cgal_arap(m);
    state.SetIterationTime(r.seconds);
  }
  if (!r.ok) state.SkipWithError(r.status.c_str());
  report(state, m, r.uv);
}

#define QC_UNFOLD_SIZES ->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond)
BENCHMARK(BM_Unfold_Lscm) QC_UNFOLD_SIZES;
BENCHMARK(BM_Unfold_Bff) QC_UNFOLD_SIZES;
BENCHMARK(BM_Unfold_Abf) QC_UNFOLD_SIZES;
BENCHMARK(BM_Unfold_Arap) QC_UNFOLD_SIZES;
BENCHMARK(BM_Unfold_LscmArap) QC_UNFOLD_SIZES;
BENCHMARK(BM_Unfold_CgalLscm) QC_UNFOLD_SIZES->UseManualTime();
BENCHMARK(BM_Unfold_CgalArap) QC_UNFOLD_SIZES->UseManualTime()->Iterations(1);

}  // namespace
