#include <algorithm>
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "core/output_paths.hpp"
#include "core/error.hpp"
#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"
#include "modelling/sketch/network_file.hpp"
#include "modelling/sketch/network_surface.hpp"
#include "modelling/sketch/polyline_mesh.hpp"
#include "modelling/sketch/surface_defects.hpp"

namespace airclay::app {

int run_surface(const SurfaceCliOptions& options) {
  SurfaceOptions surface_options;
  surface_options.levels = options.levels;
  surface_options.segments = options.segments;
  surface_options.smoother = options.smoother == "coons" ? SurfaceSmoother::Coons : SurfaceSmoother::Diffusion;
  if (options.levels < 0 || options.levels > kMaxSurfaceLevels)
    throw UsageError("--levels must be 0 to " + std::to_string(kMaxSurfaceLevels) + ", not " + std::to_string(options.levels));
  if (options.segments < 2 || options.segments % 2 != 0 || options.segments > 64)
    throw UsageError("--segments must be even, 2 to 64, not " + std::to_string(options.segments));
  const std::vector<std::string> outputs{options.output, options.polyline_mesh, options.base_mesh, options.network_output};
  const char* option_names[] = {"-o", "--polyline-mesh", "--base-mesh", "--save-network"};
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    refuse_output_over_inputs(outputs[i], {options.curves}, option_names[i]);
    if (i < 3 && !outputs[i].empty()) check_mesh_output(outputs[i]);  // the meshes: a format we write
    for (std::size_t k = 0; k < i; ++k)
      if (!outputs[i].empty() && same_file(outputs[i], outputs[k]))
        throw UsageError(std::string(option_names[i]) + " " + outputs[i] + ": is also " + option_names[k] + "'s file");
  }
  const CurveNetwork network = read_curve_network(options.curves);
  SketchSurface s;
  try {
    s = surface_network(network, surface_options);
  } catch (const InputError& e) {
    throw InputError(options.curves + ": " + e.what());
  }
  // A surface that crosses itself, has a 2-sided face or misses its curves is no result: said in one
  // line, and written only when asked for.
  const std::vector<SurfaceDefect> defects = surface_defects(network, s);
  if (!defects.empty() && !options.allow_defects)
    throw InputError(options.curves + ": the surface is not sound: " + describe_defects(defects) +
                     " (nothing written; --allow-defects writes it anyway)");
  if (!defects.empty()) std::cerr << "airclay: warning: " << options.curves << ": " << describe_defects(defects) << '\n';
  write_mesh(s.surface, options.output);
  if (!options.polyline_mesh.empty()) write_mesh(polyline_mesh(network, s.faces.faces, options.segments), options.polyline_mesh);
  if (!options.base_mesh.empty()) write_mesh(s.base, options.base_mesh);
  if (!options.network_output.empty()) write_curve_network(network, options.network_output);
  if (options.json) {
    const MeshStats stats = mesh_stats(s.surface);
    nlohmann::json sides = nlohmann::json::object();
    for (const NetworkFace& f : s.faces.faces) {
      const std::string k = std::to_string(f.sides.size());
      sides[k] = sides.value(k, 0) + 1;
    }
    std::size_t sharp = 0;
    for (const NetworkCurve& c : network.curves()) sharp += c.sharp;
    const nlohmann::json out{
        {"output", options.output},
        {"vertices", stats.vertices},
        {"faces", stats.faces},
        {"closed", stats.closed},
        {"manifold", stats.manifold},
        {"volume", stats.volume},
        {"self_intersecting", std::any_of(defects.begin(), defects.end(), [](const SurfaceDefect& d) { return d.what == "surface crosses itself"; })},
        {"crease_edges", s.crease_edges},
        {"interpolation_error_mm", {{"max", s.max_interpolation_error_mm}, {"rms", s.rms_interpolation_error_mm}}},
        {"network",
         {{"nodes", network.nodes().size()},
          {"curves", network.curves().size()},
          {"sharp_curves", sharp},
          {"faces", s.faces.faces.size()},
          {"face_sides", sides},
          {"holes", network.holes().size()},
          {"dangling_curves", s.faces.dangling.size()}}}};
    nlohmann::json listed = nlohmann::json::array();
    for (const SurfaceDefect& d : defects) listed.push_back({{"what", d.what}, {"where", {d.where.x, d.where.y, d.where.z}}});
    nlohmann::json with_defects = out;
    with_defects["defects"] = listed;
    std::cout << with_defects.dump() << '\n';
  }
  return 0;
}

}  // namespace airclay::app
