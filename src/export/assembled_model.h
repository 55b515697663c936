#pragma once
/// \file assembled_model.h
/// The kit assembled: the pieces in 3D as an OBJ model with its materials (one colour per
/// piece, or the colour printed on the pieces as one texture), and a picture of it.

#include <array>
#include <string>
#include <vector>

#include "cut/cut_pieces.h"
#include "export/piece_raster.h"
#include "io/image.h"
#include "io/read_mesh.h"
#include "layout/layout.h"

namespace qc {

/// The flat colour of piece k in the assembled model (and the viewer): hues spread by the
/// golden ratio, soft saturation; sRGB in [0, 1].
std::array<double, 3> assembled_colour(std::size_t k);

/// Parameters of kit_texture.
struct KitTextureOptions {
  double dpi = 150;        ///< pixels per inch of paper in the texture, at most
  int max_side_px = 8192;  ///< the texture's longest side, pixels (lowers the dpi if needed)
};

/// The colour printed on the kit as one texture image: the pages side by side in a grid
/// (`columns` wide, page 1 at the top left), each page's pieces' colour rasters at their place,
/// grown a few pixels past them so that a bilinear lookup at a piece's edge stays on its
/// colour; white elsewhere.
struct KitTexture {
  Image image;  ///< empty when no piece has colour
  int columns = 0;
  double px_per_mm = 0;
  std::array<int, 2> page_px{0, 0};  ///< one page's width and height in the image, pixels
  std::array<double, 2> page_mm{0, 0};

  /// OBJ texture coordinates (u to the right, v up, both in [0, 1]) of the point `p` (mm, page
  /// coordinates: x right, y down, as in the SVG pages) on 0-based page `page`.
  Vec2 coordinate(int page, const Vec2& p) const;
};

/// Puts every coloured piece's raster (colour_pieces) into one texture, each pixel the mean of
/// the raster's opaque pixels whose centres fall in it.
/// \pre `colour` is empty or holds one raster per placed piece of `layout`
KitTexture kit_texture(const Layout& layout, const std::vector<PieceRaster>& colour,
                       const KitTextureOptions& options = {});

/// The pieces in 3D (input units), object and material "piece-K" per piece, to view the
/// assembled model; `mtl_name` is the MTL file it refers to. With a non-empty `texture` (of
/// this layout), each coloured piece's vertices get texture coordinates at their place on
/// the pages (`vt`, `f v/vt`), so the model shows what is printed on its pieces.
std::string assembled_obj(const LoadedMesh& mesh, const PieceSet& pieces,
                          const std::string& mtl_name, const Layout* layout = nullptr,
                          const KitTexture* texture = nullptr);

/// The materials of assembled_obj: one distinct colour per piece; with `texture_file`, the
/// pieces listed in `textured` are white (Kd 1 1 1) under that image (`map_Kd`).
std::string assembled_mtl(std::size_t pieces, const std::string& texture_file = {},
                          const std::vector<char>& textured = {});

/// Parameters of assembled_png.
struct AssembledPictureOptions {
  int size_px = 800;  ///< the picture's side, pixels (1..8192)
  int up_axis = 2;    ///< the model's axis that points up in the picture (LoadedMesh::up_axis)
};

/// A PNG picture of the assembled model: a three-quarter view from the front right and above,
/// each piece in its assembled_mtl colour or, where `colour` holds its raster (colour_pieces on
/// `layout`), the colour printed on it; shaded by a light over the viewer's shoulder.
/// \throws InternalError when size_px or up_axis is out of range
std::string assembled_png(const PieceSet& pieces, const AssembledPictureOptions& options = {},
                          const Layout* layout = nullptr,
                          const std::vector<PieceRaster>& colour = {});

}  // namespace qc
