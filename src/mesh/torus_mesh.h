#pragma once
/// \file torus_mesh.h
/// A torus sampled on a grid of its two angles: the closed surface of genus 1 that tests and
/// benchmarks generate (a smooth one, or one with bumps on its tube).

#include <functional>

#include "mesh/mesh.h"

namespace qc {

/// A torus around the z axis: the tube's centre circle has radius `centre_radius`, and the tube
/// radius `tube(u, v)` at angle u around the axis and v around the tube (both in [0, 2π)).
/// rings × segments vertices (vertex i · segments + j at u = 2π i / rings, v = 2π j / segments)
/// and 2 · rings · segments counter-clockwise triangles, two per grid cell; closed, genus 1.
/// \pre rings ≥ 3, segments ≥ 3, and tube(u, v) < centre_radius (the surface does not meet
///      itself); any length unit.
Mesh torus_mesh(double centre_radius, const std::function<double(double, double)>& tube, int rings,
                int segments);

}  // namespace qc
