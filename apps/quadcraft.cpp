// quadcraft: mesh in, papercraft kit out. This file parses the command line, calls the library
// (make_kit, fit_mesh, evaluate_kit, ...) and tells on stderr what they did; every algorithm
// and every step of the job lives in src/.
#include <tbb/global_control.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <new>
#include <string>

#include "core/deadline.h"
#include "core/errors.h"
#include "core/huge_pages.h"
#include "evaluate/evaluate_kit.h"
#include "export/fit_report.h"
#include "export/kit_folder.h"
#include "export/mesh_info.h"
#include "io/read_mesh.h"
#include "io/read_parts.h"
#include "kit/make_kit.h"
#include "mesh/mesh_facts.h"
#include "option_checks.h"
#include "quadric/proxy.h"

namespace {

void print(const std::string& s) { std::fwrite(s.data(), 1, s.size(), stdout); }

// ------------------------------------------------------------------ info
struct InfoArgs {
  std::string mesh;
  bool json = false;
};

/// The mesh file read (read_mesh), what of its colour could not be read told on stderr.
qc::LoadedMesh read_input(const std::string& path) {
  qc::LoadedMesh m = qc::read_mesh(path);
  for (const std::string& w : m.colour.warnings)
    std::fprintf(stderr, "quadcraft: warning: %s\n", w.c_str());
  return m;
}

int run_info(const InfoArgs& a) {
  const qc::LoadedMesh m = read_input(a.mesh);
  const qc::MeshFacts facts = qc::compute_mesh_facts(m.mesh);
  print(a.json ? qc::mesh_info_json(a.mesh, m, facts) : qc::mesh_info_text(a.mesh, m, facts));
  return 0;
}

// ------------------------------------------------------------------ fit
struct FitArgs {
  std::string mesh;
  bool json = false;
  qc::ProxyOptions proxy;
};

int run_fit(const FitArgs& a) {
  const qc::LoadedMesh m = read_input(a.mesh);
  const qc::MeshFit fit = qc::fit_mesh(m.mesh, a.proxy);
  print(a.json ? qc::fit_report_json(a.mesh, m, fit.proxy, fit.error, a.proxy)
               : qc::fit_report_text(a.mesh, m, fit.proxy, fit.error, a.proxy));
  return 0;
}

// ------------------------------------------------------------------ segment
struct SegmentArgs {
  std::string mesh;
  std::string out_dir = "out";
  std::string parts;
  bool auto_parts = false;
  bool quiet = false;
  double time_limit_s = 0;
  qc::SegmentOptions options;
  /// The model's largest extent on paper (unfold's --size; the other stages print nothing and
  /// use the default) and the least region area on paper at that size: smaller regions are
  /// merged into a neighbour.
  double size_mm = 150;
  double min_region_mm2 = 100;
  /// KitOptions' simplification of large meshes.
  int simplify_above = qc::KitOptions().simplify_above;
  int simplify_faces = qc::KitOptions().simplify_faces;
  double simplify_error_mm = qc::KitOptions().simplify_error_mm;
};

/// Reads the input for a stage that segments it: the time limit set, the outputs checked not
/// to overwrite the inputs, the mesh read, and the part labels from --parts (a file, or
/// "groups") in a.options.face_part.
qc::LoadedMesh load_input(SegmentArgs& a) {
  qc::set_time_limit(a.time_limit_s);
  qc::check_output_spares_input(a.out_dir, a.mesh);
  if (!a.parts.empty() && a.parts != "groups") qc::check_output_spares_input(a.out_dir, a.parts);
  qc::LoadedMesh mesh = read_input(a.mesh);
  if (!a.parts.empty() && a.auto_parts)
    throw qc::InputError("--parts and --auto-parts exclude each other");
  if (a.parts == "groups")
    a.options.face_part = qc::part_labels_from_groups(mesh, a.mesh);
  else if (!a.parts.empty())
    a.options.face_part = qc::read_part_labels(a.parts, mesh);
  return mesh;
}

/// The segmentation's progress on stderr (one line per iteration, rewritten on a terminal),
/// unless quiet.
void print_segment_progress(SegmentArgs& a, const qc::Normalization& norm) {
  if (a.quiet) return;
  const bool tty = ::isatty(2);
  a.options.progress = [tty, norm](const qc::SegmentProgress& p) {
    std::fprintf(stderr, "%ssegment: iteration %d (%s): %d regions, rms %.4g%s", tty ? "\r" : "",
                 p.iteration, p.phase.c_str(), p.regions, norm.length_to_input(p.rms),
                 tty ? "   " : "\n");
    std::fflush(stderr);
  };
}

// ------------------------------------------------------------------ seams
struct SeamArgs {
  SegmentArgs segment;
  std::string method = "projection";
  qc::SeamOptions options;
};

// ------------------------------------------------------------------ cut
struct CutArgs {
  SeamArgs seams;
  qc::CutOptions options;
  /// --max-stretch: percent at the 95th percentile and at most ("P95[,MAX]"; one value: the
  /// most 2.5 times it).
  std::string max_stretch = "2,5";

