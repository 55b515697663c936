#include "kit/make_kit.h"

#include <tbb/parallel_for.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "cgal/sdf_parts.h"
#include "core/deadline.h"
#include "evaluate/evaluate_kit.h"
#include "export/kit_files.h"
#include "export/kit_folder.h"
#include "export/piece_files.h"
#include "export/seam_files.h"
#include "export/segmentation_files.h"
#include "export/viewer_page.h"
#include "mesh/mesh_distance.h"
#include "quadric/moments.h"

namespace qc {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

/// How many stages report progress when the kit goes up to `last`: the whole kit's six
/// (segment, seams, cut, unfold, layout, write), or the stages up to `last`.
int stage_count(KitStage last) { return last == KitStage::kit ? 6 : static_cast<int>(last) + 1; }

/// Stage bookkeeping: progress, cancellation and the time each stage takes.
class Stages {
 public:
  Stages(const KitOptions& o, nlohmann::ordered_json& timings) : o_(o), timings_(timings) {}
  void start(const char* name) {
    if (o_.cancelled && o_.cancelled())
      throw CancelledError(std::string("cancelled before ") + name);
    ++index_;
    if (o_.progress) o_.progress({name, index_, stage_count(o_.last_stage)});
  }
  void time(const char* key, Clock::time_point since) { timings_[key] = seconds_since(since); }

