#pragma once
/// \file piece_raster.h
/// A piece's colour as printed: an image of its paper, every pixel the colour of the model's
/// surface at the point of the piece it covers.

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "cut/cut_pieces.h"
#include "io/image.h"
#include "io/read_mesh.h"
#include "layout/layout.h"
#include "mesh/mesh.h"

namespace qc {

class TriangleGrid;

/// The colour of a loaded mesh's surface near any point: the point of the input surface nearest
/// to it (exact point–triangle distances over a uniform grid), its face's colour there
/// (SurfaceColour::colour_at). Built once per mesh; queries are const and thread-safe.
class SurfaceColourSampler {
 public:
  /// \param mesh the loaded mesh (normalised frame), kept by reference: it must outlive this
  explicit SurfaceColourSampler(const LoadedMesh& mesh);
  ~SurfaceColourSampler();
  SurfaceColourSampler(const SurfaceColourSampler&) = delete;
  SurfaceColourSampler& operator=(const SurfaceColourSampler&) = delete;

  /// Whether the mesh has any colour to give.
  bool any() const { return mesh_.colour.any(); }
  /// RGB in [0, 1] at the surface point nearest p (normalised frame); nothing when that face
  /// has no colour, or no face lies within the mesh's diagonal (1) of p.
  std::optional<std::array<double, 3>> colour_near(const Vec3& p) const;

 private:
  const LoadedMesh& mesh_;
  std::unique_ptr<TriangleGrid> grid_;
  double first_radius_ = 0;
};

/// Parameters of rasterise_piece.
struct PieceRasterOptions {
  double dpi = 300;     ///< pixels per inch on paper
  double bleed_mm = 1;  ///< how far the colour runs on past the piece's outline, mm
};

/// An image of one piece on paper: pixel (i, j) (column i from the left, row j from the top of
/// the image) is centred at origin + ((i + 0.5) s, (j + 0.5) s) in the coordinates of `uv`,
/// s = 25.4 / dpi mm. Pixels outside the piece and its bleed are transparent.
struct PieceRaster {
  Image image;
  Vec2 origin{0, 0};    ///< corner of pixel (0, 0), in uv's coordinates (mm)
  double pixel_mm = 0;  ///< s
  int coloured = 0;     ///< pixels inside the piece that took a colour
};

/// The piece `mesh` (3D, the loaded mesh's normalised frame) laid out at `uv` (#V, mm, any
/// orientation) as an image: each pixel centre inside a triangle takes the colour of the model
/// at the 3D point of the piece there (barycentric on the triangle, then colour_near); pixels
/// within bleed_mm outside the outline take the colour of the nearest coloured pixel. Empty
/// image when the sampler has no colour.
/// \throws InputError when the image would exceed 16384 pixels on a side (dpi too high)
PieceRaster rasterise_piece(const Mesh& mesh, const std::vector<Vec2>& uv,
                            const SurfaceColourSampler& colour,
                            const PieceRasterOptions& options = {});

/// Every placed piece's raster (rasterise_piece on its page positions, PlacedPiece::uv), in
/// parallel; empty when the mesh has no colour.
std::vector<PieceRaster> colour_pieces(const LoadedMesh& mesh, const PieceSet& pieces,
                                       const Layout& layout,
                                       const PieceRasterOptions& options = {});

}  // namespace qc
