#pragma once
/// \file working_mesh.h
/// A large input simplified for the stages that follow reading (simplify_mesh), with its
/// colours, groups and parts carried over: what make_kit works on when the input has more
/// faces than a printed page can show (docs/simplify.md).

#include <vector>

#include "io/read_mesh.h"
#include "mesh/simplify_mesh.h"

namespace qc {

/// The input simplified, and how it stands to the input.
struct WorkingMesh {
  /// The simplified surface with the input's normalisation, counts and repairs; its faces keep
  /// their input polygon, group, material and texture coordinates, its vertices their colour.
  LoadedMesh loaded;
  /// #F of `loaded.mesh`: the input face each face was.
  std::vector<int> face_of;
  /// The largest error of a collapse made (SimplifyOptions::max_error), normalised units.
  double largest_error = 0;
  int collapses = 0;
};

/// `input` simplified by simplify_mesh with `options`. Vertices where faces of different
/// groups, materials or `face_part` labels meet, and those where the texture coordinates of
/// their corners differ (a seam of the texture), are kept, and nothing is collapsed into a
/// vertex on a texture seam, so every corner keeps the coordinates it had.
/// \pre `face_part` empty or one label per input face.
WorkingMesh simplified_loaded_mesh(const LoadedMesh& input, const std::vector<int>& face_part,
                                   const SimplifyOptions& options);

}  // namespace qc