 private:
  const KitOptions& o_;
  nlohmann::ordered_json& timings_;
  int index_ = 0;
};

/// The flattening's options: the stretch budget, and every piece small enough to fit the
/// printable area with room for its tabs and the packing gap.
FlattenOptions flatten_options(const KitOptions& o, double mm_per_normalised) {
  FlattenOptions fo;
  fo.method = o.method;
  fo.max_strain_p95 = o.max_strain_p95;
  fo.max_strain_max = o.max_strain_max;
  fo.surface = o.surface;
  const auto area = printable_area(o.layout);
  const double room =
      2 * (o.layout.tabs == TabMode::none ? 0.0 : o.layout.tab_width_mm) + o.layout.gap_mm;
  fo.max_width = std::max(1.0, area[0] - room) / mm_per_normalised;
  fo.max_height = std::max(1.0, area[1] - room) / mm_per_normalised;
  // No cut of the flattening leaves a piece smaller than the smallest region.
  fo.min_piece_area = o.min_region_mm2 / (mm_per_normalised * mm_per_normalised);
  fo.max_shape_error = o.max_shape_error;
  fo.close_slit_width = o.close_slit_width_mm / mm_per_normalised;
  fo.close_slit_length = o.close_slit_length_mm / mm_per_normalised;
  // What no flap fits is parted onto two pieces, so that a tab glues it.
  if (o.layout.tabs != TabMode::none)
    fo.part_slit_width = o.layout.least_flap_slit_mm / mm_per_normalised;
  return fo;
}

/// A kit whose pieces do not fit its paper is refused, not printed off the page.
/// \throw UsageError naming the largest such piece, its size and the printable area
void refuse_oversized_pieces(const Layout& layout) {
  const std::vector<OversizedPiece> big = pieces_outside_printable_area(layout);
  if (big.empty()) return;
  const OversizedPiece& p =
      *std::max_element(big.begin(), big.end(), [](const auto& x, const auto& y) {
        return x.width_mm * x.height_mm < y.width_mm * y.height_mm;
      });
  char buf[512];
  std::snprintf(
      buf, sizeof buf,
      "%zu of %zu pieces do not fit the printable area of %.0f x %.0f mm (the paper less its "
      "margins, "
      "and no split made them small enough): piece %d is %.0f x %.0f mm with its tabs; use larger "
      "paper, "
      "a smaller model size or narrower margins",
      big.size(), layout.pieces.size(), layout.paper.width_mm - 2 * layout.paper.margin_mm,
      layout.paper.height_mm - 2 * layout.paper.margin_mm, p.piece, p.width_mm, p.height_mm);
  throw UsageError(buf);
}

/// report.json's "simplified": the copy the stages worked on, when the input was simplified.
void add_simplified_report(nlohmann::ordered_json& report, const LoadedMesh& input,
                           const Kit& kit) {
  if (!kit.working) return;
  const WorkingMesh& w = *kit.working;
  report["simplified"] = {{"vertices", w.loaded.mesh.V.size()},
                          {"faces", w.loaded.mesh.F.size()},
                          {"input_vertices", input.mesh.V.size()},
                          {"input_faces", input.mesh.F.size()},
                          {"largest_error", input.normalization.length_to_input(w.largest_error)},
                          {"largest_error_mm", w.largest_error * kit.mm_per_normalised},
                          {"seconds", kit.simplify_seconds}};
}

/// report.json as far as make_kit knows it: the pieces, the scale, the layout, the colour.
nlohmann::ordered_json kit_report(const LoadedMesh& mesh, const Kit& kit, const KitOptions& o) {
  nlohmann::ordered_json report = flat_pieces_report(mesh, kit.flat, kit.mm_per_normalised);
  report["scale_mm_per_unit"] = kit.mm_per_input_unit;
  report["size_mm"] = o.size_mm;
  report["unfold_method"] = o.method_name;
  add_layout_report(report, kit.layout);
  int coloured = 0;
  for (const PieceRaster& r : kit.colour) coloured += !r.image.empty();
  report["colour"] = {{"texture", o.texture ? "on" : "off"},
                      {"input_has_colour", mesh.colour.any()},
                      {"pieces_coloured", coloured},
                      {"dpi", o.colour.dpi},
                      {"bleed_mm", o.colour.bleed_mm}};
  add_simplified_report(report, mesh, kit);
  return report;
}

/// The kit as written, checked as `evaluate --strict` checks it (the distances from the
/// report's coverage, measured the same way): why it fails, or empty.
std::string check_written_kit(const std::string& dir, const LoadedMesh& mesh,
                              const nlohmann::ordered_json& report) {
  check_deadline("write");
  EvaluateOptions options;
  options.distances = false;
  KitEvaluation e = evaluate_kit(dir, mesh, options);
  check_deadline("write");
  e.hausdorff = report.at("coverage").at("hausdorff_relative").get<double>();
  e.hausdorff_capped = e.hausdorff >= options.max_distance;
  e.distances_measured = true;
  const std::vector<std::string> failures = strict_failures(e);
  std::string why;
  for (const std::string& f : failures) why += (why.empty() ? "" : "; ") + f;
  return why;
}

/// One file of the kit, made when the files are made.
struct FileMaker {
  std::string name;
  std::function<std::string()> make;
};

/// The segmentation's files, and the seams' when the kit went as far.
std::vector<FileMaker> stage_file_makers(const LoadedMesh& mesh, const std::string& mesh_path,
                                         const Kit& kit, KitStage last) {
  std::vector<FileMaker> f;
  f.push_back({"segments.json", [&] {
                 return segments_json(mesh_path, mesh, kit.segmentation, kit.segment_options);
               }});
  f.push_back({"segmentation.ply", [&] { return segmentation_ply(mesh, kit.segmentation); }});
  if (last == KitStage::segment) return f;
  f.push_back({"seams.json", [&] { return seams_json(mesh, kit.seams.graph); }});
  f.push_back({"seams.obj", [&] { return seams_obj(mesh, kit.seams.graph); }});
  return f;
}

/// Every file but report.json, in the order they are listed in the folder.
std::vector<FileMaker> kit_file_makers(const LoadedMesh& mesh, const std::string& mesh_path,
                                       const Kit& kit, const KitOptions& o) {
  std::vector<FileMaker> f = stage_file_makers(kit.worked_on(mesh), mesh_path, kit, KitStage::kit);
  const FlatSet& flat = kit.flat;
  const Layout& layout = kit.layout;
  f.push_back({"pieces3d.obj", [&] { return pieces3d_obj(mesh, flat.pieces); }});
  f.push_back({"pieces.obj", [&] {
                 std::vector<std::vector<Vec2>> page_uv;
                 for (const PlacedPiece& p : layout.pieces) page_uv.push_back(p.uv);
                 return pieces_on_pages_obj(mesh, flat.pieces, page_uv);
               }});
  for (int page = 0; page < layout.pages; ++page) {
    char name[32];
    std::snprintf(name, sizeof name, "page-%02d.svg", page + 1);
    f.push_back({name, [&, page] { return page_svg(layout, page, kit.colour); }});
  }
  f.push_back({"patterns.pdf", [&] {
                 const std::vector<std::string> legend =
                     o.legend ? legend_lines(layout, flat) : std::vector<std::string>{};
                 return patterns_pdf(layout, legend, kit.colour);
               }});
  if (layout.pages > 0)
    f.push_back({"preview.png", [&] { return page_png(layout, 0, 4.0, kit.colour); }});
  // The assembled model shows what is printed on its pieces: the pages' colour as one texture.
  std::vector<char> textured(flat.pieces.pieces.size(), 0);
  for (std::size_t i = 0; i < textured.size() && i < kit.colour.size(); ++i)
    textured[i] = !kit.colour[i].image.empty();
  const std::string texture_file = kit.texture.image.empty() ? "" : "assembled-texture.png";
  f.push_back({"assembled.obj", [&] {
                 return assembled_obj(mesh, flat.pieces, "assembled.mtl", &layout, &kit.texture);
               }});
  f.push_back({"assembled.mtl", [n = flat.pieces.pieces.size(), texture_file, textured] {
                 return assembled_mtl(n, texture_file, textured);
               }});
  if (!texture_file.empty())
    f.push_back({texture_file, [&] { return encode_png(kit.texture.image); }});
  AssembledPictureOptions picture;
  picture.up_axis = mesh.up_axis;
  f.push_back({"assembled.png",
               [&, picture] { return assembled_png(flat.pieces, picture, &layout, kit.colour); }});
  // The viewer reads the pieces' part of the report as it is now (the coverage check adds to
  // the report while the files are made).
  f.push_back({"viewer.html", [&, textured, pieces_report = kit.report,
                               title = std::filesystem::path(mesh_path).filename().string()] {
                 return viewer_html(mesh, flat.pieces, layout, pieces_report, kit.texture, textured,
                                    title);
               }});
  return f;
}

}  // namespace

