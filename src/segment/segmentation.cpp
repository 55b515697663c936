// The Lloyd loop, and the automatic choice of the number of proxies by adding, merging and
// teleporting them. See docs/segmentation.md for the reasoning behind each step.
#include "segment/segmentation.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <set>
#include <unordered_map>

#include "core/deadline.h"
#include "core/errors.h"
#include "core/union_find.h"
#include "mesh/cluster_vertices.h"
#include "quadric/distance.h"
#include "segment/flood_queue.h"
#include "segment/fuzzy.h"

namespace qc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The buffers of a flood, kept from one Lloyd iteration to the next and from one relaxation
/// to the next (Context::flood_scratch): at a million faces they are some 100 MB, which the
/// allocator would otherwise map afresh and the kernel fault in again page by page.
struct FloodScratch {
  static constexpr int kSlots = 4;
  std::vector<std::array<int, kSlots>> slot_region;
  std::vector<std::array<double, kSlots>> slot_error;
  std::vector<double> own_error;
  std::vector<double> queued;
  FloodQueue queue;
  std::vector<int> ring, band_queue;  ///< band_start's
};

/// Per-face marks of add_proxy, kept between its calls so that a call costs what its region
/// holds, not what the mesh holds: a mark counts when it equals the number the call (or search)
/// drew from `next`, so nothing is cleared.
struct AddProxyScratch {
  std::vector<long long> candidate, seen, sliver, in_patch, refused;
  std::vector<double> old_rms;  ///< valid where `candidate` holds the call's number
  long long next = 0;
  void cover(std::size_t faces) {
    if (old_rms.size() >= faces) return;
    for (auto* v : {&candidate, &seen, &sliver, &in_patch, &refused}) v->assign(faces, -1);
    old_rms.assign(faces, 0.0);
  }
};

struct Context {
  const Mesh& mesh;
  const MeshFacts& facts;
  const std::vector<Moments>& moments;
  const RunMoments runs;  ///< sums of `moments` over the regions' face lists
  const SegmentOptions& opt;
  std::vector<int> part;                   // #F part label (all 0 without pre-segmentation)
  std::vector<std::array<char, 3>> sharp;  // #F by 3: the edge is a crease
  /// The fits of the Lloyd loop: opt.proxy without model selection, which names the final
  /// regions' types (select_final_types) but would only slow the loop and move its regions.
  ProxyOptions loop_proxy;
  int iterations = 0;
  std::vector<double> history;
  std::vector<int> region_history;
  double lloyd_seconds = 0;  ///< inside relax's iterations (Segmentation::lloyd_seconds)
  int lloyd_iterations = 0;
  /// add_proxy's marks (it runs on one thread at a time; nothing else reads them).
  mutable AddProxyScratch add_scratch;
  FloodScratch flood_scratch;  ///< relax's
};

double face_error(const Context& c, const Quadric& q, int f) {
  const Tri& t = c.mesh.F[f];
  return triangle_error(q, c.mesh.V[t[0]], c.mesh.V[t[1]], c.mesh.V[t[2]]);
}

/// RMS distance of one face to q.
double face_rms(const Context& c, const Quadric& q, int f) {
  const double a = c.facts.face_area[f];
  return a > 0 ? std::sqrt(face_error(c, q, f) / a) : 0.0;
}

/// The state of a segmentation between iterations: labels and one region per proxy.
struct State {
  std::vector<int> label;
  std::vector<Region> regions;
  double total = kInf;  // mean squared distance over the mesh
};

/// Measures a region against its proxy: error, worst face, longest crease, seed.
void measure(const Context& c, Region& r) {
  double err = 0, area = 0, worst = 0, best = kInf;
  int seed = r.faces.empty() ? -1 : r.faces[0];
  r.face_error.resize(r.faces.size());
  // The distances in parallel (a large region would otherwise hold up the others' refits),
  // then summed in order: the same sums as one loop.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, r.faces.size(), 4096),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i != range.end(); ++i)
                        r.face_error[i] = face_error(c, r.proxy.quadric, r.faces[i]);
                    });
  for (std::size_t i = 0; i < r.faces.size(); ++i) {
    const int f = r.faces[i];
    const double e = r.face_error[i];
    const double a = c.facts.face_area[f];
    err += e;
    area += a;
    const double per_area = a > 0 ? e / a : 0.0;
    r.face_error[i] = per_area;
    worst = std::max(worst, std::sqrt(per_area));
    if (per_area < best) {
      best = per_area;
      seed = f;
    }
  }
  r.area = area;
  r.error = area > 0 ? err / area : 0.0;
  r.max_face_error = worst;
  // The longest chain of sharp edges inside the region (edges between two of its faces, chained
  // through shared vertices). Scattered sharp edges are noise; a long chain is a crease.
  // Chains as disjoint sets of the region's sharp-edge vertices (numbered as first met), each
  // root holding its chain's length.
  std::unordered_map<int, int> local;
  UnionFind chains;
  std::vector<double> chain_length;
  auto element = [&](int v) {
    const auto [it, added] = local.try_emplace(v, chains.size());
    if (added) chains.add(), chain_length.push_back(0);
    return it->second;
  };
  for (int f : r.faces)
    for (int k = 0; k < 3; ++k) {
      const int g = c.facts.adjacency.across[f][k];
      if (!c.sharp[f][k] || g < f || !std::binary_search(r.faces.begin(), r.faces.end(), g))
        continue;
      const int a = c.mesh.F[f][k], b = c.mesh.F[f][(k + 1) % 3];
      const double len = distance(c.mesh.V[a], c.mesh.V[b]);
      const int ea = element(a), eb = element(b);
      const int ra = chains.find(ea), rb = chains.find(eb);
      int root = ra;
      if (ra != rb) {
        root = chains.unite(ra, rb);
        const double joined = chain_length[ra] + chain_length[rb];
        chain_length[ra] = chain_length[rb] = 0;
        chain_length[root] = joined;
      }
      chain_length[root] += len;
    }
  double longest = 0;
  for (double len : chain_length) longest = std::max(longest, len);
  r.crease_length = area > 0 ? longest / std::sqrt(area) : 0.0;
  r.seed = seed;
}

