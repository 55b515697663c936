#include "fixtures.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "mesh/torus_mesh.h"

namespace qc::test {

Mesh uv_sphere(double r, int rings, int segments) {
  Mesh m;
  const double pi = std::numbers::pi;
  m.V.push_back({0, 0, r});  // north pole
  for (int i = 1; i < rings; ++i) {
    const double th = pi * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double ph = 2 * pi * j / segments;
      m.V.push_back(
          {r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th)});
    }
  }
  m.V.push_back({0, 0, -r});  // south pole
  const int south = static_cast<int>(m.V.size()) - 1;
  auto ring = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) m.F.push_back({0, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      m.F.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      m.F.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  for (int j = 0; j < segments; ++j)
    m.F.push_back({south, ring(rings - 1, j + 1), ring(rings - 1, j)});
  return m;
}

Mesh torus(double R, double r, int rings, int segments) {
  return torus_mesh(
      R, [r](double, double) { return r; }, rings, segments);
}

Mesh open_cylinder(double r, double h, int rings, int segments) {
  Mesh m;
  const double pi = std::numbers::pi;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double a = 2 * pi * j / segments;
      m.V.push_back({r * std::cos(a), r * std::sin(a), h * i / rings});
    }
  auto id = [&](int i, int j) { return i * segments + (j % segments); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      m.F.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
      m.F.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
    }
  return m;
}

//      7-------6
//     /|      /|      z
//    4-------5 |      |  y
//    | 3-----|-2      | /
//    |/      |/       |/
//    0-------1        +---- x
Mesh unit_cube() {
  Mesh m;
  m.V = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  m.F = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
         {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  return m;
}

Mesh gear_prism(int teeth, double h) {
  std::vector<Vec2> ring;
  for (int i = 0; i < teeth; ++i)
    for (const auto& [r, t] : {std::pair{1.0, 0.0}, {1.1, 0.3}, {1.1, 0.5}, {1.0, 0.8}}) {
      const double a = 2 * std::numbers::pi * (i + t) / teeth;
      ring.push_back({r * std::cos(a), r * std::sin(a)});
    }
  const int n = static_cast<int>(ring.size());
  Mesh m;
  for (const double z : {0.0, h})
    for (const Vec2& q : ring) m.V.push_back({q[0], q[1], z});
  m.V.push_back({0, 0, 0}), m.V.push_back({0, 0, h});
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    m.F.push_back({i, j, n + j}), m.F.push_back({i, n + j, n + i});
    m.F.push_back({2 * n, j, i}), m.F.push_back({2 * n + 1, n + i, n + j});
  }
  return m;
}

TempDir::TempDir() {
  std::string tmpl = (std::filesystem::temp_directory_path() / "qc_test_XXXXXX").string();
  if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
  dir_ = tmpl;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

namespace {
std::string num(double d) {
  std::ostringstream o;
  o.precision(17);
  o << d;
  return o.str();
}
template <class T>
void put(std::string& s, T v, bool big) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  s.append(b, sizeof(T));
}
}  // namespace

void write_obj(const std::string& path, const Mesh& m) {
  std::string s = "# test mesh\n";
  for (const Vec3& p : m.V) s += "v " + num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + "\n";
  for (const Tri& t : m.F)
    s += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " +
         std::to_string(t[2] + 1) + "\n";
  write_text(path, s);
}

void write_off(const std::string& path, const Mesh& m) {
  std::string s = "OFF\n" + std::to_string(m.V.size()) + " " + std::to_string(m.F.size()) + " 0\n";
  for (const Vec3& p : m.V) s += num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + "\n";
  for (const Tri& t : m.F)
    s += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) +
         "\n";
  write_text(path, s);
}

void write_stl_ascii(const std::string& path, const Mesh& m) {
  std::string s = "solid test\n";
  for (const Tri& t : m.F) {
    s += "  facet normal 0 0 0\n    outer loop\n";
    for (int v : t)
      s += "      vertex " + num(m.V[v][0]) + " " + num(m.V[v][1]) + " " + num(m.V[v][2]) + "\n";
    s += "    endloop\n  endfacet\n";
  }
  s += "endsolid test\n";
  write_text(path, s);
}

void write_stl_binary(const std::string& path, const Mesh& m) {
  std::string s(80, ' ');
  s.replace(0, 11, "solid quirk");  // many exporters start binary files with "solid"
  put<std::uint32_t>(s, static_cast<std::uint32_t>(m.F.size()), false);
  for (const Tri& t : m.F) {
    for (int k = 0; k < 3; ++k) put<float>(s, 0.f, false);
    for (int v : t)
      for (int k = 0; k < 3; ++k) put<float>(s, static_cast<float>(m.V[v][k]), false);
    put<std::uint16_t>(s, 0, false);
  }
  write_text(path, s);
}

void write_ply_ascii(const std::string& path, const Mesh& m) {
  std::string s =
      "ply\nformat ascii 1.0\ncomment test\nelement vertex " + std::to_string(m.V.size()) +
      "\nproperty double x\nproperty double y\nproperty double z\nproperty uchar red\n"
      "element face " +
      std::to_string(m.F.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Vec3& p : m.V) s += num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + " 255\n";
  for (const Tri& t : m.F)
    s += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) +
         "\n";
  write_text(path, s);
}

void write_ply_binary(const std::string& path, const Mesh& m, bool big) {
  std::string s = std::string("ply\nformat ") +
                  (big ? "binary_big_endian" : "binary_little_endian") + " 1.0\nelement vertex " +
                  std::to_string(m.V.size()) +
                  "\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\n"
                  "element face " +
                  std::to_string(m.F.size()) +
                  "\nproperty list uchar uint vertex_indices\nproperty ushort flags\nend_header\n";
  for (const Vec3& p : m.V) {
    for (int k = 0; k < 3; ++k) put<float>(s, static_cast<float>(p[k]), big);
    put<float>(s, 1.f, big);
  }
  for (const Tri& t : m.F) {
    put<std::uint8_t>(s, 3, big);
    for (int v : t) put<std::uint32_t>(s, static_cast<std::uint32_t>(v), big);
    put<std::uint16_t>(s, 7, big);
  }
  write_text(path, s);
}

double mesh_area(const Mesh& m) {
  double a = 0;
  for (const Tri& t : m.F) a += 0.5 * norm(cross(m.V[t[1]] - m.V[t[0]], m.V[t[2]] - m.V[t[0]]));
  return a;
}

RunResult run_cli(const std::string& args) {
  TempDir dir;
  const std::string err_path = dir.path("stderr");
  const std::string cmd = std::string(QC_CLI_PATH) + " " + args + " 2>" + err_path + " </dev/null";
  RunResult r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  FILE* e = std::fopen(err_path.c_str(), "rb");
  if (e) {
    while ((n = std::fread(buf.data(), 1, buf.size(), e)) > 0) r.err.append(buf.data(), n);
    std::fclose(e);
  }
  return r;
}

Mesh split_in_four(const Mesh& m) {
  Mesh out{m.V, {}};
  std::map<std::pair<int, int>, int> mid;
  auto midpoint = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    auto [it, added] = mid.try_emplace(key, static_cast<int>(out.V.size()));
    if (added) out.V.push_back(0.5 * (m.V[a] + m.V[b]));
    return it->second;
  };
  for (const Tri& t : m.F) {
    const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
    out.F.push_back({t[0], ab, ca});
    out.F.push_back({ab, t[1], bc});
    out.F.push_back({ca, bc, t[2]});
    out.F.push_back({ab, bc, ca});
  }
  return out;
}

}  // namespace qc::test