KitCoverage measure_coverage(const LoadedMesh& mesh, const PieceSet& pieces) {
  const auto t = Clock::now();
  const Mesh all = merged_pieces(pieces.pieces);
  const double to_input = sampled_hausdorff(all, mesh.mesh, 0.004, 0.2);
  const double to_pieces = sampled_hausdorff(mesh.mesh, all, 0.004, 0.2);
  KitCoverage c;
  c.relative = std::max(to_input, to_pieces);
  c.report = {{"hausdorff", mesh.normalization.length_to_input(c.relative)},
              {"hausdorff_relative", c.relative},
              {"pieces_to_input_relative", to_input},
              {"input_to_pieces_relative", to_pieces}};
  c.seconds = seconds_since(t);
  return c;
}

double add_coverage(nlohmann::ordered_json& report, const LoadedMesh& mesh,
                    const PieceSet& pieces) {
  KitCoverage c = measure_coverage(mesh, pieces);
  report["coverage"] = std::move(c.report);
  return c.relative;
}

namespace {

/// The print scale: the model's largest extent (of the input, normalised) as size_mm.
double mm_per_normalised_unit(const Mesh& mesh, double size_mm) {
  Vec3 lo = mesh.V.at(0), hi = lo;
  for (const Vec3& v : mesh.V)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], v[k]), hi[k] = std::max(hi[k], v[k]);
  const Vec3 ext = hi - lo;
  return size_mm / std::max({ext[0], ext[1], ext[2], 1e-300});
}