/// Fits a region's proxy (with its fuzzy band when `with_fuzzy`), then measures it on the
/// region's own faces.
void fit_region(const Context& c, Region& r, bool with_fuzzy,
                const std::vector<int>* label = nullptr, int index = -1,
                const ProxyOptions* options = nullptr) {
  const ProxyOptions& po = options ? *options : c.loop_proxy;
  const Moments own = c.runs.sum(r.faces);
  r.proxy = fit_proxy(own, po);
  if (c.opt.kappa > 0 && with_fuzzy) {
    std::vector<int> band;
    std::vector<double> bw;
    if (label)
      fuzzy_band(
          c.mesh, c.facts, r.faces, [&](int f) { return (*label)[f] == index; }, c.sharp, c.opt,
          band, bw);
    else {
      std::vector<char> member(c.mesh.F.size(), 0);
      for (int f : r.faces) member[f] = 1;
      fuzzy_band(
          c.mesh, c.facts, r.faces, [&](int f) { return member[f] != 0; }, c.sharp, c.opt, band,
          bw);
    }
    if (!band.empty()) {
      Moments with_band = own;
      with_band.add(region_moments(c.moments, band, bw));
      const Proxy fuzzy = fit_proxy(with_band, po);
      // The band may make the proxy "fatter" (thesis §3.3), but not much worse on the region's
      // own faces: at most twice the plain fit's error, or a quarter of the target. Across a
      // mild crease (a 22° cone on a cylinder) the band would otherwise bend both proxies.
      const double plain_error = first_order_error(r.proxy.quadric, own);
      const double fuzzy_error = first_order_error(fuzzy.quadric, own);
      const double allowance = 0.25 * c.opt.max_error * c.opt.max_error;
      if (fuzzy_error <= std::max(2 * plain_error, allowance)) r.proxy = fuzzy;
    }
  }
  measure(c, r);
}

double total_error(const Context& c, const State& s) {
  double e = 0;
  for (const Region& r : s.regions) e += r.error * r.area;
  return c.facts.area > 0 ? e / c.facts.area : 0.0;
}

double rms_of(double mean_sq) { return std::sqrt(std::max(mean_sq, 0.0)); }

/// Floods from every region's seed through one global priority queue keyed by d(t, P) / A_t:
/// the mean squared distance of the face to the proxy (see docs/segmentation.md for why per
/// area). With `start` (one label per face, −1 for a free face, every seed labelled), the
/// flood begins from all those faces at once: a head start that leaves them as they are.
/// `scratch` holds the buffers between calls (any state; what it held does not matter).
/// `start` is moved from: it becomes the result.
std::vector<int> flood(const Context& c, const State& s, FloodScratch& scratch,
                       std::vector<int>* start = nullptr) {
  const int nf = static_cast<int>(c.mesh.F.size());
  const int k = static_cast<int>(s.regions.size());
  // The errors the flood will ask for, computed in parallel beforehand: each face against the
  // proxy of its previous region and of its neighbours' (a region moves by a few faces per
  // iteration, so these are nearly all). Others are computed on demand.
  constexpr int kSlots = FloodScratch::kSlots;
  auto& slot_region = scratch.slot_region;
  auto& slot_error = scratch.slot_error;
  slot_region.resize(static_cast<std::size_t>(nf));
  slot_error.resize(static_cast<std::size_t>(nf));
  // Each region already holds its faces' errors to its proxy (measure): reuse them.
  std::vector<double>& own_error = scratch.own_error;
  own_error.assign(static_cast<std::size_t>(nf), -1.0);
  tbb::parallel_for(0, k, [&](int i) {
    const Region& r = s.regions[i];
    if (r.face_error.size() != r.faces.size()) return;
    for (std::size_t q = 0; q < r.faces.size(); ++q)
      if (s.label[r.faces[q]] == i) own_error[r.faces[q]] = r.face_error[q];
  });
  tbb::parallel_for(tbb::blocked_range<int>(0, nf, 2048),
                    [&](const tbb::blocked_range<int>& range) {
                      for (int f = range.begin(); f != range.end(); ++f) {
                        auto& regions = slot_region[f];
                        regions.fill(-1);
                        if (start && (*start)[f] >= 0) continue;  // not asked
                        int n = 0;
                        if (own_error[f] >= 0 && s.label[f] >= 0 && s.label[f] < k) {
                          regions[0] = s.label[f];
                          slot_error[f][0] = own_error[f];
                          n = 1;
                        }
                        auto add = [&](int r) {
                          if (r < 0 || r >= k) return;
                          for (int q = 0; q < n; ++q)
                            if (regions[q] == r) return;
                          if (n < kSlots) {
                            regions[n] = r;
                            slot_error[f][n] = face_error(c, s.regions[r].proxy.quadric, f) /
                                               std::max(c.facts.face_area[f], 1e-300);
                            ++n;
                          }
                        };
                        add(s.label[f]);
                        for (int g : c.facts.adjacency.across[f])
                          if (g >= 0) add(s.label[g]);
                      }
                    });
  // An error computed here is kept in a free slot: a face is often asked again by the same
  // region from its next neighbour.
  auto error_of = [&](int f, int i) {
    int free = -1;
    for (int q = 0; q < kSlots; ++q) {
      if (slot_region[f][q] == i) return slot_error[f][q];
      if (free < 0 && slot_region[f][q] < 0) free = q;
    }
    const double e =
        face_error(c, s.regions[i].proxy.quadric, f) / std::max(c.facts.face_area[f], 1e-300);
    if (free >= 0) slot_region[f][free] = i, slot_error[f][free] = e;
    return e;
  };

  std::vector<int> label =
      start ? std::move(*start) : std::vector<int>(static_cast<std::size_t>(nf), -1);
  // A face is labelled by the first entry popped for it, so an entry that is not better than
  // one already queued for the same face can never win: it is not pushed.
  std::vector<double>& queued = scratch.queued;
  queued.assign(static_cast<std::size_t>(nf), kInf);
  FloodQueue& pq = scratch.queue;
  pq.clear();
  for (int i = 0; i < k; ++i) {
    const int seed = s.regions[i].seed;
    QC_CHECK(seed >= 0 && (start ? label[seed] == i : label[seed] < 0),
             "every region needs its own seed face");
    label[seed] = i;
  }
  auto push_neighbours = [&](int f, int i) {
    for (int g : c.facts.adjacency.across[f]) {
      if (g < 0 || label[g] >= 0 || c.part[g] != c.part[f]) continue;
      const double e = error_of(g, i);
      if (e >= queued[g]) continue;
      queued[g] = e;
      pq.push({e, g, i});
    }
  };
  if (start) {
    for (int f = 0; f < nf; ++f)
      if (label[f] >= 0) push_neighbours(f, label[f]);
  } else {
    for (int i = 0; i < k; ++i) push_neighbours(s.regions[i].seed, i);
  }
  while (!pq.empty()) {
    const FloodQueue::Item top = pq.pop();
    if (label[top.face] >= 0) continue;
    label[top.face] = top.region;
    push_neighbours(top.face, top.region);
  }
  for (int f = 0; f < nf; ++f) QC_CHECK(label[f] >= 0, "a face no proxy reached");
  return label;
}

