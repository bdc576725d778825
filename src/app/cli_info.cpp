#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"

namespace airclay::app {

int run_info(const InfoOptions& options) {
  const Mesh mesh = read_mesh(options.mesh);
  const MeshStats s = mesh_stats(mesh);
  nlohmann::json degrees = nlohmann::json::object();
  for (auto [degree, count] : s.face_degrees) degrees[std::to_string(degree)] = count;
  if (options.json) {
    nlohmann::json j;
    j["file"] = options.mesh;
    j["vertices"] = s.vertices;
    j["edges"] = s.edges;
    j["faces"] = s.faces;
    j["face_degrees"] = degrees;
    j["boundary_loops"] = s.boundary_loops;
    j["components"] = s.components;
    j["manifold"] = s.manifold;
    j["closed"] = s.closed;
    j["volume"] = s.volume;
    j["area"] = s.area;
    j["euler_characteristic"] = s.euler_characteristic;
    j["genus"] = s.genus;
    j["bbox"] = {{"min", {s.bbox.min[0], s.bbox.min[1], s.bbox.min[2]}},
                 {"max", {s.bbox.max[0], s.bbox.max[1], s.bbox.max[2]}}};
    std::cout << j.dump() << '\n';
    return 0;
  }
  std::cout << options.mesh << "\n"
            << "  vertices        " << s.vertices << "\n"
            << "  edges           " << s.edges << "\n"
            << "  faces           " << s.faces << "  (by degree:";
  for (auto [degree, count] : s.face_degrees) std::cout << " " << degree << ":" << count;
  std::cout << ")\n"
            << "  boundary loops  " << s.boundary_loops << "\n"
            << "  components      " << s.components << "\n"
            << "  manifold        " << (s.manifold ? "yes" : "no") << "\n"
            << "  closed          " << (s.closed ? "yes" : "no") << "\n"
            << std::setprecision(8) << "  volume          " << s.volume << " mm^3\n"
            << "  area            " << s.area << " mm^2\n"
            << "  euler char.     " << s.euler_characteristic << "\n"
            << "  genus           " << s.genus << "\n"
            << "  bbox            [" << s.bbox.min[0] << ", " << s.bbox.min[1] << ", " << s.bbox.min[2] << "] .. ["
            << s.bbox.max[0] << ", " << s.bbox.max[1] << ", " << s.bbox.max[2] << "]\n";
  return 0;
}

}  // namespace airclay::app