/// The mesh the stages work on: `mesh` simplified when it has more faces than
/// simplify_above (kit.working, and the parts carried onto it), else `mesh` itself.
const LoadedMesh& simplify_large_mesh(const LoadedMesh& mesh, const KitOptions& o, Kit& kit) {
  if (o.simplify_above <= 0 || static_cast<long long>(mesh.mesh.F.size()) <= o.simplify_above)
    return mesh;
  const auto t = Clock::now();
  SimplifyOptions so;
  so.target_faces = o.simplify_faces;
  so.max_error = o.simplify_error_mm / kit.mm_per_normalised;
  kit.working = simplified_loaded_mesh(mesh, o.segment.face_part, so);
  if (!o.segment.face_part.empty()) {
    std::vector<int>& part = kit.segment_options.face_part;
    part.clear();
    for (int f : kit.working->face_of) part.push_back(o.segment.face_part[f]);
  }
  kit.simplify_seconds = seconds_since(t);
  return kit.working->loaded;
}

/// The layout stage, and the colour stage where the options ask for it.
void lay_out_and_colour(const LoadedMesh& mesh, const KitOptions& o, Kit& kit, Stages& stages) {
  auto t = Clock::now();
  stages.start("layout");
  kit.layout = layout_pieces(kit.flat, kit.mm_per_normalised, o.layout);
  stages.time("layout", t);
  refuse_oversized_pieces(kit.layout);
  // The model's colour on each piece, at the print's resolution, and as one texture.
  if (o.texture) {
    t = Clock::now();
    kit.colour = colour_pieces(mesh, kit.flat.pieces, kit.layout, o.colour);
    stages.time("colour", t);
  }
}

}  // namespace

Kit make_kit(const LoadedMesh& input, const KitOptions& o) {
  Kit kit;
  Stages stages(o, kit.timings);
  CutOptions cut = o.cut;
  cut.max_strain = o.max_strain_p95;
  auto t = Clock::now();
  stages.start("segment");
  // True size: the model's largest extent prints as size_mm. From the normalised extent
  // alone, so that the pages do not depend on the input's units.
  kit.mm_per_normalised = mm_per_normalised_unit(input.mesh, o.size_mm);
  kit.mm_per_input_unit = kit.mm_per_normalised * input.normalization.scale;
  kit.segment_options = o.segment;
  const LoadedMesh& mesh = simplify_large_mesh(input, o, kit);
  if (o.last_stage >= KitStage::cut) check_triangle_budget(mesh.mesh, cut);

  // Segment: regions of one quadric each, none smaller on paper than min_region_mm2.
  kit.facts = compute_mesh_facts(mesh.mesh);
  std::vector<Moments> moments = face_moments(mesh.mesh);
  kit.segment_options.min_region_area =
      o.min_region_mm2 / (kit.mm_per_normalised * kit.mm_per_normalised);
  if (o.auto_parts && kit.segment_options.face_part.empty())
    kit.segment_options.face_part = cgal::sdf_parts(mesh.mesh);
  kit.segmentation = segment_quadrics(mesh.mesh, kit.facts, moments, kit.segment_options);
  stages.time("load_and_segment", t);
  if (o.last_stage == KitStage::segment) return kit;

  t = Clock::now();
  stages.start("seams");
  kit.seams = compute_seams(mesh.mesh, kit.facts, moments, kit.segmentation, o.seams);
  // The per-face moments (35 doubles a face) are not needed past the seams.
  std::vector<Moments>().swap(moments);
  stages.time("seams", t);
  if (o.last_stage == KitStage::seams) return kit;

  t = Clock::now();
  stages.start("cut");
  PieceSet pieces = cut_pieces(mesh.mesh, kit.segmentation, kit.seams, cut);
  stages.time("cut", t);
  if (o.last_stage == KitStage::cut) {
    kit.pieces = std::move(pieces);
    return kit;
  }

  t = Clock::now();
  stages.start("unfold");
  kit.flat = flatten_pieces(pieces, flatten_options(o, kit.mm_per_normalised));
  stages.time("unfold", t);

  // The coverage check reads only the flattened pieces and the input: it runs beside the
  // layout and the colour, which leave a core idle part of the time.
  tbb::task_group beside;
  KitCoverage coverage;
  beside.run([&] {
    check_deadline("coverage");
    coverage = measure_coverage(input, kit.flat.pieces);
  });
  try {
    lay_out_and_colour(mesh, o, kit, stages);
  } catch (...) {
    beside.wait();
    throw;
  }
  beside.wait();
  check_deadline("coverage");
  kit.texture = kit_texture(kit.layout, kit.colour);
  kit.report = kit_report(input, kit, o);
  kit.report["coverage"] = coverage.report;
  kit.timings["coverage"] = coverage.seconds;
  kit.coverage = std::move(coverage);
  return kit;
}

