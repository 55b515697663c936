// quadcraft: mesh in, papercraft kit out. This file only parses the command line and wires the
// stages together; every algorithm lives in src/<stage>/.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <new>
#include <string>

#include "core/errors.h"
#include "export/fit_report.h"
#include "export/mesh_info.h"
#include "io/read_mesh.h"
#include "mesh/mesh_facts.h"
#include "quadric/moments.h"
#include "quadric/proxy.h"

namespace {

struct InfoArgs {
  std::string mesh;
  bool json = false;
};

int run_info(const InfoArgs& a) {
  const qc::LoadedMesh m = qc::read_mesh(a.mesh);
  const qc::MeshFacts facts = qc::compute_mesh_facts(m.mesh);
  const std::string out = a.json ? qc::mesh_info_json(a.mesh, m, facts)
                                 : qc::mesh_info_text(a.mesh, m, facts);
  std::fwrite(out.data(), 1, out.size(), stdout);
  return 0;
}

struct FitArgs {
  std::string mesh;
  bool json = false;
  qc::ProxyOptions proxy;
};

int run_fit(const FitArgs& a) {
  const qc::LoadedMesh m = qc::read_mesh(a.mesh);
  const std::vector<qc::Moments> moments = qc::face_moments(m.mesh);
  std::vector<int> faces(m.mesh.F.size());
  for (std::size_t f = 0; f < faces.size(); ++f) faces[f] = static_cast<int>(f);
  const qc::Proxy proxy = qc::fit_proxy(m.mesh, moments, faces, {}, a.proxy);
  const std::string out = a.json ? qc::fit_report_json(a.mesh, m, proxy, a.proxy)
                                 : qc::fit_report_text(a.mesh, m, proxy, a.proxy);
  std::fwrite(out.data(), 1, out.size(), stdout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"quadcraft: turns a triangle mesh into a papercraft kit of smooth quadric pieces"};
  app.set_version_flag("--version", std::string("quadcraft 0.1.0"));
  app.require_subcommand(1);

  InfoArgs info;
  CLI::App* info_cmd = app.add_subcommand("info", "Read, check and repair a mesh; print its facts");
  info_cmd->add_option("MESH", info.mesh, "mesh file (OBJ, OFF, STL, PLY, glTF, ...)")->required();
  info_cmd->add_flag("--json", info.json, "print one JSON object instead of text");

  FitArgs fit;
  CLI::App* fit_cmd =
      app.add_subcommand("fit", "Fit one quadric or plane to the whole mesh; print its type and frame");
  fit_cmd->add_option("MESH", fit.mesh, "mesh file")->required();
  fit_cmd->add_flag("--json", fit.json, "print one JSON object instead of text");
  fit_cmd->add_option("--delta-plane", fit.proxy.delta_plane,
                      "δ_plane: take the plane when its RMS distance is below this, as a fraction "
                      "of the bounding-box diagonal")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "quadcraft: " << e.what() << " (see quadcraft --help)\n";
    return static_cast<int>(qc::ExitCode::usage);
  }

  try {
    if (info_cmd->parsed()) return run_info(info);
    if (fit_cmd->parsed()) return run_fit(fit);
    return static_cast<int>(qc::ExitCode::usage);
  } catch (const qc::Error& e) {
    std::cerr << "quadcraft: " << e.what() << "\n";
    return static_cast<int>(e.exit_code());
  } catch (const std::bad_alloc&) {
    std::cerr << "quadcraft: out of memory\n";
    return static_cast<int>(qc::ExitCode::internal_error);
  } catch (const std::exception& e) {
    std::cerr << "quadcraft: internal error: " << e.what() << "\n";
    return static_cast<int>(qc::ExitCode::internal_error);
  }
}