/// Moves every region's seed to the face where its proxy beats the proxies of the neighbouring
/// regions by the widest margin (per-area error, own minus best neighbour). The plain "lowest
/// error face" is fragile with quadrics: two proxies that cross fit the faces along their
/// crossing equally well, and a seed there is walled in by the other region's flood.
void choose_seeds(const Context& c, State& s) {
  const std::size_t k = s.regions.size();
  std::vector<std::vector<int>> neighbours(k);
  for (std::size_t f = 0; f < s.label.size(); ++f)
    for (int g : c.facts.adjacency.across[f])
      if (g >= 0 && s.label[g] != s.label[f]) neighbours[s.label[f]].push_back(s.label[g]);
  tbb::parallel_for(std::size_t(0), k, [&](std::size_t i) {
    auto& nb = neighbours[i];
    std::sort(nb.begin(), nb.end());
    nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
    Region& r = s.regions[i];
    if (nb.empty() || r.faces.empty()) return;
    // Candidates: the faces the region's own proxy fits best (an eighth of them, at least 16);
    // among those, the one with the widest margin over the neighbours.
    std::vector<std::pair<double, int>> own;
    own.reserve(r.faces.size());
    for (std::size_t q = 0; q < r.faces.size(); ++q)
      if (c.facts.face_area[r.faces[q]] > 0) own.push_back({r.face_error[q], r.faces[q]});
    const std::size_t keep = std::min(own.size(), std::max<std::size_t>(16, own.size() / 8));
    const auto kept = own.begin() + static_cast<std::ptrdiff_t>(keep);
    // The keep best (the pairs are distinct: one set), in order: as partial_sort, in O(n).
    if (kept != own.end()) std::nth_element(own.begin(), kept, own.end());
    std::sort(own.begin(), kept);
    double best = kInf;
    for (std::size_t q = 0; q < keep; ++q) {
      const auto [e, f] = own[q];
      const double a = c.facts.face_area[f];
      // f wins only if every neighbour's error exceeds e − best: stop at the first that does
      // not (the same seed as the full minimum, with fewer distances).
      const double bar = e - best;
      double other = kInf;
      for (int j : nb) {
        other = std::min(other, face_error(c, s.regions[j].proxy.quadric, f) / a);
        if (!(other > bar)) break;
      }
      if (e - other < best) {
        best = e - other;
        r.seed = f;
      }
    }
  });
}

/// Rebuilds the regions' face lists from labels and refits them all in parallel.
void refit_all(const Context& c, State& s) {
  const std::size_t k = s.regions.size();
  std::vector<std::vector<int>> faces(k);
  for (std::size_t f = 0; f < s.label.size(); ++f) faces[s.label[f]].push_back(static_cast<int>(f));
  tbb::parallel_for(std::size_t(0), k, [&](std::size_t i) {
    Region& r = s.regions[i];
    r.faces = std::move(faces[i]);
    fit_region(c, r, true, &s.label, static_cast<int>(i));
  });
  s.total = total_error(c, s);
  choose_seeds(c, s);
}

void report(Context& c, const State& s, const char* phase) {
  c.history.push_back(s.total);
  c.region_history.push_back(static_cast<int>(s.regions.size()));
  if (c.opt.progress) {
    SegmentProgress p;
    p.phase = phase;
    p.iteration = c.iterations;
    p.regions = static_cast<int>(s.regions.size());
    p.rms = rms_of(s.total);
    c.opt.progress(p);
  }
}

/// The head start of a flood restricted to the bands along the region boundaries: faces more
/// than `band` rings (steps across edges) from a face of another region keep their label when
/// they are connected to their region's seed through such faces; the rest (−1) is flooded.
std::vector<int> band_start(const Context& c, const State& s, int band, FloodScratch& scratch) {
  const int nf = static_cast<int>(c.mesh.F.size());
  std::vector<int>& ring = scratch.ring;
  ring.assign(static_cast<std::size_t>(nf), -1);
  tbb::parallel_for(tbb::blocked_range<int>(0, nf, 4096), [&](const tbb::blocked_range<int>& r) {
    for (int f = r.begin(); f != r.end(); ++f)
      for (int g : c.facts.adjacency.across[f])
        if (g >= 0 && s.label[g] != s.label[f]) {
          ring[f] = 0;
          break;
        }
  });
  std::vector<int>& queue = scratch.band_queue;
  queue.clear();
  for (int f = 0; f < nf; ++f)
    if (ring[f] == 0) queue.push_back(f);
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const int f = queue[q];
    if (ring[f] >= band) continue;
    for (int g : c.facts.adjacency.across[f])
      if (g >= 0 && ring[g] < 0) {
        ring[g] = ring[f] + 1;
        queue.push_back(g);
      }
  }
  std::vector<int> start(static_cast<std::size_t>(nf), -1);
  queue.clear();
  for (int i = 0; i < static_cast<int>(s.regions.size()); ++i) {
    start[s.regions[i].seed] = i;
    queue.push_back(s.regions[i].seed);
  }
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const int f = queue[q];
    for (int g : c.facts.adjacency.across[f])
      if (g >= 0 && start[g] < 0 && ring[g] < 0 && s.label[g] == start[f]) {
        start[g] = start[f];
        queue.push_back(g);
      }
  }
  return start;
}

/// Lloyd iterations until the partition repeats, the error stops dropping, or `max_iter`.
/// Keeps the best state seen after a refit (the state passed in may be inconsistent: a proxy
/// just added shares faces with the region it came from). With `band` > 0 every flood is
/// restricted to the bands along the region boundaries (band_start).
void relax(Context& c, State& s, int max_iter, const char* phase = "relax", int band = 0) {
  State best;
  double previous = kInf;
  FloodScratch& scratch = c.flood_scratch;
  for (int it = 0; it < max_iter; ++it) {
    check_deadline("segment");
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<int> label;
    if (band > 0) {
      std::vector<int> start = band_start(c, s, band, scratch);
      label = flood(c, s, scratch, &start);
    } else {
      label = flood(c, s, scratch);
    }
    const bool changed = label != s.label;
    s.label = std::move(label);
    refit_all(c, s);
    ++c.iterations;
    ++c.lloyd_iterations;
    c.lloyd_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    report(c, s, phase);
    if (s.total < best.total) best = s;
    if (!changed) break;
    if (previous - s.total < 1e-4 * previous) break;
    previous = s.total;
  }
  if (best.total < s.total) s = std::move(best);
}

