// Load + repair + facts of a 1M-face mesh, against assimp reading the same file.
//   quadcraft_bench --benchmark_filter=Io
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <benchmark/benchmark.h>

#include <assimp/Importer.hpp>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/read_mesh.h"
#include "mesh/mesh_facts.h"
#include "mesh/torus_mesh.h"

namespace {

constexpr int kRings = 1000, kSegments = 500;  // 2 * 1000 * 500 = 1,000,000 triangles

/// A torus of kRings x kSegments quads, each split in two (tube radius 0.5).
qc::Mesh make_torus() {
  return qc::torus_mesh(
      2, [](double, double) { return 0.5; }, kRings, kSegments);
}

template <class T>
void put(std::string& s, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  s.append(b, sizeof(T));
}

const std::string& stl_path() {
  static const std::string path = [] {
    const std::string p = (std::filesystem::temp_directory_path() / "qc_bench_1m.stl").string();
    const qc::Mesh m = make_torus();
    std::string s(80, ' ');
    put<std::uint32_t>(s, static_cast<std::uint32_t>(m.F.size()));
    for (const qc::Tri& t : m.F) {
      for (int k = 0; k < 3; ++k) put<float>(s, 0.f);
      for (int v : t)
        for (int k = 0; k < 3; ++k) put<float>(s, static_cast<float>(m.V[v][k]));
      put<std::uint16_t>(s, 0);
    }
    std::ofstream(p, std::ios::binary) << s;
    return p;
  }();
  return path;
}

const std::string& ply_path() {
  static const std::string path = [] {
    const std::string p = (std::filesystem::temp_directory_path() / "qc_bench_1m.ply").string();
    const qc::Mesh m = make_torus();
    std::string s =
        "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(m.V.size()) +
        "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
        std::to_string(m.F.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const qc::Vec3& v : m.V)
      for (int k = 0; k < 3; ++k) put<float>(s, static_cast<float>(v[k]));
    for (const qc::Tri& t : m.F) {
      put<std::uint8_t>(s, 3);
      for (int v : t) put<std::int32_t>(s, v);
    }
    std::ofstream(p, std::ios::binary) << s;
    return p;
  }();
  return path;
}

void load_repair_facts(benchmark::State& state, const std::string& path) {
  for (auto _ : state) {
    qc::LoadedMesh m = qc::read_mesh(path);
    qc::MeshFacts f = qc::compute_mesh_facts(m.mesh);
    benchmark::DoNotOptimize(f.sigma);
    state.counters["faces"] = static_cast<double>(m.mesh.F.size());
  }
}

void assimp_read(benchmark::State& state, const std::string& path, unsigned flags) {
  for (auto _ : state) {
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path, flags);
    if (!scene) state.SkipWithError("assimp failed");
    benchmark::DoNotOptimize(scene);
  }
}

void BM_Io_Stl1M_QuadcraftLoadRepairFacts(benchmark::State& s) { load_repair_facts(s, stl_path()); }
void BM_Io_Stl1M_AssimpRead(benchmark::State& s) { assimp_read(s, stl_path(), 0); }
void BM_Io_Stl1M_AssimpReadJoinVertices(benchmark::State& s) {
  assimp_read(s, stl_path(), aiProcess_JoinIdenticalVertices);
}
void BM_Io_Ply1M_QuadcraftLoadRepairFacts(benchmark::State& s) { load_repair_facts(s, ply_path()); }
void BM_Io_Ply1M_AssimpRead(benchmark::State& s) { assimp_read(s, ply_path(), 0); }

BENCHMARK(BM_Io_Stl1M_QuadcraftLoadRepairFacts)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Io_Stl1M_AssimpRead)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Io_Stl1M_AssimpReadJoinVertices)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Io_Ply1M_QuadcraftLoadRepairFacts)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Io_Ply1M_AssimpRead)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
