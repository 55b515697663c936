#pragma once
/// \file make_kit.h
/// The whole job as one call: a loaded mesh in, a papercraft kit out (segment → seams → cut →
/// unfold → layout → colour), then its files (write_kit). The command line's `unfold`, the
/// tests and the benchmarks call these; every stage's options are inside KitOptions.

#include <array>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/errors.h"
#include "cut/cut_pieces.h"
#include "export/assembled_model.h"
#include "export/piece_raster.h"
#include "io/read_mesh.h"
#include "kit/working_mesh.h"
#include "layout/layout.h"
#include "mesh/mesh_facts.h"
#include "seams/seams.h"
#include "segment/segmentation.h"
#include "unfold/flatten_pieces.h"
#include "unfold/method.h"

namespace qc {

/// How far make_kit goes: the stage commands (`quadcraft segment|seams|cut`) stop early, and
/// write_kit then writes that stage's files only.
enum class KitStage {
  segment,  ///< regions: segments.json, segmentation.ply
  seams,    ///< and the seams: seams.json, seams.obj
  cut,      ///< and the 3D pieces: pieces3d.obj, report.json (the pieces, their coverage)
  kit,      ///< the whole kit
};

/// Where make_kit is: stage `index` of `count` (1-based) has begun.
struct KitProgress {
  const char* stage = "";  ///< "segment", "seams", "cut", "unfold", "layout", "write"
  int index = 0;
  int count = 6;
};

/// Every stage's parameters. Lengths on paper in mm; the stages' own options keep their units.
struct KitOptions {
  double size_mm = 150;         ///< the model's largest extent on paper; every piece at this scale
  double min_region_mm2 = 100;  ///< regions (and pieces left by cuts) smaller on paper are merged
  /// A mesh of more faces than simplify_above (0: never) is simplified before it is segmented
  /// (simplified_loaded_mesh), down to simplify_faces faces or until the next collapse would
  /// move the surface by more than simplify_error_mm on paper (root mean square), and every
  /// stage works on that; the coverage and `evaluate` measure the kit against the input.
  int simplify_above = 200000;
  int simplify_faces = 50000;
  double simplify_error_mm = 0.5;
  /// segment_quadrics' options; min_region_area is set from min_region_mm2 and size_mm.
  SegmentOptions segment;
  bool auto_parts = false;  ///< parts by CGAL's shape diameter function (segment.face_part unset)
  SeamOptions seams;
  /// cut_pieces' options; max_strain is set from max_strain_p95.
  CutOptions cut;
  double max_strain_p95 =
      0.02;  ///< stretch budget: strain |σ − 1| at the 95th percentile of a piece's area
  double max_strain_max = 0.05;  ///< and at most
  UnfoldMethod method = UnfoldMethod::best;
  std::string method_name = "best";  ///< as report.json's "unfold_method" gives it
  PieceSurface surface = PieceSurface::over_budget;
  double max_shape_error = 0.01;  ///< of the diagonal, for pieces bent onto developable surfaces
  /// A dart or slit that opens less than this on paper at its widest, or runs shorter, is
  /// closed where its piece flattens as well whole (FlattenOptions::close_slit_width): no
  /// scissors cut it out and no flap fits it. 0: kept.
  double close_slit_width_mm = 1.0;
  double close_slit_length_mm = 2.0;
  LayoutOptions layout;
  bool texture = true;                  ///< print the model's colour on the pieces
  PieceRasterOptions colour;            ///< dpi and bleed of the colour images
  bool legend = false;                  ///< patterns.pdf ends with a legend page
  KitStage last_stage = KitStage::kit;  ///< the last stage run (and written)
  /// Called as each stage begins (from the calling thread).
  std::function<void(const KitProgress&)> progress;
  /// Polled between stages (from the calling thread): returning true ends make_kit or
  /// write_kit with CancelledError. The stages' own loops also stop at the time limit
  /// (set_time_limit).
  std::function<bool()> cancelled;
};

/// The job was cancelled through KitOptions::cancelled.
class CancelledError : public Error {
 public:
  using Error::Error;
  ExitCode exit_code() const override { return ExitCode::time_limit; }
};

/// How closely a kit's pieces cover its input (add_coverage).
struct KitCoverage {
  nlohmann::ordered_json report;  ///< report.json's "coverage"
  double relative = 0;            ///< the Hausdorff distance relative to the diagonal
  double seconds = 0;             ///< time it took
};

/// A kit in memory: what every stage made, and the report so far (report.json without the
/// write timings, which write_kit adds).
struct Kit {
  /// The simplified copy the stages worked on (KitOptions::simplify_above), if there is one.
  std::optional<WorkingMesh> working;
  double simplify_seconds = 0;
  MeshFacts facts;
  SegmentOptions segment_options;  ///< as used (min_region_area and face_part set)
  Segmentation segmentation;
  SeamNetwork seams;
  /// The cut's pieces, kept only when the kit stops after the cut (last_stage cut); otherwise
  /// flat.pieces holds them as flattened (split where they did not fit or stretched too much).
  PieceSet pieces;
  FlatSet flat;
  Layout layout;
  std::vector<PieceRaster>
      colour;          ///< one per piece, empty when the mesh has no colour or texture is off
  KitTexture texture;  ///< the pages' colour as one texture (kit_texture)
  double mm_per_normalised = 0;  ///< the print scale
  double mm_per_input_unit = 0;
  nlohmann::ordered_json report;
  nlohmann::ordered_json timings;  ///< seconds per stage so far
  /// The coverage of make_kit's input by the flattened pieces, measured beside the layout
  /// (report["coverage"] holds it too); empty for a kit that stopped before the layout.
  std::optional<KitCoverage> coverage;