bool acceptable(const Context& c, const Region& r) {
  return rms_of(r.error) <= c.opt.max_error &&
         r.max_face_error <= c.opt.max_face_error_factor * c.opt.max_error &&
         r.crease_length <= c.opt.max_crease_length;
}

/// Connected pieces of the mesh within one part: each needs a proxy of its own.
State initial_state(const Context& c) {
  const int nf = static_cast<int>(c.mesh.F.size());
  State s;
  s.label.assign(static_cast<std::size_t>(nf), -1);
  std::vector<int> queue;
  for (int f0 = 0; f0 < nf; ++f0) {
    if (s.label[f0] >= 0) continue;
    const int id = static_cast<int>(s.regions.size());
    s.regions.emplace_back();
    Region& r = s.regions.back();
    r.part = c.part[f0];
    queue.assign(1, f0);
    s.label[f0] = id;
    for (std::size_t q = 0; q < queue.size(); ++q)
      for (int g : c.facts.adjacency.across[queue[q]])
        if (g >= 0 && s.label[g] < 0 && c.part[g] == r.part) {
          s.label[g] = id;
          queue.push_back(g);
        }
    std::sort(queue.begin(), queue.end());
    r.faces = queue;
  }
  tbb::parallel_for(std::size_t(0), s.regions.size(),
                    [&](std::size_t i) { fit_region(c, s.regions[i], false); });
  s.total = total_error(c, s);
  return s;
}

/// Makes `patch` (faces of region ri, not its seed) a new region with its own proxy, seeded
/// where the new proxy gains most over the old one, and hands the patch over.
bool split_off(const Context& c, State& s, int ri, std::vector<int> patch) {
  std::sort(patch.begin(), patch.end());
  Region nr;
  nr.part = s.regions[ri].part;
  nr.faces = std::move(patch);
  nr.proxy = fit_proxy(c.runs.sum(nr.faces), c.loop_proxy);
  measure(c, nr);
  const Region& r = s.regions[ri];
  double best = kInf;
  for (int f : nr.faces) {
    const double a = c.facts.face_area[f];
    if (!(a > 0)) continue;
    const double margin =
        (face_error(c, nr.proxy.quadric, f) - face_error(c, r.proxy.quadric, f)) / a;
    if (margin < best) best = margin, nr.seed = f;
  }
  const int new_index = static_cast<int>(s.regions.size());
  for (int f : nr.faces) s.label[f] = new_index;
  Region& old = s.regions[ri];
  std::vector<int> rest;
  std::set_difference(old.faces.begin(), old.faces.end(), nr.faces.begin(), nr.faces.end(),
                      std::back_inserter(rest));
  old.faces = std::move(rest);
  s.regions.push_back(std::move(nr));
  return true;
}

/// Splits off a new proxy from region r, on the surface under its worst-fitted face. When a
/// crease separates that face from the old seed, the new region is the smooth piece around it
/// (faces reached without crossing a sharp edge). Otherwise a small patch around that face (through
/// faces the old proxy fits badly) is fitted and grown over the neighbouring faces the patch's own
/// fit explains within max_error, never across a sharp edge, refitting as it grows, so that the
/// patch settles on one surface. The new seed is the face where the new proxy gains most over the
/// old one.
bool add_proxy(const Context& c, State& s, int ri) {
  const Region& r = s.regions[ri];
  if (r.faces.size() < 2) return false;
  AddProxyScratch& m = c.add_scratch;
  m.cover(c.mesh.F.size());
  // The candidates (the region's faces but its seed) and their RMS distances to the old proxy.
  const long long call = m.next++;
  auto candidate = [&](int f) { return m.candidate[f] == call; };
  int worst = -1;
  double worst_rms = -1;
  for (int f : r.faces) {
    if (f == r.seed) continue;  // the old region keeps its seed
    const double e = face_rms(c, r.proxy.quadric, f);
    m.candidate[f] = call;
    m.old_rms[f] = e;
    if (e > worst_rms) worst_rms = e, worst = f;
  }
  if (worst < 0) return false;

  // The smooth piece round a face: the region's faces reached from it without crossing a sharp
  // edge (the seed among them or not), and its area.
  bool has_seed = false;
  double piece_area = 0;
  auto smooth_piece = [&](int from) {
    const long long search = m.next++;
    std::vector<int> smooth{from};
    m.seen[from] = search;
    has_seed = false;
    piece_area = c.facts.face_area[from];
    for (std::size_t q = 0; q < smooth.size(); ++q)
      for (int k = 0; k < 3; ++k) {
        const int g = c.facts.adjacency.across[smooth[q]][k];
        if (g < 0 || m.seen[g] == search || c.sharp[smooth[q]][k]) continue;
        if (g == r.seed) has_seed = true;
        if (!candidate(g)) continue;
        m.seen[g] = search;
        smooth.push_back(g);
        piece_area += c.facts.face_area[g];
      }
    return smooth;
  };
  auto cut_off = [&](const std::vector<int>& smooth) {
    return !has_seed && smooth.size() + 1 < r.faces.size();
  };
  // If a crease separates the worst face from the old seed, the surface under the worst face is
  // its smooth piece: take it whole. Unless that piece is a sliver (under a hundredth of the
  // region's mean face area: a CAD export's welded chamfer strip), which as a region of its own
  // changes nothing, and the loop would stall splitting off one after another: then the worst
  // face of those whose smooth piece is not one.
  const double sliver_area = 0.01 * r.area / static_cast<double>(r.faces.size());
  std::vector<int> smooth = smooth_piece(worst);
  if (cut_off(smooth) && piece_area < sliver_area) {
    std::vector<std::pair<double, int>> order;
    for (int f : r.faces)
      if (candidate(f)) order.push_back({-m.old_rms[f], f});
    std::sort(order.begin(), order.end());
    for (int f : smooth) m.sliver[f] = call;
    worst = -1;
    for (const auto& [minus_e, f] : order) {
      if (m.sliver[f] == call) continue;
      smooth = smooth_piece(f);
      if (cut_off(smooth) && piece_area < sliver_area) {
        for (int g : smooth) m.sliver[g] = call;
        continue;
      }
      worst = f, worst_rms = -minus_e;
      break;
    }
    if (worst < 0) return false;
  }
  if (cut_off(smooth)) return split_off(c, s, ri, std::move(smooth));

  // Initial patch: up to 12 faces around the worst one, preferring badly fitted faces.
  const std::size_t initial = 12;
  std::vector<int> patch{worst};
  auto in_patch = [&](int f) { return m.in_patch[f] == call; };
  m.in_patch[worst] = call;
  for (int pass = 0; pass < 2 && patch.size() < initial; ++pass)
    for (std::size_t q = 0; q < patch.size() && patch.size() < initial; ++q)
      for (int k = 0; k < 3; ++k) {
        const int g = c.facts.adjacency.across[patch[q]][k];
        if (g < 0 || in_patch(g) || !candidate(g) || c.sharp[patch[q]][k]) continue;
        if (pass == 0 && m.old_rms[g] < 0.5 * worst_rms) continue;
        if (patch.size() >= initial) break;
        m.in_patch[g] = call;
        patch.push_back(g);
      }

  // Grow over faces the patch's own fit explains, refitting whenever the patch has doubled. A
  // face the current fit does not explain is not asked again until the next refit.
  ProxyOptions loose = c.loop_proxy;
  loose.delta_plane =
      0;  // a small patch of a curved surface is flat within δ_plane: do not stop there
  Proxy fit = fit_proxy(c.moments, patch, {}, loose);
  std::size_t fitted_size = patch.size();
  long long fit_number = m.next++;
  for (int round = 0; round < 64; ++round) {
    bool grew = false;
    for (std::size_t q = 0; q < patch.size(); ++q)
      for (int k = 0; k < 3; ++k) {
        const int g = c.facts.adjacency.across[patch[q]][k];
        if (g < 0 || in_patch(g) || !candidate(g) || c.sharp[patch[q]][k]) continue;
        if (m.refused[g] == fit_number) continue;
        if (face_rms(c, fit.quadric, g) > c.opt.max_error) {
          m.refused[g] = fit_number;
          continue;
        }
        m.in_patch[g] = call;
        patch.push_back(g);
        grew = true;
      }
    if (!grew) break;
    if (patch.size() >= 2 * fitted_size || patch.size() == r.faces.size()) {
      fit = fit_proxy(c.moments, patch, {}, loose);
      fitted_size = patch.size();
      fit_number = m.next++;
    }
  }
  if (patch.size() >= r.faces.size()) return false;
  return split_off(c, s, ri, std::move(patch));
}

