#pragma once
/// \file surface_colour.h
/// The colour a mesh file gives its surface: per-vertex colours, or materials (a diffuse colour
/// and a texture image) with texture coordinates per face corner.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/types.h"
#include "io/image.h"
#include "mesh/mesh.h"

namespace qc {

/// A material as the file names it: its diffuse colour (OBJ/MTL `Kd`, glTF base colour factor)
/// and the texture that multiplies it (`map_Kd`, base colour texture), if any could be read.
struct SurfaceMaterial {
  std::string name;
  std::array<double, 3> diffuse{1, 1, 1};  ///< RGB in [0, 1]
  std::string texture_name;                ///< the file (or "embedded texture N") it names, if any
  Image texture;                           ///< empty when there is none or it could not be read
};

/// Colour over the faces of a loaded mesh (LoadedMesh::mesh, same vertex and face indices).
struct SurfaceColour {
  std::vector<std::array<float, 3>> vertex;  ///< #V RGB in [0, 1], or empty
  /// #F texture coordinates of each corner (u right, v up; NaN where the corner has none), or
  /// empty when the file has none.
  std::vector<std::array<Vec2, 3>> face_uv;
  std::vector<int> face_material;  ///< #F index into `materials`, −1 for none; or empty
  std::vector<SurfaceMaterial> materials;
  /// What could not be read (a missing texture, an unknown material), one line each, naming the
  /// file; the mesh is used without it.
  std::vector<std::string> warnings;

  /// Whether the surface has any colour at all.
  bool any() const { return !vertex.empty() || !face_material.empty(); }

  /// The colour at a point of face f of `mesh` (the mesh this colours) with barycentric
  /// coordinates b (summing to 1, in the order of the face's corners): the
  /// texture at the interpolated texture coordinates (bilinear) times the material's diffuse
  /// colour; the diffuse colour alone without a texture or coordinates; else the interpolated
  /// vertex colours; nothing when the face has no colour. RGB in [0, 1].
  std::optional<std::array<double, 3>> colour_at(const Mesh& mesh, int f, const Vec3& b) const;
};

}  // namespace qc
