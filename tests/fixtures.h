#pragma once
// Analytic meshes generated in code, and small writers that put a mesh into each file format
// (test-only: the project itself reads these formats, it does not write them).

#include <string>

#include "mesh/mesh.h"

namespace qc::test {

/// A sphere of radius r as a latitude/longitude grid: `rings` latitude bands, `segments`
/// longitudes; closed, genus 0, outward oriented.
Mesh uv_sphere(double r, int rings, int segments);
/// A torus with tube radius r around a circle of radius R; closed, genus 1.
Mesh torus(double R, double r, int rings, int segments);
/// An open cylinder x² + y² = r², 0 ≤ z ≤ h, with two boundary loops.
Mesh open_cylinder(double r, double h, int rings, int segments);
/// The axis-aligned unit cube [0,1]³ with two triangles per side.
Mesh unit_cube();
/// m with every face split in four at its edges' midpoints (the new faces in its plane).
Mesh split_in_four(const Mesh& m);
/// A spur gear's blank: `teeth` trapezoid teeth between root radius 1 and tip radius 1.1,
/// extruded to height h; every side facet two triangles, the caps fans about their centres.
Mesh gear_prism(int teeth, double h);

/// What one run of the quadcraft program gave.
struct RunResult {
  int exit_code = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};
/// Runs `quadcraft ARGS` (the built program) with stdin from /dev/null.
RunResult run_cli(const std::string& args);

/// A temporary folder removed at destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
};

void write_text(const std::string& path, const std::string& text);
/// The whole file as bytes (empty when it cannot be read).
std::string slurp(const std::string& path);
void write_obj(const std::string& path, const Mesh& m);
void write_off(const std::string& path, const Mesh& m);
void write_stl_ascii(const std::string& path, const Mesh& m);
void write_stl_binary(const std::string& path, const Mesh& m);
void write_ply_ascii(const std::string& path, const Mesh& m);
void write_ply_binary(const std::string& path, const Mesh& m, bool big_endian);

/// Surface area by summing triangle areas.
double mesh_area(const Mesh& m);

}  // namespace qc::test