/// The region made of a and b, fitted without fuzzy band; measured unless `measured` is false.
Region merged_region(const Context& c, const Region& a, const Region& b, bool measured = true) {
  Region m;
  m.part = a.part;
  m.faces.reserve(a.faces.size() + b.faces.size());
  std::merge(a.faces.begin(), a.faces.end(), b.faces.begin(), b.faces.end(),
             std::back_inserter(m.faces));
  m.proxy = fit_proxy(c.runs.sum(m.faces), c.loop_proxy);
  if (measured) measure(c, m);
  return m;
}

/// Whether region r, fitted but not yet measured, surely fails `acceptable`, judged from every
/// `stride`-th of its faces: one of them is farther from the proxy than the face bound, or
/// their squared distances alone, spread over the whole region's area, exceed the RMS bound.
/// Distances are never negative, so whatever this refuses measure() and acceptable() refuse
/// too (the RMS test with a margin of 1e-9 for the other order of summing); it costs a
/// stride-th of a measure. A merge of two surfaces that do not belong together is refused so.
bool surely_unacceptable(const Context& c, const Region& r, std::size_t stride = 16) {
  double area = 0;
  for (int f : r.faces) area += c.facts.face_area[f];
  const double face_bound = c.opt.max_face_error_factor * c.opt.max_error;
  const double sum_bound = c.opt.max_error * (1 + 1e-9);
  double err = 0;
  for (std::size_t i = 0; i < r.faces.size(); i += stride) {
    const int f = r.faces[i];
    const double e = face_error(c, r.proxy.quadric, f);
    const double a = c.facts.face_area[f];
    if (std::sqrt(a > 0 ? e / a : 0.0) > face_bound) return true;
    err += e;
  }
  return area > 0 && rms_of(err / area) > sum_bound;
}

/// Pairs of adjacent regions (in the same part), as (smaller index, larger index).
std::vector<std::pair<int, int>> adjacent_pairs(const Context& c, const State& s) {
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t f = 0; f < s.label.size(); ++f)
    for (int g : c.facts.adjacency.across[f]) {
      if (g < 0) continue;
      const int a = s.label[f], b = s.label[g];
      if (a < b && c.part[f] == c.part[g]) pairs.push_back({a, b});
    }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

/// Region r's boundary: its whole length (edges to another region or on the mesh border) and,
/// per neighbour in the same part, the length shared with it and how much of that is not a crease.
struct RegionBoundary {
  double length = 0;
  std::map<int, std::array<double, 2>> shared;  // neighbour: {length, smooth length}
};

RegionBoundary region_boundary(const Context& c, const State& s, int r) {
  RegionBoundary out;
  for (int f : s.regions[r].faces)
    for (int k = 0; k < 3; ++k) {
      const int g = c.facts.adjacency.across[f][k];
      if (g >= 0 && s.label[g] == r) continue;
      const double len = distance(c.mesh.V[c.mesh.F[f][k]], c.mesh.V[c.mesh.F[f][(k + 1) % 3]]);
      out.length += len;
      if (g < 0 || c.part[f] != c.part[g]) continue;
      auto& e = out.shared[s.label[g]];
      e[0] += len;
      if (!c.sharp[f][k]) e[1] += len;
    }
  return out;
}

/// Replaces regions a and b by m (relabelling faces).
void apply_merge(State& s, int a, int b, Region m) {
  if (a > b) std::swap(a, b);
  s.regions[a] = std::move(m);
  s.regions.erase(s.regions.begin() + b);
  for (int& l : s.label) {
    if (l == b)
      l = a;
    else if (l > b)
      --l;
  }
}

/// Greedily merges the adjacent pair whose merged region is acceptable and adds the least
/// error (the first such pair in adjacent_pairs' order on a tie), until no pair qualifies.
/// The pairs not seen before are fitted and measured in parallel. Returns whether anything was
/// merged.
bool merge_pass(Context& c, State& s) {
  bool any = false;
  // What a merge would give, by the pair's seeds and face counts (a region is identified by its
  // seed and size): acceptable, and the error it adds.
  using Key = std::tuple<int, std::size_t, int, std::size_t>;
  std::map<Key, std::pair<bool, double>> cache;
  for (;;) {
    const auto pairs = adjacent_pairs(c, s);
    std::vector<Key> keys;
    std::vector<std::size_t> fresh;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const Region &ra = s.regions[pairs[i].first], &rb = s.regions[pairs[i].second];
      keys.emplace_back(ra.seed, ra.faces.size(), rb.seed, rb.faces.size());
      if (!cache.count(keys.back())) fresh.push_back(i);
    }
    std::vector<std::pair<bool, double>> found(fresh.size());
    tbb::parallel_for(std::size_t(0), fresh.size(), [&](std::size_t q) {
      const Region &ra = s.regions[pairs[fresh[q]].first], &rb = s.regions[pairs[fresh[q]].second];
      Region m = merged_region(c, ra, rb, false);
      if (surely_unacceptable(c, m)) {
        found[q] = {false, 0.0};  // its cost is never looked at
        return;
      }
      measure(c, m);
      found[q] = {acceptable(c, m), m.error * m.area - ra.error * ra.area - rb.error * rb.area};
    });
    for (std::size_t q = 0; q < fresh.size(); ++q) cache[keys[fresh[q]]] = found[q];
    int best = -1;
    double best_cost = kInf;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const auto& [ok, cost] = cache.at(keys[i]);
      if (ok && cost < best_cost) best_cost = cost, best = static_cast<int>(i);
    }
    if (best < 0) break;
    const auto [a, b] = pairs[best];
    apply_merge(s, a, b, merged_region(c, s.regions[a], s.regions[b]));
    s.total = total_error(c, s);
    any = true;
  }
  return any;
}

