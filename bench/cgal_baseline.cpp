// The flat-facet peer of the whole pipeline, for scripts/bench: load a mesh, approximate it by
// 20 planar proxies with CGAL's variational shape approximation, and LSCM-unfold every proxy's
// connected patches with CGAL's parameterisation (the timed baseline, `total_s`). Then, outside
// that time, the same patches with CGAL's ARAP, and both maps' stretch measured like ours (after
// the uniform scale that keeps each patch's area: CGAL's LSCM pins two vertices, so its scale is
// arbitrary). Prints one JSON object.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <map>
#include <string>

#include "cgal_param.h"
#include "cgal_vsa.h"
#include "core/errors.h"
#include "cut/split_mesh.h"
#include "io/read_mesh.h"
#include "unfold/measure.h"

namespace {

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

/// V − E + F and the number of boundary loops' edges of a patch: a disk has χ = 1 and a border.
bool is_disk(const qc::Mesh& m) {
  std::map<std::pair<int, int>, int> edges;
  for (const qc::Tri& t : m.F)
    for (int k = 0; k < 3; ++k)
      ++edges[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
  long long border = 0;
  for (const auto& [e, c] : edges) {
    if (c > 2) return false;
    border += c == 1;
  }
  const long long chi = static_cast<long long>(m.V.size()) - static_cast<long long>(edges.size()) +
                        static_cast<long long>(m.F.size());
  return chi == 1 && border > 0;
}

/// Stretch of a patch's map once scaled to keep its area; accumulated area-weighted.
struct StretchSum {
  double weighted = 0, area = 0, max = 0;
  int flipped = 0, failed = 0;
  void add(const qc::Mesh& m, std::vector<qc::Vec2> uv, bool ok) {
    using qc::operator-;
    if (!ok) {
      ++failed;
      return;
    }
    double a3 = 0, a2 = 0;
    for (const qc::Tri& t : m.F) {
      a3 += 0.5 * qc::norm(qc::cross(m.V[t[1]] - m.V[t[0]], m.V[t[2]] - m.V[t[0]]));
      const qc::Vec2 &p = uv[t[0]], &q = uv[t[1]], &r = uv[t[2]];
      a2 += 0.5 * ((q[0] - p[0]) * (r[1] - p[1]) - (r[0] - p[0]) * (q[1] - p[1]));
    }
    const double s = std::abs(a2) > 0 ? std::sqrt(a3 / std::abs(a2)) : 1.0;
    for (qc::Vec2& x : uv) x = {s * x[0], s * x[1]};
    try {
      const qc::UnfoldQuality q = qc::measure_unfolding(m, uv);
      weighted += q.mean_stretch * a3, area += a3, max = std::max(max, q.max_stretch),
                                                   flipped += q.flipped;
    } catch (const std::exception&) {
      ++failed;
    }
  }
  double mean() const { return area > 0 ? weighted / area : 0; }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: qc_cgal_baseline MESH [PROXIES [--no-arap]]\n");
    return 2;
  }
  const int proxies = argc > 2 ? std::atoi(argv[2]) : 20;
  // ARAP is outside the peer's total (a comparison of map quality only); on large meshes it
  // takes minutes (186 s at 832k faces), so it can be left out.
  const bool arap = !(argc > 3 && std::string(argv[3]) == "--no-arap");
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
    std::vector<qc::Mesh> disk_patches;
    std::vector<qc::bench::ParamRun> lscm_runs;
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
        qc::bench::ParamRun r = qc::bench::cgal_lscm(m);
        lscm_s += r.seconds;
        unfolded += r.ok;
        disk_patches.push_back(std::move(m));
        lscm_runs.push_back(std::move(r));
      }
    }
    const double patches_s = since(t1);
    const double total_s = since(t0);
    StretchSum lscm_stretch, arap_stretch;
    double arap_s = 0;
    int arap_ok = 0;
    for (std::size_t i = 0; i < disk_patches.size(); ++i) {
      lscm_stretch.add(disk_patches[i], lscm_runs[i].uv, lscm_runs[i].ok);
      if (!arap) continue;
      try {
        const qc::bench::ParamRun a = qc::bench::cgal_arap(disk_patches[i]);
        arap_s += a.seconds;
        arap_ok += a.ok;
        arap_stretch.add(disk_patches[i], a.uv, a.ok);
      } catch (const std::exception&) {
        ++arap_stretch.failed;  // CGAL's ARAP threw (a degenerate patch)
      }
    }
    std::printf(
        "{\"faces\": %zu, \"load_s\": %.3f, \"vsa_s\": %.3f, \"proxies\": %d, \"patches\": %d, "
        "\"disks\": %d, "
        "\"lscm_ok\": %d, \"lscm_s\": %.3f, \"patches_s\": %.3f, \"total_s\": %.3f, "
        "\"lscm_mean_stretch\": %.4g, \"lscm_max_stretch\": %.4g, \"lscm_flipped\": %d, "
        "\"arap_ok\": %d, \"arap_s\": %.3f, \"arap_mean_stretch\": %.4g, \"arap_max_stretch\": "
        "%.4g, "
        "\"arap_flipped\": %d, \"lscm_unmeasured\": %d, \"arap_unmeasured\": %d}\n",
        lm.mesh.F.size(), load, vsa_s, vsa.proxies, patches, disks, unfolded, lscm_s, patches_s,
        total_s, lscm_stretch.mean(), lscm_stretch.max, lscm_stretch.flipped, arap_ok, arap_s,
        arap_stretch.mean(), arap_stretch.max, arap_stretch.flipped, lscm_stretch.failed,
        arap_stretch.failed);
    return 0;
  } catch (const qc::Error& e) {
    std::fprintf(stderr, "qc_cgal_baseline: %s\n", e.what());
    return static_cast<int>(e.exit_code());
  }
}