  /// (p95, max) strain from --max-stretch, as fractions; options.max_strain set to the first.
  /// \throw UsageError for anything but one or two numbers in (0, 100], the second not below the
  /// first
  std::array<double, 2> stretch_budget() {
    const std::string head = "--max-stretch " + qc::printable(max_stretch, 40) + ": ";
    std::vector<double> v;
    std::size_t at = 0;
    while (at <= max_stretch.size() && v.size() < 3) {
      const std::size_t comma = std::min(max_stretch.find(',', at), max_stretch.size());
      double x = 0;
      const char* begin = max_stretch.data() + at;
      const char* end = max_stretch.data() + comma;
      const auto r = std::from_chars(begin, end, x);
      if (r.ec != std::errc() || r.ptr != end || !(x > 0 && x <= 100))
        throw qc::UsageError(head +
                             "expected one or two percentages in (0, 100], as P95 or P95,MAX");
      v.push_back(x / 100);
      at = comma + 1;
    }
    if (v.size() > 2)
      throw qc::UsageError(head + "expected one or two percentages, as P95 or P95,MAX");
    const double p95 = v[0], peak = v.size() > 1 ? v[1] : 2.5 * p95;
    if (peak < p95) throw qc::UsageError(head + "the largest stretch is below the 95th percentile");
    options.max_strain = p95;
    return {p95, peak};
  }
};

// ------------------------------------------------------------------ the stage commands
/// The segmentation's options into the kit's.
void set_segment_options(qc::KitOptions& o, const SegmentArgs& a) {
  o.size_mm = a.size_mm;
  o.min_region_mm2 = a.min_region_mm2;
  o.simplify_above = a.simplify_above;
  o.simplify_faces = a.simplify_faces;
  o.simplify_error_mm = a.simplify_error_mm;
  o.segment = a.options;
  o.auto_parts = a.auto_parts;
}

/// The segmentation's and the seams' options into the kit's.
void set_seam_options(qc::KitOptions& o, const SeamArgs& a) {
  set_segment_options(o, a.segment);
  o.seams = a.options;
  o.seams.marching = a.method == "marching";
}

/// The options up to the cut into the kit's.
/// \throws UsageError for a stretch budget out of range
void set_cut_options(qc::KitOptions& o, CutArgs& a) {
  set_seam_options(o, a.seams);
  const std::array<double, 2> budget = a.stretch_budget();
  o.max_strain_p95 = budget[0];
  o.max_strain_max = budget[1];
  o.cut = a.options;
}

/// Runs `segment`, `seams` or `cut` (o.last_stage): the kit made up to that stage, its files
/// written.
/// \param summary prints the closing line on stderr (unless quiet)
int run_stage(SegmentArgs& sa, qc::KitOptions o,
              const std::function<void(const qc::LoadedMesh&, const qc::Kit&,
                                       const qc::KitWritten&)>& summary) {
  const qc::LoadedMesh mesh = load_input(sa);
  print_segment_progress(sa, mesh.normalization);
  o.segment.face_part = sa.options.face_part;
  o.segment.progress = sa.options.progress;
  if (!sa.quiet && ::isatty(2)) {
    o.progress = [](const qc::KitProgress& p) {
      if (p.index == 2) std::fprintf(stderr, "\n");  // after the segmentation's own line
    };
  }
  qc::Kit kit = qc::make_kit(mesh, o);
  if (!sa.quiet && ::isatty(2) && o.last_stage == qc::KitStage::segment) std::fprintf(stderr, "\n");
  const qc::KitWritten written = qc::write_kit(sa.out_dir, mesh, sa.mesh, kit, o);
  if (!sa.quiet) summary(mesh, kit, written);
  return 0;
}

int run_segment(SegmentArgs& a) {
  qc::KitOptions o;
  set_segment_options(o, a);
  o.last_stage = qc::KitStage::segment;
  return run_stage(
      a, o, [&](const qc::LoadedMesh& mesh, const qc::Kit& kit, const qc::KitWritten&) {
        std::fprintf(
            stderr, "segment: %zu regions, rms %.4g, wrote %s/segments.json and segmentation.ply\n",
            kit.segmentation.regions.size(),
            mesh.normalization.length_to_input(std::sqrt(kit.segmentation.total_error)),
            a.out_dir.c_str());
      });
}

int run_seams(SeamArgs& a) {
  qc::KitOptions o;
  set_seam_options(o, a);
  o.last_stage = qc::KitStage::seams;
  return run_stage(
      a.segment, o, [&](const qc::LoadedMesh&, const qc::Kit& kit, const qc::KitWritten&) {
        const qc::SeamGraph& graph = kit.seams.graph;
        int fallbacks = 0;
        for (const qc::Seam& seam : graph.seams)
          fallbacks += seam.method == qc::SeamMethod::fallback;
        std::fprintf(
            stderr,
            "seams: %zu seams, %zu junctions, %d fallbacks, wrote %s/seams.json and seams.obj\n",
            graph.seams.size(), graph.junctions.size(), fallbacks, a.segment.out_dir.c_str());
      });
}

int run_cut(CutArgs& a) {
  qc::KitOptions o;
  set_cut_options(o, a);
  o.last_stage = qc::KitStage::cut;
  return run_stage(a.seams.segment, o,
                   [&](const qc::LoadedMesh&, const qc::Kit& kit, const qc::KitWritten& written) {
                     const qc::PieceSet& pieces = kit.pieces;
                     std::size_t triangles = 0, not_disks = 0;
                     for (const qc::Piece& p : pieces.pieces)
                       triangles += p.mesh.F.size(), not_disks += !p.notes.empty();
                     std::fprintf(stderr,
                                  "cut: %zu regions -> %zu pieces (%zu cuts, %zu triangles, %zu "
                                  "not disks), Hausdorff %.2g of the "
                                  "diagonal, wrote %s/pieces3d.obj and report.json\n",
                                  kit.segmentation.regions.size(), pieces.pieces.size(),
                                  pieces.cuts.size(), triangles, not_disks, written.coverage,
                                  a.seams.segment.out_dir.c_str());
                   });
}

void add_cut_options(CLI::App* cmd, CutArgs& a) {
  qc::CutOptions& o = a.options;
  cmd->add_option(
         "--max-stretch", a.max_stretch,
         "stretch budget in percent, P95[,MAX]: at the 95th percentile of each piece's area and at "
         "most "
         "(one value: the most 2.5 times it); the gores and level cuts are sized to meet it")
      ->capture_default_str();
  cmd->add_option("--gore-angle", o.gore_angle,
                  "ellipsoids: a meridian cut every this many degrees (the thesis: 30); default: "
                  "as many as the "
                  "stretch budget needs")
      ->check(qc::cli::number_in(1, 360));
  cmd->add_option("--bridge", o.bridge,
                  "ellipsoids: share of each meridian cut left uncut so the gores stay joined")
      ->capture_default_str()
      ->check(qc::cli::number_in(0, 0.9));
  cmd->add_option("--min-vspacing", o.min_vspacing,
                  "hyperboloids and paraboloids: δ_vs, least spacing of level cuts (fraction of "
                  "the bounding-box "
                  "diagonal; the thesis: 0.4); default: where the stretch budget needs them")
      ->check(qc::cli::number_in(0.01, 10));
  cmd->add_option("--edge-length", o.edge_length,
                  "largest triangle edge of the pieces (fraction of the bounding-box diagonal)")
      ->capture_default_str()
      ->check(qc::cli::number_in(1e-4, 0.5));
}

// ------------------------------------------------------------------ unfold
struct UnfoldArgs {
  CutArgs cut;
  std::string method = "best";
  double size_mm = 150;
  std::string paper = "A4";
  bool landscape = false;
  double margin_mm = 10;
  double tab_width_mm = 6;
  double gap_mm = 2;
  int turns = 24;
  std::string tabs = "one";
  bool legend = false;
  std::string surface = "over-budget";
  double max_shape_error = 0.01;
  std::string texture =
      "on";             ///< print the model's colour on the pieces ("on"), or outlines only ("off")
  double dpi = 300;     ///< of the pieces' colour images
  double bleed_mm = 1;  ///< how far the colour runs on past a piece's outline
};

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

/// Stage progress on stderr: a bar on a terminal, one plain line per stage otherwise.
class StageProgress {
 public:
  StageProgress(bool quiet, int stages) : quiet_(quiet), tty_(::isatty(2) != 0), stages_(stages) {}
  void start(const char* name) {
    ++done_;
    if (quiet_) return;
    if (tty_) {
      const int width = 24, filled = width * (done_ - 1) / stages_;
      std::fprintf(stderr, "\r[%s%s] %d/%d %-12s", std::string(filled, '#').c_str(),
                   std::string(width - filled, '.').c_str(), done_, stages_, name);
      std::fprintf(stderr, "\n");
    } else {
      std::fprintf(stderr, "quadcraft: stage %d/%d: %s\n", done_, stages_, name);
    }
    std::fflush(stderr);
  }