/// Merges every region smaller than min_region_area into the neighbour (same part) whose merged
/// region adds the least error, smallest region first, whether or not the merge is acceptable —
/// across a boundary that is mostly not a crease, unless the region is a strip narrower than a
/// fifth of √min_region_area (2·area/boundary length; 2 mm of paper at the CLI's 1 cm², the
/// layout's gap for scissors), which no one can cut out. A region with no such neighbour stays: a
/// small component of its own, or a small surface of its own bounded by creases (a rod's end disc:
/// merged, it would bend its neighbour's surface; its piece joins a neighbour's on paper,
/// docs/unfold.md).
void merge_small_regions(Context& c, State& s) {
  if (!(c.opt.min_region_area > 0)) return;
  std::set<int> alone;  // regions with no neighbour to merge into
  for (;;) {
    int small = -1;
    for (int r = 0; r < static_cast<int>(s.regions.size()); ++r)
      if (s.regions[r].area < c.opt.min_region_area && !alone.count(s.regions[r].seed) &&
          (small < 0 || s.regions[r].area < s.regions[small].area))
        small = r;
    if (small < 0 || s.regions.size() < 2) return;
    int best = -1;
    double best_cost = kInf;
    Region best_region;
    const RegionBoundary boundary = region_boundary(c, s, small);
    const double width = 2 * s.regions[small].area / std::max(boundary.length, 1e-300);
    const bool strip = width < 0.2 * std::sqrt(c.opt.min_region_area);
    for (const auto& [other, shared] : boundary.shared) {
      if (!strip && shared[1] < 0.5 * shared[0]) continue;  // mostly a crease
      Region m = merged_region(c, s.regions[small], s.regions[other]);
      const double cost = m.error * m.area - s.regions[small].error * s.regions[small].area -
                          s.regions[other].error * s.regions[other].area;
      if (cost < best_cost) best_cost = cost, best = other, best_region = std::move(m);
    }
    if (best < 0) {
      alone.insert(s.regions[small].seed);
      continue;
    }
    apply_merge(s, small, best, std::move(best_region));
    s.total = total_error(c, s);
  }
}

/// Every final region fitted again with the options' model selection (select_quadric_model);
/// where a simpler type than the general fit's stands for it, that surface replaces the proxy.
/// Other regions keep their proxy as the loop left it; the regions stay as they are.
void select_final_types(const Context& c, State& s) {
  if (!c.opt.proxy.model.enabled) return;
  tbb::parallel_for(std::size_t(0), s.regions.size(), [&](std::size_t i) {
    Region r = s.regions[i];
    fit_region(c, r, true, &s.label, static_cast<int>(i), &c.opt.proxy);
    const Proxy& p = r.proxy;
    if (!p.is_plane && p.chosen_candidate >= 0 &&
        p.candidates[p.chosen_candidate].family != "general" &&
        p.surface.type != s.regions[i].proxy.surface.type)
      s.regions[i] = std::move(r);
  });
  s.total = total_error(c, s);
}

/// The unacceptable regions of a state, worst first (by the error they carry).
std::vector<int> unacceptable_worst_first(const Context& c, const State& s) {
  std::vector<int> bad;
  for (int i = 0; i < static_cast<int>(s.regions.size()); ++i)
    if (!acceptable(c, s.regions[i])) bad.push_back(i);
  std::sort(bad.begin(), bad.end(), [&](int a, int b) {
    return s.regions[a].error * s.regions[a].area > s.regions[b].error * s.regions[b].area;
  });
  return bad;
}

/// A proxy added in each of the regions `bad` (up to max_proxies), the seeds chosen again and
/// relaxed; returns how many were added (nothing changes when none).
int add_proxies_to(Context& c, State& s, const std::vector<int>& bad) {
  int added = 0;
  for (int ri : bad) {
    if (static_cast<int>(s.regions.size()) >= c.opt.max_proxies) break;
    added += add_proxy(c, s, ri);
  }
  if (added == 0) return 0;
  choose_seeds(c, s);
  relax(c, s, c.opt.iterations, "add");
  return added;
}

/// finish_near_misses: how far over the RMS bound every unacceptable region may be, its
/// rounds, and the most regions it may add (kNearMissShare of the count, at least
/// kNearMissLeast): a few regions more, not many.
constexpr double kNearMiss = 1.5;
constexpr int kNearMissRounds = 3;
constexpr double kNearMissShare = 0.1;
constexpr int kNearMissLeast = 2;

/// A state the loop left with a few unacceptable regions that all miss the RMS bound
/// narrowly (within kNearMiss of it; a smooth surface whose merges and additions went round,
/// 3, 4, 3, 4 regions …): proxies are added to them, without merging, for up to
/// kNearMissRounds rounds, and that state kept where every region is then acceptable with at
/// most max(kNearMissLeast, kNearMissShare × count) regions more — each region is then cut by
/// its quadric's rules instead of in a discrete chart of its own faces. Else nothing changes.
void finish_near_misses(Context& c, State& s) {
  std::vector<int> bad = unacceptable_worst_first(c, s);
  const auto most =
      s.regions.size() + static_cast<std::size_t>(std::max(
                             kNearMissLeast, static_cast<int>(kNearMissShare * s.regions.size())));
  if (bad.empty() || s.regions.size() + bad.size() > most) return;
  for (int ri : bad)
    if (rms_of(s.regions[ri].error) > kNearMiss * c.opt.max_error) return;
  State trial = s;
  for (int round = 0; round < kNearMissRounds && !bad.empty(); ++round) {
    if (trial.regions.size() + bad.size() > most || add_proxies_to(c, trial, bad) == 0) return;
    bad = unacceptable_worst_first(c, trial);
  }
  if (bad.empty()) s = std::move(trial);
}