namespace {

/// Makes every file of `makers` side by side.
std::vector<OutputFile> make_files(const std::vector<FileMaker>& makers) {
  std::vector<OutputFile> files(makers.size());
  tbb::parallel_for(std::size_t(0), makers.size(), [&](std::size_t i) {
    files[i] = {makers[i].name, makers[i].make()};
  });
  return files;
}

/// write_kit for a kit that stopped before the flattening: the stages' files, and after the
/// cut pieces3d.obj and report.json (the pieces and their coverage).
KitWritten write_stage_files(const std::string& dir, const LoadedMesh& mesh,
                             const std::string& mesh_path, const Kit& kit, KitStage last) {
  const auto t = Clock::now();
  std::vector<FileMaker> makers = stage_file_makers(kit.worked_on(mesh), mesh_path, kit, last);
  nlohmann::ordered_json report;
  double coverage = 0;
  if (last == KitStage::cut) {
    report = pieces_report(mesh, kit.pieces);
    add_simplified_report(report, mesh, kit);
    coverage = add_coverage(report, mesh, kit.pieces);
    check_deadline("coverage");
    makers.push_back({"pieces3d.obj", [&] { return pieces3d_obj(mesh, kit.pieces); }});
    makers.push_back({"report.json", [&] { return report.dump(1) + "\n"; }});
  }
  std::vector<OutputFile> files = make_files(makers);
  write_kit_folder(dir, files);
  KitWritten out;
  for (const OutputFile& f : files) out.files.push_back(f.name);
  out.total_s = seconds_since(t);
  out.coverage = coverage;
  return out;
}

}  // namespace

KitWritten write_kit(const std::string& dir, const LoadedMesh& mesh, const std::string& mesh_path,
                     Kit& kit, const KitOptions& o, double seconds_so_far) {
  const auto t = Clock::now();
  if (o.cancelled && o.cancelled()) throw CancelledError("cancelled before write");
  if (o.last_stage != KitStage::kit) {
    KitWritten out = write_stage_files(dir, mesh, mesh_path, kit, o.last_stage);
    out.total_s += seconds_so_far;
    return out;
  }
  if (o.progress) o.progress({"write", 6, 6});
  const std::vector<FileMaker> makers = kit_file_makers(mesh, mesh_path, kit, o);
  if (!kit.coverage) {  // a kit not made by make_kit: measured here, before the files
    check_deadline("coverage");
    kit.coverage = measure_coverage(mesh, kit.flat.pieces);
    kit.report["coverage"] = kit.coverage->report;
    kit.timings["coverage"] = kit.coverage->seconds;
  }
  std::vector<OutputFile> files = make_files(makers);
  check_deadline("write");
  if (o.cancelled && o.cancelled()) throw CancelledError("cancelled while writing");
  const double coverage = kit.coverage->relative;
  kit.timings["write"] = seconds_since(t);
  KitWritten out;
  out.coverage = coverage;
  out.total_s = seconds_so_far + seconds_since(t);
  kit.timings["total"] = out.total_s;
  kit.report["timings_s"] = kit.timings;
  files.push_back({"report.json", kit.report.dump(1) + "\n"});
  for (const OutputFile& f : files) out.files.push_back(f.name);
  // The kit is checked as written, before it moves into place.
  write_kit_folder(dir, files, [&](const std::string& written) {
    out.failed_check = check_written_kit(written, mesh, kit.report);
  });
  return out;
}

}  // namespace qc