 private:
  bool quiet_, tty_;
  int stages_, done_ = 0;
};

std::string paper_problem(const std::string& name) {
  const std::string head = "--paper " + qc::printable(name, 40) + ": ";
  const std::size_t x = name.find_first_of("xX");
  double w = 0, h = 0;
  if (x != std::string::npos) {
    const char* end = name.data() + name.size();
    const auto rw = std::from_chars(name.data(), name.data() + x, w);
    const auto rh = std::from_chars(name.data() + x + 1, end, h);
    if (rw.ec == std::errc() && rw.ptr == name.data() + x && rh.ec == std::errc() &&
        rh.ptr == end && std::isfinite(w) && std::isfinite(h)) {
      if (std::min(w, h) < 20) return head + "too small: each side must be at least 20 mm";
      if (std::max(w, h) > 10000) return head + "too large: each side must be at most 10000 mm";
    }
  }
  return head + "expected A4, A3, Letter, Legal or WxH in mm (e.g. 300x450)";
}

/// The layout's options from the command line. \throws UsageError for an unknown paper or a
/// margin that leaves less than 20 mm to print on.
qc::LayoutOptions layout_options(const UnfoldArgs& a) {
  qc::LayoutOptions lo;
  const auto paper = qc::parse_paper(a.paper);
  if (!paper) throw qc::UsageError(paper_problem(a.paper));
  lo.paper = *paper;
  lo.paper.margin_mm = a.margin_mm;
  lo.landscape = a.landscape;
  lo.tab_width_mm = a.tab_width_mm;
  lo.gap_mm = a.gap_mm;
  lo.nest_turns = a.turns;
  lo.tabs = *qc::parse_tab_mode(a.tabs);
  const auto area = qc::printable_area(lo);
  if (area[0] < 20 || area[1] < 20)
    throw qc::UsageError("--margin " + std::to_string(a.margin_mm) +
                         " leaves less than 20 mm of the paper to print on");
  return lo;
}

/// The kit's options from the command line.
/// \throws UsageError for a stretch budget, paper or margin out of range
qc::KitOptions kit_options(UnfoldArgs& a) {
  qc::KitOptions o;
  a.cut.seams.segment.size_mm = a.size_mm;
  set_cut_options(o, a.cut);
  o.layout = layout_options(a);
  o.method = *qc::parse_unfold_method(a.method);
  o.method_name = a.method;
  o.surface = *qc::parse_piece_surface(a.surface);
  o.max_shape_error = a.max_shape_error;
  o.texture = a.texture == "on";
  o.colour.dpi = a.dpi;
  o.colour.bleed_mm = a.bleed_mm;
  o.legend = a.legend;
  return o;
}

/// The closing line on stderr: pieces, pages, stretch, scale, time, files.
void print_unfold_summary(const qc::Kit& kit, const UnfoldArgs& a, double seconds) {
  double worst = 0, worst_boundary = 0;
  int bad = 0;
  for (const qc::FlatPiece& f : kit.flat.flat) {
    worst = std::max(worst, f.quality.strain_max);
    worst_boundary = std::max(worst_boundary, f.quality.boundary_error);
    bad += !f.quality.valid();
  }
  std::fprintf(stderr,
               "unfold: %zu pieces on %d %s pages (%.0f %% used), largest stretch %.3g, largest "
               "boundary-length error "
               "%.2g %%, %d with flips or overlaps, %.3g mm per unit, %.1f s; wrote "
               "%s/patterns.pdf, page-*.svg, "
               "pieces.obj and report.json\n",
               kit.flat.pieces.pieces.size(), kit.layout.pages, a.paper.c_str(),
               100 * kit.layout.utilisation, worst, 100 * worst_boundary, bad,
               kit.mm_per_input_unit, seconds, a.cut.seams.segment.out_dir.c_str());
}

int run_unfold(UnfoldArgs& a) {
  SegmentArgs& sa = a.cut.seams.segment;
  qc::KitOptions o = kit_options(a);
  StageProgress progress(sa.quiet, 6);
  const auto t0 = std::chrono::steady_clock::now();
  progress.start("segment");
  const qc::LoadedMesh mesh = load_input(sa);
  const double load_s = seconds_since(t0);
  print_segment_progress(sa, mesh.normalization);
  o.segment.face_part = sa.options.face_part;
  o.segment.progress = sa.options.progress;
  const bool tty = ::isatty(2);
  o.progress = [&](const qc::KitProgress& p) {
    if (p.index == 2 && !sa.quiet && tty)
      std::fprintf(stderr, "\n");  // after the segmentation's own line
    if (p.index > 1) progress.start(p.stage);
  };
  qc::Kit kit = qc::make_kit(mesh, o);
  kit.timings["load_and_segment"] = load_s + kit.timings["load_and_segment"].get<double>();
  const qc::KitWritten written =
      qc::write_kit(sa.out_dir, mesh, sa.mesh, kit, o, seconds_since(t0));
  if (!sa.quiet) print_unfold_summary(kit, a, seconds_since(t0));
  if (!written.failed_check.empty())
    throw qc::KitCheckError("wrote " + sa.out_dir +
                            ", but the kit fails its own strict check: " + written.failed_check);
  return 0;
}

// ------------------------------------------------------------------ evaluate
struct EvaluateArgs {
  std::string dir;
  std::string input;
  bool json = false;
  bool strict = false;
};

int run_evaluate(const EvaluateArgs& a) {
  const qc::LoadedMesh input = qc::read_mesh(a.input);
  const qc::KitEvaluation e = qc::evaluate_kit(a.dir, input);
  print(a.json ? qc::evaluation_json(e) : qc::evaluation_text(e));
  const std::vector<std::string> failures = qc::strict_failures(e);
  if (a.strict && !failures.empty()) {
    std::string why;
    for (const std::string& f : failures) why += (why.empty() ? "" : "; ") + f;
    std::fprintf(stderr, "quadcraft: %s: the kit fails the strict check: %s\n",
                 qc::printable(a.dir).c_str(), qc::printable(why, 2000).c_str());
    return static_cast<int>(qc::ExitCode::check_failed);
  }
  return 0;
}

void add_segment_options(CLI::App* cmd, SegmentArgs& a) {
  cmd->add_option("MESH", a.mesh, "mesh file (OBJ, OFF, STL, PLY, glTF, ...)")->required();
  cmd->add_option("-o,--output", a.out_dir, "output folder")
      ->capture_default_str()
      ->check(qc::cli::non_empty_path());
  cmd->add_option("--proxies", a.options.proxies,
                  "number of regions; 0 chooses it from --max-error")
      ->capture_default_str()
      ->check(qc::cli::whole_number_in(0, 1000));
  cmd->add_option("--max-error", a.options.max_error,
                  "automatic count: largest RMS distance of a region to its proxy, as a fraction "
                  "of the bounding-box diagonal")
      ->capture_default_str()
      ->check(qc::cli::number_in(0, 1, true));
  cmd->add_option("--iterations", a.options.iterations, "Lloyd iterations per relaxation, at most")
      ->capture_default_str()
      ->check(qc::cli::whole_number_in(1, 10000));
  cmd->add_option("--simplify-above", a.simplify_above,
                  "simplify a mesh with more faces than this before segmenting it, and make the "
                  "kit from that; 0: never")
      ->capture_default_str()
      ->check(qc::cli::whole_number_in(0, 2000000000));
  cmd->add_option("--simplify-faces", a.simplify_faces,
                  "faces to simplify down to for --simplify-above, at the least")
      ->capture_default_str()
      ->check(qc::cli::whole_number_in(1000, 2000000000));
  cmd->add_option("--simplify-error", a.simplify_error_mm,
                  "largest RMS distance the simplification moves the surface, in mm on paper")
      ->capture_default_str()
      ->check(qc::cli::number_in(0, 100));
  cmd->add_option("--coarse-above", a.options.coarse_above,
                  "segment a mesh with more faces than this on a copy clustered down to "
                  "--coarse-faces faces, then refine on the mesh itself; 0: never")
      ->capture_default_str()
      ->check(qc::cli::whole_number_in(0, 2000000000));
  cmd->add_option("--coarse-faces", a.options.coarse_faces,
                  "faces of the clustered copy for --coarse-above")
      ->capture_default_str()
      ->check(qc::cli::whole_number_in(1000, 1 << 20));
  cmd->add_option("--kappa", a.options.kappa, "fuzzy band width κ in units of σ (0: off)")
      ->capture_default_str()
      ->check(qc::cli::number_in(0, 100));
  cmd->add_option("--plane-tol", a.options.proxy.delta_plane,
                  "δ_plane: prefer the plane when its RMS distance is below this fraction of "
                  "the bounding-box diagonal")
      ->capture_default_str()
      ->check(qc::cli::number_in(0, 1));
  cmd->add_option("--parts", a.parts,
                  "pre-segmentation: a file with one part label per input face, or 'groups' "
                  "for the mesh file's groups");
  cmd->add_flag("--auto-parts", a.auto_parts, "pre-segmentation by CGAL's shape diameter function");
  cmd->add_option(
         "--min-region-area", a.min_region_mm2,
         "regions smaller than this many mm² of paper (at --size) are merged into a neighbour, and "
         "no cut of the flattening leaves a piece smaller")
      ->capture_default_str()
      ->check(qc::cli::number_in(0, 1e6));
  cmd->add_flag("--quiet", a.quiet, "no progress on stderr");
  cmd->add_option("--time-limit", a.time_limit_s,
                  "stop cleanly (exit code 6, nothing written) when the job takes longer than this "
                  "many seconds; 0: no limit")
      ->capture_default_str()
      ->check(qc::cli::number_in(0, 1e7));
}

/// The segment options, then the seam options (seams, cut and unfold share them).
void add_seam_options(CLI::App* cmd, SeamArgs& a) {
  add_segment_options(cmd, a.segment);
  cmd->add_option("--seams", a.method,
                  "seam method: projection (robust) or marching (the thesis's)")
      ->capture_default_str()
      ->check(CLI::IsMember({"projection", "marching"}));
  cmd->add_option("--seam-spacing", a.options.spacing,
                  "spacing of seam points, as a fraction of the bounding-box diagonal")
      ->capture_default_str()
      ->check(qc::cli::number_in(1e-3, 0.5));
}

/// The first word of the command line that is neither an option nor the value of --threads:
/// the subcommand; empty when there is none.
std::string first_word(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--threads") {
      ++i;
      continue;
    }
    if (!arg.empty() && arg[0] == '-') continue;
    return arg;
  }
  return {};
}