void run_automatic(Context& c, State& s) {
  relax(c, s, c.opt.iterations);
  // Progress is a lower total error or fewer unacceptable regions (splitting off a small crease
  // piece barely moves the total).
  int stale = 0;
  double best_total = s.total;
  std::size_t fewest_bad = s.regions.size() + 1;
  for (int round = 0; round < 200; ++round) {
    if (merge_pass(c, s)) relax(c, s, c.opt.iterations, "merge");
    const std::vector<int> bad = unacceptable_worst_first(c, s);
    if (bad.empty()) break;
    if (bad.size() < fewest_bad) {
      fewest_bad = bad.size();
      stale = 0;
    }
    if (add_proxies_to(c, s, bad) == 0) break;
    if (s.total < best_total * (1 - 1e-3)) {
      best_total = s.total;
      stale = 0;
    } else if (++stale >= 3) {
      break;
    }
  }
  if (merge_pass(c, s)) relax(c, s, c.opt.iterations, "merge");
  finish_near_misses(c, s);
}

void run_fixed(Context& c, State& s, int target) {
  relax(c, s, std::min(c.opt.iterations, 5));
  while (static_cast<int>(s.regions.size()) < target) {
    std::vector<int> order(s.regions.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return s.regions[a].error * s.regions[a].area > s.regions[b].error * s.regions[b].area;
    });
    const int want =
        std::min(target - static_cast<int>(s.regions.size()), static_cast<int>(s.regions.size()));
    int added = 0;
    for (int ri : order) {
      if (added >= want) break;
      added += add_proxy(c, s, ri);
    }
    if (added == 0) break;
    choose_seeds(c, s);
    relax(c, s, std::min(c.opt.iterations, 5), "add");
  }
  relax(c, s, c.opt.iterations);
  // Teleport: move the least useful proxy (the adjacent pair whose merge costs least) to the
  // region that carries the most error, while that lowers the total error.
  for (int round = 0; round < 5 && s.regions.size() >= 3; ++round) {
    const auto pairs = adjacent_pairs(c, s);
    int ba = -1, bb = -1;
    double best_cost = kInf;
    Region best_region;
    for (const auto& [a, b] : pairs) {
      Region m = merged_region(c, s.regions[a], s.regions[b]);
      const double cost = m.error * m.area - s.regions[a].error * s.regions[a].area -
                          s.regions[b].error * s.regions[b].area;
      if (cost < best_cost) best_cost = cost, ba = a, bb = b, best_region = std::move(m);
    }
    int worst = 0;
    for (int i = 1; i < static_cast<int>(s.regions.size()); ++i)
      if (s.regions[i].error * s.regions[i].area > s.regions[worst].error * s.regions[worst].area)
        worst = i;
    const double worst_err = s.regions[worst].error * s.regions[worst].area;
    if (ba < 0 || ba == worst || bb == worst || best_cost >= 0.5 * worst_err) break;
    State trial = s;
    const int worst_after = worst - (worst > std::max(ba, bb) ? 1 : 0);
    apply_merge(trial, ba, bb, std::move(best_region));
    if (!add_proxy(c, trial, worst_after)) break;
    choose_seeds(c, trial);
    relax(c, trial, c.opt.iterations, "teleport");
    if (trial.total >= s.total) break;
    s = std::move(trial);
  }
}

/// The regions of the clustered copy's segmentation carried to the mesh's faces: a face takes
/// the region of the coarse face it became (where that region is of its part); the rest take
/// their neighbours', breadth first within their part; a component of a part that no region
/// reached (it vanished in the clustering) becomes a region of its own. Regions left with no
/// face are dropped. The regions come back with their part and faces set, not fitted.
State carry_regions(const Context& c, const ClusteredMesh& coarse, const Segmentation& cs) {
  const int nf = static_cast<int>(c.mesh.F.size());
  State s;
  s.label.assign(static_cast<std::size_t>(nf), -1);
  std::vector<int> queue;
  for (int f = 0; f < nf; ++f) {
    const int cf = coarse.face_of[f];
    if (cf < 0) continue;
    const int r = cs.face_region[cf];
    if (cs.regions[r].part != c.part[f]) continue;
    s.label[f] = r;
    queue.push_back(f);
  }
  std::vector<int> part_of(cs.regions.size());
  for (std::size_t r = 0; r < cs.regions.size(); ++r) part_of[r] = cs.regions[r].part;
  auto spread = [&](std::size_t from) {
    for (std::size_t q = from; q < queue.size(); ++q)
      for (int g : c.facts.adjacency.across[queue[q]])
        if (g >= 0 && s.label[g] < 0 && c.part[g] == c.part[queue[q]]) {
          s.label[g] = s.label[queue[q]];
          queue.push_back(g);
        }
  };
  spread(0);
  for (int f = 0; f < nf; ++f)
    if (s.label[f] < 0) {
      s.label[f] = static_cast<int>(part_of.size());
      part_of.push_back(c.part[f]);
      const std::size_t from = queue.size();
      queue.push_back(f);
      spread(from);
    }
  // Number the regions that kept faces in order, and list their faces.
  std::vector<int> index(part_of.size(), -1);
  for (int f = 0; f < nf; ++f) {
    int& i = index[s.label[f]];
    if (i < 0) {
      i = static_cast<int>(s.regions.size());
      s.regions.emplace_back();
      s.regions.back().part = part_of[s.label[f]];
    }
    s.label[f] = i;
    s.regions[i].faces.push_back(f);
  }
  return s;
}