  /// The mesh the stages worked on: the simplified copy, or `input` itself.
  const LoadedMesh& worked_on(const LoadedMesh& input) const {
    return working ? working->loaded : input;
  }
};

/// Makes the kit of `mesh` (read_mesh), up to options.last_stage.
/// \throws the stages' errors (InputError for a mesh the cut cannot take (checked before the
///         segmentation when the cut is to run), SolverError, …),
///         UsageError when a piece does not fit the paper, TimeLimitError, CancelledError
Kit make_kit(const LoadedMesh& mesh, const KitOptions& options);

/// What write_kit did.
struct KitWritten {
  std::vector<std::string> files;  ///< names written into the folder
  /// Why the written kit fails its own strict check (as `evaluate --strict`), or empty. A kit
  /// that fails is still written whole, to be looked at.
  std::string failed_check;
  double total_s = 0;  ///< make_kit's stages and the writing, as report.json's timings_s.total
  /// How closely the pieces cover the input (add_coverage), relative to the diagonal; 0 for a
  /// kit that stopped before the cut.
  double coverage = 0;
};

/// Writes every file of the kit into `dir` as one unit (write_kit_folder): the segments and
/// seams, pieces.obj and pieces3d.obj, page-NN.svg, patterns.pdf, preview.png, the assembled
/// model, viewer.html and report.json (with the coverage make_kit measured; measured here for a
/// kit without it). A kit that stopped early
/// (KitOptions::last_stage) writes its stages' files (KitStage) and is not checked. `mesh_path`
/// names the input in segments.json and the viewer's title; `seconds_so_far` is the time the job
/// took before (reading, make_kit), for timings_s.total. \throws OutputError when the folder cannot
/// be written, TimeLimitError, CancelledError
KitWritten write_kit(const std::string& dir, const LoadedMesh& mesh, const std::string& mesh_path,
                     Kit& kit, const KitOptions& options, double seconds_so_far = 0);

/// report["coverage"]: how closely the pieces cover the input, as the two-sided Hausdorff
/// distance sampled every 0.004 of the diagonal (searched up to 0.2 of it). Returns it
/// relative to the diagonal.
double add_coverage(nlohmann::ordered_json& report, const LoadedMesh& mesh, const PieceSet& pieces);

/// add_coverage's figures without a report: its "coverage" object, the value it returns and
/// the seconds it took.
KitCoverage measure_coverage(const LoadedMesh& mesh, const PieceSet& pieces);

}  // namespace qc
