#pragma once
/// \file read_mesh.h
/// The front door of the pipeline: read any mesh file, repair it, normalise it.

#include <string>
#include <vector>

#include "io/repair.h"
#include "io/surface_colour.h"
#include "mesh/mesh.h"

namespace qc {

/// The similarity that maps input coordinates to the normalised frame every stage works in:
/// p_normalised = (p_input − center) · scale, with scale = 1 / (input bbox diagonal).
struct Normalization {
  Vec3 center{0, 0, 0};  ///< input units
  double scale = 1.0;    ///< 1 / input units

  Vec3 to_normalized(const Vec3& p) const { return scale * (p - center); }
  Vec3 to_input(const Vec3& p) const { return (1.0 / scale) * p + center; }
  double length_to_input(double l) const { return l / scale; }
  double area_to_input(double a) const { return a / (scale * scale); }
};

/// Moves and scales a mesh in place so that its bounding-box centre is the origin and its
/// bounding-box diagonal is 1; returns the transform.
/// \throw qc::InputError when the mesh is empty or its bounding box has zero or infinite size
Normalization normalize_mesh(Mesh& mesh);

/// What a mesh file held before repair.
struct InputCounts {
  std::string format;      ///< "obj", "off", "stl", "ply", or "assimp:<ext>"
  long long points = 0;    ///< vertices (points) stored in the file
  long long polygons = 0;  ///< faces stored in the file (any polygon size)
};

/// A mesh ready for the pipeline.
struct LoadedMesh {
  Mesh mesh;  ///< clean triangle mesh, in the normalised frame (bbox diagonal 1)
  Normalization normalization;
  InputCounts input;
  RepairReport repairs;
  std::vector<int> face_polygon;         ///< #F index of the input polygon of each face
  std::vector<int> face_group;           ///< #F group of each face, empty if the file has none
  std::vector<std::string> group_names;  ///< names of the groups (OBJ g/o, assimp meshes)
  /// The file's colours on `mesh`'s vertices and faces (empty when it has none), and what of
  /// them could not be read (warnings naming the file).
  SurfaceColour colour;
  /// The input axis that points up by its format's convention (0 x, 1 y, 2 z): y for OBJ, glTF
  /// and most formats read through assimp, z for STL, PLY, OFF and 3DS (up_axis_of_format).
  int up_axis = 2;
};

/// The axis a format's files put up: 1 (y) for "obj" and "assimp:EXT" except 3ds and blend,
/// 2 (z) otherwise. `format` as in InputCounts::format.
int up_axis_of_format(const std::string& format);

/// Reads a mesh file of any supported format, triangulates, repairs and normalises it.
///
/// OBJ, OFF, STL (ASCII/binary) and PLY (ASCII/binary) are read by our own readers, which give
/// line numbers in their errors; every other format assimp supports (glTF/GLB, 3DS, DAE, FBX, ...)
/// goes through assimp. The format is chosen by the file extension, or by the first bytes when
/// the extension is missing or unknown.
/// \throw qc::InputError "PATH: problem" (or "PATH:LINE: problem") when the file is missing, is a
///        directory or not a regular file, cannot be read, has an unknown format, is malformed,
///        has non-finite coordinates or out-of-range indices, has no faces, or has none left after
///        repair, or when all its points coincide.
LoadedMesh read_mesh(const std::string& path);

}  // namespace qc