/// Coarse to fine: the whole segmentation (automatic or fixed, merges included) on a copy of
/// the mesh clustered down to about opt.coarse_faces faces, its regions carried to the mesh's
/// faces, then at most opt.refine_iterations Lloyd iterations on the mesh itself, each flood
/// restricted to the bands along the region boundaries: two coarse cells wide (in rings of
/// faces, from the mesh's σ), at least 3 rings; in the automatic mode, then the merges the
/// mesh itself accepts. The coarse run's iterations and errors open the history.
State coarse_to_fine(Context& c, int& coarse_face_count, int& coarse_iterations,
                     double& coarse_seconds) {
  const auto start = std::chrono::steady_clock::now();
  const ClusteredMesh coarse = cluster_vertices(c.mesh, c.opt.coarse_faces);
  coarse_face_count = static_cast<int>(coarse.mesh.F.size());
  SegmentOptions o = c.opt;
  o.coarse_above = 0;
  o.proxy.model.enabled = false;  // only the labels come back: the types are chosen on the mesh
  if (!c.opt.face_part.empty()) {
    o.face_part.assign(coarse.mesh.F.size(), -1);
    for (std::size_t f = 0; f < c.mesh.F.size(); ++f) {
      const int cf = coarse.face_of[f];
      if (cf >= 0 && o.face_part[cf] < 0) o.face_part[cf] = c.part[f];
    }
  }
  Segmentation cs;
  {
    MeshFacts facts = compute_mesh_facts(coarse.mesh);
    facts.face_normal = coarse.normal;  // the creases of the surface, not of the coarse copy
    const std::vector<Moments> moments = face_moments(coarse.mesh);
    cs = segment_quadrics(coarse.mesh, facts, moments, o);
  }
  coarse_iterations = c.iterations = cs.iterations;
  coarse_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  c.history = std::move(cs.error_history);
  c.region_history = std::move(cs.region_history);
  State s = carry_regions(c, coarse, cs);
  refit_all(c, s);
  const double sigma = c.facts.sigma > 0 ? c.facts.sigma : 1.0;
  const int band = std::max(3, static_cast<int>(std::ceil(2 * coarse.cell / sigma)));
  relax(c, s, c.opt.refine_iterations, "refine", band);
  // Neighbours the coarse copy kept apart (its rougher surface fits worse) that are one
  // acceptable region on the mesh itself are merged here.
  if (c.opt.proxies == 0 && merge_pass(c, s)) relax(c, s, c.opt.refine_iterations, "merge", band);
  return s;
}

}  // namespace

// The second kind of crease is a kink between two smooth surfaces of a faceted model (a 13° cone
// on a cylinder, both of 5° facets), which no absolute angle separates from the facets of a
// coarser smooth surface (15° for 24-gons: there the neighbouring edges are as sharp as the edge)
// nor, from the angle alone, from a finely ringed surface turning fast (the equator of a
// flattened sphere turns 17° from ring to ring) or a coarse organic mesh: a kink has long flat
// strips on both sides, as CSG exports make them.
std::vector<std::array<char, 3>> crease_edges(const Mesh& mesh, const MeshFacts& facts,
                                              const SegmentOptions& opt) {
  constexpr double kDegree = 3.14159265358979323846 / 180.0;
  const std::size_t nf = mesh.F.size();
  std::vector<std::array<double, 3>> angle(nf, {0, 0, 0});
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int g = facts.adjacency.across[f][k];
      if (g >= 0 && facts.face_area[f] > 0 && facts.face_area[g] > 0)
        angle[f][k] =
            std::acos(std::clamp(dot(facts.face_normal[f], facts.face_normal[g]), -1.0, 1.0)) /
            kDegree;
    }
  // A regular n-gon's facets meet at 360/n degrees, 30 for a 12-gon and 10 for a 36-gon, the
  // very bounds; files round coordinates (OpenSCAD: 6 digits), and the angles come out a little
  // over or under them, edge by edge. Within kAngleNoise of a bound an angle counts as the bound
  // itself (not over it), so that all the edges of one such surface are alike.
  constexpr double kAngleNoise = 0.001;
  std::vector<std::array<char, 3>> sharp(nf, {0, 0, 0});
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const double a = angle[f][k];
      if (a > opt.crease_angle + kAngleNoise) {
        sharp[f][k] = 1;
        continue;
      }
      if (!(a > opt.mild_crease_angle + kAngleNoise)) continue;
      const int g = facts.adjacency.across[f][k];
      // Both faces must run far from the edge, a long flat strip on either side: at least
      // mild_crease_run of the model and twice the edge's length across it.
      const Tri& t = mesh.F[f];
      const double len = distance(mesh.V[t[k]], mesh.V[t[(k + 1) % 3]]);
      const double run = len > 0 ? 2 * std::min(facts.face_area[f], facts.face_area[g]) / len : 0.0;
      if (run < opt.mild_crease_run || run < 2 * len) continue;
      double around = 0;
      for (int j = 1; j < 3; ++j) around = std::max(around, angle[f][(k + j) % 3]);
      for (int j = 0; j < 3; ++j)
        if (facts.adjacency.across[g][j] != static_cast<int>(f))
          around = std::max(around, angle[g][j]);
      sharp[f][k] = a > opt.mild_crease_ratio * around;
    }
  return sharp;
}

Segmentation segment_quadrics(const Mesh& mesh, const MeshFacts& facts,
                              const std::vector<Moments>& moments, const SegmentOptions& options) {
  if (!options.face_part.empty() && options.face_part.size() != mesh.F.size())
    throw InputError("parts: " + std::to_string(options.face_part.size()) + " labels for " +
                     std::to_string(mesh.F.size()) + " faces");
  QC_CHECK(moments.size() == mesh.F.size(), "one moment set per face");
  Context c{mesh,    facts, moments, RunMoments(moments, facts.adjacency.across),
            options, {},    {},      {},
            0,       {},    {},      0,
            0,       {},    {}};
  c.part = options.face_part.empty() ? std::vector<int>(mesh.F.size(), 0) : options.face_part;
  c.sharp = crease_edges(mesh, facts, options);
  c.loop_proxy = options.proxy;
  c.loop_proxy.model.enabled = false;
  if (options.proxies > static_cast<int>(mesh.F.size()))
    throw UsageError("--proxies " + std::to_string(options.proxies) +
                     ": more regions than the mesh has faces (" + std::to_string(mesh.F.size()) +
                     ")");
  const bool coarse = options.coarse_above > 0 && options.coarse_faces > 0 &&
                      static_cast<long long>(mesh.F.size()) > options.coarse_above &&
                      options.proxies <= options.coarse_faces / 4;
  int coarse_faces = 0, coarse_iterations = 0;
  double coarse_seconds = 0;
  const auto start = std::chrono::steady_clock::now();
  State s;
  if (coarse) {
    s = coarse_to_fine(c, coarse_faces, coarse_iterations, coarse_seconds);
  } else {
    s = initial_state(c);
    if (options.proxies > 0)
      run_fixed(c, s, options.proxies);
    else
      run_automatic(c, s);
  }
  merge_small_regions(c, s);
  select_final_types(c, s);

  Segmentation out;
  out.face_region = s.label;
  out.regions = std::move(s.regions);
  out.iterations = c.iterations;
  out.error_history = std::move(c.history);
  out.region_history = std::move(c.region_history);
  out.total_error = s.total;
  out.coarse_faces = coarse_faces;
  out.lloyd_seconds = c.lloyd_seconds;
  out.lloyd_iterations = c.lloyd_iterations;
  if (coarse) {
    out.coarse_seconds = coarse_seconds;
    out.fine_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() -
        coarse_seconds;
    out.fine_iterations = out.iterations - coarse_iterations;
  }
  return out;
}

}  // namespace qc
