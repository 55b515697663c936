#pragma once
/// \file fit_report.h
/// What `quadcraft fit` reports about one proxy fitted to a whole mesh, in input units.

#include <string>

#include "io/read_mesh.h"
#include "quadric/proxy.h"

namespace qc {

/// One JSON object with at least the keys type, axes, center, axis_directions (canonical x, y,
/// z axes as unit vectors), fit_rms, coefficients (the ten coefficients of the surface in input
/// coordinates, qc::Quadric order, unit norm of c1..c9), plus the plane-vs-quadric decision.
/// \param region_error the thesis's E' of the proxy over the mesh (region_error), normalised
///        units²: fit_rms is its square root in input units
std::string fit_report_json(const std::string& path, const LoadedMesh& mesh, const Proxy& proxy,
                            double region_error, const ProxyOptions& options);

/// The same as aligned text lines.
std::string fit_report_text(const std::string& path, const LoadedMesh& mesh, const Proxy& proxy,
                            double region_error, const ProxyOptions& options);

/// The proxy's surface as a quadric in input coordinates (normalised coefficients).
Quadric quadric_in_input_units(const Quadric& q, const Normalization& n);

}  // namespace qc
