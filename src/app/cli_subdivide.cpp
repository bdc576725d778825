#include <iostream>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "core/output_paths.hpp"
#include "core/error.hpp"
#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"
#include "modelling/subdivision.hpp"

namespace airclay::app {

int run_subdivide(const SubdivideCliOptions& options) {
  if (options.levels < 1 || options.levels > kMaxSubdivisionLevels)
    throw UsageError("--levels must be 1 to " + std::to_string(kMaxSubdivisionLevels) + ", not " +
                     std::to_string(options.levels));
  refuse_output_over_inputs(options.output, {options.mesh});
  const Mesh mesh = read_mesh(options.mesh);
  Mesh out;
  try {
    out = subdivide_catmull_clark(mesh, {options.levels, options.crease_angle});
  } catch (const std::invalid_argument& e) {
    throw InputError(options.mesh + ": " + e.what());
  }
  write_mesh(out, options.output);
  if (options.json) {
    const MeshStats s = mesh_stats(out);
    std::cout << nlohmann::json{{"output", options.output}, {"vertices", s.vertices}, {"faces", s.faces},
                                {"closed", s.closed}, {"manifold", s.manifold}, {"volume", s.volume}}
                     .dump()
              << '\n';
  }
  return 0;
}

}  // namespace airclay::app
