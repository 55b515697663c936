// The flat-facet peer of the whole pipeline, for scripts/bench: load a mesh, approximate it by
// 20 planar proxies with CGAL's variational shape approximation, and LSCM-unfold every proxy's
// connected patches with CGAL's parameterisation. Prints one JSON object.
#include <chrono>
#include <cstdio>
#include <map>
#include <string>

#include "cgal_param.h"
#include "cgal_vsa.h"
#include "core/errors.h"
#include "cut/split_mesh.h"
#include "io/read_mesh.h"

namespace {

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

/// V − E + F and the number of boundary loops' edges of a patch: a disk has χ = 1 and a border.
bool is_disk(const qc::Mesh& m) {
  std::map<std::pair<int, int>, int> edges;
  for (const qc::Tri& t : m.F)
    for (int k = 0; k < 3; ++k) ++edges[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
  long long border = 0;
  for (const auto& [e, c] : edges) {
    if (c > 2) return false;
    border += c == 1;
  }
  const long long chi = static_cast<long long>(m.V.size()) - static_cast<long long>(edges.size()) +
                        static_cast<long long>(m.F.size());
  return chi == 1 && border > 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: qc_cgal_baseline MESH [PROXIES]\n");
    return 2;
  }
  const int proxies = argc > 2 ? std::atoi(argv[2]) : 20;
  try {
    const auto t0 = std::chrono::steady_clock::now();
    const qc::LoadedMesh lm = qc::read_mesh(argv[1]);
    const double load = since(t0);
    auto t1 = std::chrono::steady_clock::now();
    std::vector<int> proxy;
    const qc::bench::VsaTiming vsa = qc::bench::cgal_vsa_partition(lm.mesh, proxies, 20, proxy);
    const double vsa_s = since(t1);
    t1 = std::chrono::steady_clock::now();
    int patches = 0, disks = 0, unfolded = 0;
    double lscm_s = 0;
    for (int p = 0; p < vsa.proxies; ++p) {
      std::vector<qc::Tri> faces;
      for (std::size_t f = 0; f < lm.mesh.F.size(); ++f)
        if (proxy[f] == p) faces.push_back(lm.mesh.F[f]);
      int count = 0;
      const std::vector<int> comp = qc::triangle_components(faces, count);
      for (int c = 0; c < count; ++c) {
        qc::Mesh m;
        std::map<int, int> local;
        for (std::size_t f = 0; f < faces.size(); ++f) {
          if (comp[f] != c) continue;
          qc::Tri t;
          for (int k = 0; k < 3; ++k) {
            auto [it, fresh] = local.try_emplace(faces[f][k], static_cast<int>(m.V.size()));
            if (fresh) m.V.push_back(lm.mesh.V[faces[f][k]]);
            t[k] = it->second;
          }
          m.F.push_back(t);
        }
        ++patches;
        if (!is_disk(m)) continue;
        ++disks;
        const qc::bench::ParamRun r = qc::bench::cgal_lscm(m);
        lscm_s += r.seconds;
        unfolded += r.ok;
      }
    }
    const double patches_s = since(t1);
    std::printf("{\"faces\": %zu, \"load_s\": %.3f, \"vsa_s\": %.3f, \"proxies\": %d, \"patches\": %d, \"disks\": %d, "
                "\"lscm_ok\": %d, \"lscm_s\": %.3f, \"patches_s\": %.3f, \"total_s\": %.3f}\n",
                lm.mesh.F.size(), load, vsa_s, vsa.proxies, patches, disks, unfolded, lscm_s, patches_s, since(t0));
    return 0;
  } catch (const qc::Error& e) {
    std::fprintf(stderr, "qc_cgal_baseline: %s\n", e.what());
    return static_cast<int>(e.exit_code());
  }
}
