#include "unfold/choose.h"

#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <chrono>
#include <limits>

#include "core/errors.h"
#include "unfold/lscm.h"

namespace qc {

namespace {

struct Run {
  std::vector<UnfoldCandidate> candidates;
  std::vector<std::vector<Vec2>> maps;  ///< one per candidate (empty when it failed)
};

/// One method's map, measured; a solver failure is recorded, not thrown.
template <typename Method>
void attempt(UnfoldCandidate& c, std::vector<Vec2>& uv, const Mesh& mesh, UnfoldMethod m,
             Method&& method) {
  c.method = m;
  c.error.clear();
  const auto t0 = std::chrono::steady_clock::now();
  try {
    uv = method();
    c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    c.quality = measure_unfolding(mesh, uv);
    c.ok = true;
  } catch (const SolverError& e) {
    c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    c.error = e.what();
    uv.clear();
  }
}

[[noreturn]] void all_failed(const Run& run) {
  std::string why = "unfold: every method failed:";
  for (const UnfoldCandidate& c : run.candidates)
    why += std::string(" ") + to_string(c.method) + ": " + c.error + ";";
  throw SolverError(why);
}

/// The four candidates, measured, in the order lscm, abf, bff, arap. ARAP starts from the
/// better of LSCM and BFF by the choice rule (from ABF++ only if both failed), so it can run
/// beside ABF++, the slowest of the three conformal maps: ABF++ on one side, LSCM and BFF
/// then ARAP on the other. The list and the maps do not depend on which finishes first.
/// With `with_abf` false (ARAP alone is wanted), ABF++ is made only if LSCM and BFF both fail.
Run all_candidates(const Mesh& mesh, const UnfoldOptions& o,
                   const std::pair<std::vector<Vec2>, UnfoldQuality>* known_bff = nullptr,
                   bool with_abf = true) {
  Run run;
  run.candidates.resize(4);
  run.maps.resize(4);
  auto run_arap_from = [&](int start) {
    const std::vector<Vec2>& initial = run.maps[start];
    attempt(run.candidates[3], run.maps[3], mesh, UnfoldMethod::arap,
            [&] { return arap(mesh, initial, o.arap); });
  };
  bool arap_done = false;
  auto make_abf = [&] {
    attempt(run.candidates[1], run.maps[1], mesh, UnfoldMethod::abf,
            [&] { return abf_plus_plus(mesh, o.abf); });
  };
  run.candidates[1].method = UnfoldMethod::abf;
  run.candidates[1].error = "not made (ARAP alone was asked for)";
  tbb::parallel_invoke(
      [&] {
        if (with_abf) make_abf();
      },
      [&] {
        tbb::parallel_invoke(
            [&] {
              attempt(run.candidates[0], run.maps[0], mesh, UnfoldMethod::lscm,
                      [&] { return lscm(mesh); });
            },
            [&] {
              if (known_bff) {
                run.candidates[2].method = UnfoldMethod::bff;
                run.candidates[2].ok = true;
                run.candidates[2].quality = known_bff->second;
                run.maps[2] = known_bff->first;
              } else {
                attempt(run.candidates[2], run.maps[2], mesh, UnfoldMethod::bff,
                        [&] { return bff(mesh, o.bff); });
              }
            });
        const int start = pick_unfolding({run.candidates[0], run.candidates[2]}, o.boundary_tie);
        if (start >= 0) run_arap_from(start == 0 ? 0 : 2), arap_done = true;
      });
  if (!arap_done) {
    if (!with_abf) make_abf();
    if (!run.candidates[1].ok) {
      run.candidates.pop_back();
      run.maps.pop_back();
      all_failed(run);
    }
    run_arap_from(1);
  }
  return run;
}

}  // namespace

int pick_unfolding(const std::vector<UnfoldCandidate>& candidates, double boundary_tie) {
  bool any_valid = false;
  for (const UnfoldCandidate& c : candidates) any_valid |= c.ok && c.quality.valid();
  auto eligible = [&](const UnfoldCandidate& c) {
    return c.ok && (!any_valid || c.quality.valid());
  };
  double least = 0;
  bool found = false;
  for (const UnfoldCandidate& c : candidates)
    if (eligible(c) && (!found || c.quality.boundary_error < least)) {
      least = c.quality.boundary_error;
      found = true;
    }
  if (!found) return -1;
  auto tied = [&](const UnfoldCandidate& c) {
    return eligible(c) && c.quality.boundary_error <= least + boundary_tie;
  };
  // Of those, edge by edge too: a glued edge is checked on its own.
  double least_edge = std::numeric_limits<double>::infinity();
  for (const UnfoldCandidate& c : candidates)
    if (tied(c)) least_edge = std::min(least_edge, c.quality.max_boundary_error);
  auto smallest_stretch = [&](bool by_edge) {
    int best = -1;
    for (int i = 0; i < static_cast<int>(candidates.size()); ++i) {
      const UnfoldCandidate& c = candidates[i];
      if (!tied(c) || (by_edge && !(c.quality.max_boundary_error <= least_edge + boundary_tie)))
        continue;
      if (best < 0 || c.quality.mean_stretch < candidates[best].quality.mean_stretch) best = i;
    }
    return best;
  };
  const int best = smallest_stretch(true);
  return best >= 0 ? best : smallest_stretch(false);  // no edge error to compare (not finite)
}

UnfoldChoice choose_unfolding(const Mesh& mesh, const UnfoldOptions& options,
                              const std::pair<std::vector<Vec2>, UnfoldQuality>* known_bff) {
  Run run = all_candidates(mesh, options, known_bff);
  const int best = pick_unfolding(run.candidates, options.boundary_tie);
  if (best < 0) all_failed(run);
  UnfoldChoice choice;
  choice.method = run.candidates[best].method;
  choice.quality = run.candidates[best].quality;
  choice.uv = std::move(run.maps[best]);
  choice.candidates = std::move(run.candidates);
  return choice;
}

std::vector<Vec2> unfold(const Mesh& mesh, UnfoldMethod method, const UnfoldOptions& options) {
  switch (method) {
    case UnfoldMethod::lscm:
      return lscm(mesh);
    case UnfoldMethod::abf:
      return abf_plus_plus(mesh, options.abf);
    case UnfoldMethod::bff:
      return bff(mesh, options.bff);
    case UnfoldMethod::arap: {
      Run run = all_candidates(mesh, options, nullptr, false);
      if (!run.candidates[3].ok) throw SolverError(run.candidates[3].error);
      return std::move(run.maps[3]);
    }
    case UnfoldMethod::best:
      return choose_unfolding(mesh, options).uv;
  }
  throw InternalError("unfold: unknown method");
}

}  // namespace qc
