// The whole job through the library call, make_kit (segment → seams → cut → unfold → layout →
// colour), on the examples' pawn (CSG) and cow (organic; its OBJ has no colour), with the
// seconds of each stage as counters.
//   quadcraft_bench --benchmark_filter=Kit
#include <benchmark/benchmark.h>

#include <string>

#include "io/read_mesh.h"
#include "kit/make_kit.h"

namespace {

const char* const kMeshes[] = {"pawn.stl", "spot.obj"};

void BM_Kit_MakeKit(benchmark::State& state) {
  const std::string name = kMeshes[state.range(0)];
  const qc::LoadedMesh mesh = qc::read_mesh(std::string(QC_EXAMPLES_DIR) + "/" + name);
  const qc::KitOptions options;
  qc::Kit kit;
  for (auto _ : state) kit = qc::make_kit(mesh, options);
  state.SetLabel(name);
  state.counters["faces"] = static_cast<double>(mesh.mesh.F.size());
  state.counters["pieces"] = static_cast<double>(kit.flat.pieces.pieces.size());
  state.counters["pages"] = kit.layout.pages;
  state.counters["utilisation"] = kit.layout.utilisation;
  for (const char* stage : {"load_and_segment", "seams", "cut", "unfold", "layout"})
    if (kit.timings.contains(stage))
      state.counters[std::string(stage) + "_s"] = kit.timings[stage].get<double>();
}

}  // namespace

BENCHMARK(BM_Kit_MakeKit)->DenseRange(0, 1)->Unit(benchmark::kSecond)->Iterations(1);