/// unfold's own options: the flattening, the paper and the layout, the colour.
void add_unfold_options(CLI::App* unfold_cmd, UnfoldArgs& unfold) {
  unfold_cmd
      ->add_option("--unfold", unfold.method,
                   "flattening: best (all, chosen by rule), lscm, abf, bff or arap")
      ->capture_default_str()
      ->check(CLI::IsMember({"best", "lscm", "abf", "bff", "arap"}));
  unfold_cmd->add_option("--size", unfold.size_mm, "the model's largest extent on paper, in mm")
      ->capture_default_str()
      ->check(qc::cli::number_in(1, 100000));
  unfold_cmd->add_option("--paper", unfold.paper, "A4, A3, Letter, Legal or WxH in mm")
      ->capture_default_str();
  unfold_cmd->add_flag("--landscape", unfold.landscape, "turn the paper to landscape");
  unfold_cmd
      ->add_option("--margin", unfold.margin_mm,
                   "nothing printed closer than this to a paper edge, mm")
      ->capture_default_str()
      ->check(qc::cli::number_in(0, 200));
  unfold_cmd->add_option("--tab-width", unfold.tab_width_mm, "width of the glue tabs, mm")
      ->capture_default_str()
      ->check(qc::cli::number_in(1, 50));
  unfold_cmd
      ->add_option("--gap", unfold.gap_mm,
                   "least distance between two pieces on a page (room for scissors), mm")
      ->capture_default_str()
      ->check(qc::cli::number_in(0, 50));
  unfold_cmd
      ->add_option("--turns", unfold.turns,
                   "turns tried per piece when nesting the pages (evenly spaced)")
      ->capture_default_str()
      ->check(CLI::Range(1, 360));
  unfold_cmd
      ->add_option("--tabs", unfold.tabs, "glue tabs on one side of each glued pair, both, or none")
      ->capture_default_str()
      ->check(CLI::IsMember({"none", "one", "both"}));
  unfold_cmd
      ->add_option(
          "--surface", unfold.surface,
          "what a piece is printed for: exact (the model's surface; stretch as the cuts leave it), "
          "over-budget (pieces still beyond --max-stretch bent into the developable surface their "
          "paper makes: no stretch, a shape error instead) or developable (every piece so)")
      ->capture_default_str()
      ->check(CLI::IsMember({"exact", "over-budget", "developable"}));
  unfold_cmd
      ->add_option(
          "--max-shape-error", unfold.max_shape_error,
          "a piece is bent only where no point of it moves farther than this off the model "
          "(fraction of the bounding-box diagonal)")
      ->capture_default_str()
      ->check(qc::cli::number_in(0, 1000));
  unfold_cmd->add_flag(
      "--legend", unfold.legend,
      "add a page listing the pieces, their surface types and the build order to patterns.pdf");
  unfold_cmd
      ->add_option("--texture", unfold.texture,
                   "print the model's colours (texture, material or vertex colours) on the pieces, "
                   "or off: outlines only")
      ->capture_default_str()
      ->check(CLI::IsMember({"on", "off"}));
  unfold_cmd
      ->add_option("--dpi", unfold.dpi,
                   "resolution of the colour printed on the pieces, pixels per inch")
      ->capture_default_str()
      ->check(qc::cli::number_in(10, 1200));
  unfold_cmd
      ->add_option("--bleed", unfold.bleed_mm,
                   "how far the colour runs on past a piece's cutting line, mm")
      ->capture_default_str()
      ->check(qc::cli::number_in(0, 5));
}

