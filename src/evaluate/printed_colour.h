#pragma once
/// \file printed_colour.h
/// Whether a kit's pages show the model's colour where it belongs: the images of the page
/// SVGs' `colour` group, read back from the files, against the input mesh's colour at the same
/// points of the surface.

#include <string>
#include <vector>

#include "core/types.h"
#include "io/read_mesh.h"

namespace qc {

/// A point of a piece: where it is printed and where it lies on the model.
struct PrintedPoint {
  int page = -1;        ///< 0-based
  Vec2 at_mm{0, 0};     ///< on the page (SVG user units: mm, y down)
  Vec3 point{0, 0, 0};  ///< on the model, input units
};

/// What measure_printed_colour finds.
struct PrintedColour {
  bool input_has_colour = false;
  int images = 0;     ///< images in the pages' `colour` groups
  int samples = 0;    ///< points given whose model point has a colour
  int uncovered = 0;  ///< of those, points no image covers with an opaque pixel
  /// Over the covered samples: the largest channel difference (0–255) between the printed
  /// pixel and the model's colour at the nearest surface point.
  double within_30 = 0;  ///< share with every channel within 30/255
  double median_error = 0;
  double p95_error = 0;
};

/// Reads the `<image>` elements (embedded PNG, x, y, width, height in mm) of the `colour`
/// group of DIR/page-01.svg … page-PP.svg and compares each point's printed pixel (the last
/// image on its page that covers it with an opaque pixel) with the input's colour at the
/// surface point nearest `point`. Pages without the group count as uncoloured.
/// \throws InputError naming the file when an image cannot be decoded
PrintedColour measure_printed_colour(const std::string& dir, int pages,
                                     const std::vector<PrintedPoint>& points,
                                     const LoadedMesh& input);

}  // namespace qc
