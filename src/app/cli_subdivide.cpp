#include <cmath>
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "core/output_paths.hpp"
#include "core/error.hpp"
#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"
#include "modelling/subdivision.hpp"

namespace airclay::app {
namespace {
constexpr double kMaxSubdividedFaces = 50e6;  // about 5 GB as an OpenMesh mesh
}  // namespace

int run_subdivide(const SubdivideCliOptions& options) {
  if (options.levels < 1 || options.levels > kMaxSubdivisionLevels)
    throw UsageError("--levels must be 1 to " + std::to_string(kMaxSubdivisionLevels) + ", not " +
                     std::to_string(options.levels));
  refuse_output_over_inputs(options.output, {options.mesh});
  check_mesh_output(options.output);
  const Mesh mesh = read_mesh(options.mesh);
  // Each level makes a face of every corner: estimated before the work, refused past the bound.
  double faces = 0;
  for (auto f : mesh.faces()) faces += double(mesh.valence(f));
  for (int level = 1; level < options.levels; ++level) faces *= 4;
  if (faces > kMaxSubdividedFaces)
    throw InputError(options.mesh + ": " + std::to_string(options.levels) + " levels would make about " +
                     std::to_string(std::llround(faces / 1e6)) + " million faces, more than the " +
                     std::to_string(std::llround(kMaxSubdividedFaces / 1e6)) + " million a result may have (try fewer levels)");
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
