// The public library interface (include/quadcraft/quadcraft.h) over the pipeline's own types.
#include "quadcraft/quadcraft.h"

#include <chrono>
#include <exception>

#include "core/errors.h"
#include "export/kit_folder.h"
#include "io/read_mesh.h"
#include "kit/make_kit.h"

namespace quadcraft {
namespace {

/// The pipeline's options from the public ones. \throws qc::UsageError for a name out of range
qc::KitOptions pipeline_options(const KitOptions& in) {
  qc::KitOptions o;
  o.size_mm = in.size_mm;
  if (!(in.size_mm > 0)) throw qc::UsageError("size_mm must be positive");
  const auto paper = qc::parse_paper(in.paper);
  if (!paper)
    throw qc::UsageError("paper '" + in.paper + "': expected A4, A3, Letter, Legal or WxH in mm");
  o.layout.paper = *paper;
  o.layout.paper.margin_mm = in.margin_mm;
  o.layout.landscape = in.landscape;
  o.layout.tab_width_mm = in.tab_width_mm;
  o.layout.gap_mm = in.gap_mm;
  const auto tabs = qc::parse_tab_mode(in.tabs);
  if (!tabs) throw qc::UsageError("tabs '" + in.tabs + "': expected one, both or none");
  o.layout.tabs = *tabs;
  const auto area = qc::printable_area(o.layout);
  if (area[0] < 20 || area[1] < 20)
    throw qc::UsageError("the margin leaves less than 20 mm of the paper to print on");
  if (!(in.max_stretch_p95 > 0 && in.max_stretch_max >= in.max_stretch_p95))
    throw qc::UsageError("the stretch budget needs 0 < max_stretch_p95 <= max_stretch_max");
  o.max_strain_p95 = in.max_stretch_p95;
  o.max_strain_max = in.max_stretch_max;
  const auto method = qc::parse_unfold_method(in.method);
  if (!method)
    throw qc::UsageError("method '" + in.method + "': expected lscm, abf, bff, arap or best");
  o.method = *method;
  o.method_name = in.method;
  o.texture = in.texture;
  o.colour.dpi = in.dpi;
  o.colour.bleed_mm = in.bleed_mm;
  o.legend = in.legend;
  if (in.progress)
    o.progress = [f = in.progress](const qc::KitProgress& p) { f(p.stage, p.index, p.count); };
  o.cancelled = in.cancelled;
  return o;
}

}  // namespace

KitSummary make_kit_files(const std::string& mesh_path, const std::string& out_dir,
                          const KitOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    qc::KitOptions o = pipeline_options(options);
    qc::check_output_spares_input(out_dir, mesh_path);
    const qc::LoadedMesh mesh = qc::read_mesh(mesh_path);
    qc::Kit kit = qc::make_kit(mesh, o);
    const double so_far =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const qc::KitWritten w = qc::write_kit(out_dir, mesh, mesh_path, kit, o, so_far);
    KitSummary s;
    s.pieces = static_cast<int>(kit.flat.pieces.pieces.size());
    s.pages = kit.layout.pages;
    s.utilisation = kit.layout.utilisation;
    for (const qc::FlatPiece& f : kit.flat.flat)
      s.largest_stretch = std::max(s.largest_stretch, f.quality.strain_max);
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    s.files = w.files;
    s.failed_check = w.failed_check;
    return s;
  } catch (const qc::Error& e) {
    throw Error(e.what(), static_cast<int>(e.exit_code()));
  } catch (const std::bad_alloc&) {
    throw Error("out of memory", static_cast<int>(qc::ExitCode::internal_error));
  }
}

std::string version() { return QC_VERSION; }

}  // namespace quadcraft
