#pragma once
/// \file quadcraft/quadcraft.h
/// quadcraft as a library: a triangle mesh file in, a papercraft kit folder out — the pieces
/// as quadric patches cut by predictable rules, unfolded at true size, laid out on pages with
/// tabs and matching labels (patterns.pdf, page-NN.svg, pieces.obj, report.json, viewer.html,
/// …; the README lists the files). This header is the whole public interface: it needs only
/// the C++20 standard library.
///
/// find_package(quadcraft CONFIG REQUIRED) and link quadcraft::core.

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace quadcraft {

/// The kit's parameters, as `quadcraft unfold` takes them (its options of the same names).
struct KitOptions {
  double size_mm = 150;      ///< the model's largest extent on paper, mm
  std::string paper = "A4";  ///< "A4", "A3", "Letter", "Legal" or "WxH" in mm
  bool landscape = false;
  double margin_mm = 10;  ///< nothing is printed closer to a paper edge, mm
  double tab_width_mm = 6;
  std::string tabs = "one";  ///< glue tabs on "one" side of each glued pair, "both" or "none"
  double gap_mm = 2;         ///< least distance between two pieces on a page, mm
  double max_stretch_p95 =
      0.02;  ///< strain |σ − 1| allowed at the 95th percentile of a piece's area
  double max_stretch_max = 0.05;  ///< and at most
  std::string method = "best";    ///< flattening: "lscm", "abf", "bff", "arap" or "best"
  bool texture = true;            ///< print the model's colour (texture, materials, vertex colours)
  double dpi = 300;               ///< of the printed colour
  double bleed_mm = 1;            ///< how far the colour runs on past a piece's outline, mm
  bool legend = false;            ///< patterns.pdf ends with a legend page
  /// Called as each stage begins: its name ("segment", "seams", "cut", "unfold", "layout",
  /// "write"), its number from 1 and the number of stages.
  std::function<void(const std::string& stage, int index, int count)> progress;
  /// Polled between stages: returning true ends the job (Error, exit_code() 6) and writes nothing.
  std::function<bool()> cancelled;
};

/// What make_kit_files made.
struct KitSummary {
  int pieces = 0;
  int pages = 0;
  double utilisation = 0;      ///< piece area over the printable area of all pages
  double largest_stretch = 0;  ///< the largest strain on paper over all pieces
  double seconds = 0;
  std::vector<std::string> files;  ///< written into the kit's folder
  /// Why the kit fails its own strict check (`quadcraft evaluate --strict`), or empty. Such a
  /// kit is written whole, to be looked at.
  std::string failed_check;
};

/// A job that could not be done: what() names the file and the problem; exit_code() is the
/// code `quadcraft` exits with for it (1 internal error, 2 bad option, 3 bad input, 4 output
/// not written, 6 time limit or cancelled).
class Error : public std::runtime_error {
 public:
  Error(const std::string& what, int exit_code) : std::runtime_error(what), exit_code_(exit_code) {}
  int exit_code() const { return exit_code_; }

 private:
  int exit_code_;
};

/// Reads the mesh file `mesh_path` (OBJ, OFF, STL, PLY, glTF/GLB and what assimp reads), makes
/// its kit and writes it into the folder `out_dir` (created or replaced as one unit).
/// \throws Error for a bad option, an unreadable or unusable mesh, a folder that cannot be
///         written, a solver failure or cancellation; nothing is written then
KitSummary make_kit_files(const std::string& mesh_path, const std::string& out_dir,
                          const KitOptions& options = {});

/// The library's version, "MAJOR.MINOR.PATCH".
std::string version();

}  // namespace quadcraft