/// Whether the command line names a known command (or none, for --help and --version); tells
/// on stderr when it does not.
bool known_command(int argc, char** argv) {
  static const char* commands[] = {"info", "fit", "segment", "seams", "cut", "unfold", "evaluate"};
  const std::string word = first_word(argc, argv);
  if (!word.empty() && std::none_of(std::begin(commands), std::end(commands),
                                    [&](const char* c) { return word == c; })) {
    std::cerr << "quadcraft: unknown command '" << qc::printable(word, 60)
              << "' (expected info, fit, segment, seams, cut, unfold or evaluate; see quadcraft "
                 "--help)\n";
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  qc::rerun_with_huge_pages(argv);
  qc::install_output_cleanup_handlers();
  if (!known_command(argc, argv)) return static_cast<int>(qc::ExitCode::usage);
  CLI::App app{"quadcraft: turns a triangle mesh into a papercraft kit of smooth quadric pieces"};
  app.set_version_flag("--version", std::string("quadcraft 0.1.0"));
  app.require_subcommand(1);
  int threads = 0;
  app.add_option("--threads", threads,
                 "worker threads (0: one per core); results do not depend on it")
      ->capture_default_str()
      ->check(qc::cli::whole_number_in(0, 1024));

  InfoArgs info;
  CLI::App* info_cmd = app.add_subcommand("info", "Read, check and repair a mesh; print its facts");
  info_cmd->add_option("MESH", info.mesh, "mesh file (OBJ, OFF, STL, PLY, glTF, ...)")->required();
  info_cmd->add_flag("--json", info.json, "print one JSON object instead of text");

  FitArgs fit;
  CLI::App* fit_cmd = app.add_subcommand(
      "fit", "Fit one quadric or plane to the whole mesh; print its type and frame");
  fit_cmd->add_option("MESH", fit.mesh, "mesh file")->required();
  fit_cmd->add_flag("--json", fit.json, "print one JSON object instead of text");
  fit_cmd
      ->add_option("--delta-plane", fit.proxy.delta_plane,
                   "δ_plane: take the plane when its RMS distance is below this, as a fraction "
                   "of the bounding-box diagonal")
      ->capture_default_str()
      ->check(qc::cli::number_in(0, 1));

  SegmentArgs segment;
  CLI::App* segment_cmd = app.add_subcommand(
      "segment", "Split the mesh into regions, each fitted by one quadric or plane");
  add_segment_options(segment_cmd, segment);

  SeamArgs seams;
  CLI::App* seams_cmd = app.add_subcommand(
      "seams", "Segment, then compute the curves where neighbouring regions' surfaces meet");
  add_seam_options(seams_cmd, seams);

  CutArgs cut;
  CLI::App* cut_cmd = app.add_subcommand(
      "cut", "Segment, seam, then cut every region into paper pieces on its quadric");
  add_seam_options(cut_cmd, cut.seams);
  add_cut_options(cut_cmd, cut);

  UnfoldArgs unfold;
  CLI::App* unfold_cmd = app.add_subcommand("unfold",
                                            "The whole job: segment, seam, cut, flatten at true "
                                            "size, add tabs and labels, lay out on pages");
  add_seam_options(unfold_cmd, unfold.cut.seams);
  add_cut_options(unfold_cmd, unfold.cut);
  add_unfold_options(unfold_cmd, unfold);

  EvaluateArgs evaluate;
  CLI::App* evaluate_cmd = app.add_subcommand("evaluate",
                                              "Measure a kit written by unfold against its input: "
                                              "distance, stretch, glued lengths, overlaps");
  evaluate_cmd->add_option("DIR", evaluate.dir, "the folder quadcraft unfold wrote")->required();
  evaluate_cmd->add_option("--input", evaluate.input, "the input mesh the kit was made from")
      ->required();
  evaluate_cmd->add_flag("--json", evaluate.json, "print one JSON object instead of a table");
  evaluate_cmd->add_flag(
      "--strict", evaluate.strict,
      "exit with code 5 when any piece overlaps or any glued-edge mismatch exceeds 0.5 %");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "quadcraft: " << qc::printable(e.what(), 400) << " (see quadcraft --help)\n";
    return static_cast<int>(qc::ExitCode::usage);
  }

  std::unique_ptr<tbb::global_control> thread_limit;
  if (threads > 0)
    thread_limit = std::make_unique<tbb::global_control>(
        tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  try {
    if (info_cmd->parsed()) return run_info(info);
    if (fit_cmd->parsed()) return run_fit(fit);
    if (segment_cmd->parsed()) return run_segment(segment);
    if (seams_cmd->parsed()) return run_seams(seams);
    if (cut_cmd->parsed()) return run_cut(cut);
    if (unfold_cmd->parsed()) return run_unfold(unfold);
    if (evaluate_cmd->parsed()) return run_evaluate(evaluate);
    return static_cast<int>(qc::ExitCode::usage);
  } catch (const qc::Error& e) {
    std::cerr << "quadcraft: " << qc::printable(e.what(), 2000) << "\n";
    return static_cast<int>(e.exit_code());
  } catch (const std::bad_alloc&) {
    std::cerr << "quadcraft: out of memory\n";
    return static_cast<int>(qc::ExitCode::internal_error);
  } catch (const std::exception& e) {
    std::cerr << "quadcraft: internal error: " << qc::printable(e.what(), 2000) << "\n";
    return static_cast<int>(qc::ExitCode::internal_error);
  }
}
