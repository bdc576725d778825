#include <exception>
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/cli_progress.hpp"
#include "app/commands.hpp"
#include "core/error.hpp"
#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"
#include "core/output_paths.hpp"
#include "modelling/boolean.hpp"
#include "modelling/self_intersection.hpp"

namespace airclay::app {
namespace {

// The results keep the input's format where airclay writes it (OFF, OBJ); PLY and STL inputs give OFF
// (STL would have to triangulate the polygons).
std::string output_extension(const std::filesystem::path& input) {
  std::string ext = input.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".obj" ? ".obj" : ".off";
}

nlohmann::json describe(const Mesh& m, const std::string& file) {
  const MeshStats s = mesh_stats(m);
  nlohmann::json degrees = nlohmann::json::object();
  for (auto [degree, count] : s.face_degrees) degrees[std::to_string(degree)] = count;
  return {{"file", file},         {"vertices", s.vertices}, {"faces", s.faces},   {"face_degrees", degrees},
          {"closed", s.closed}, {"manifold", s.manifold}, {"volume", s.volume}};
}

}  // namespace

int run_boolean(const BooleanCliOptions& options) {
  static const std::pair<const char*, BooleanOp> kOps[] = {{"union", BooleanOp::Union},
                                                            {"intersection", BooleanOp::Intersection},
                                                            {"a-minus-b", BooleanOp::AMinusB},
                                                            {"b-minus-a", BooleanOp::BMinusA}};
  const bool all = options.op == "all";
  std::vector<BooleanOp> ops;
  for (const auto& [name, op] : kOps)
    if (all || options.op == name) ops.push_back(op);
  if (ops.empty())
    throw UsageError("--op must be union, intersection, a-minus-b, b-minus-a or all, not '" + options.op + "'");
  namespace fs = std::filesystem;
  const std::string ext = output_extension(options.a);
  auto output_file = [&](BooleanOp op) {
    return all ? fs::path(options.output) / (std::string(to_string(op)) + ext) : fs::path(options.output);
  };
  // --op all writes into a folder: made first, so its results' paths are checked like any output,
  // and removed again if the run writes nothing into it.
  struct FolderMade {
    fs::path folder;
    ~FolderMade() {
      std::error_code ec;
      if (!folder.empty()) fs::remove(folder, ec);  // only when still empty
    }
  } made_folder;
  const fs::path folder(options.output);
  std::error_code ec;
  if (all && !fs::exists(folder, ec) && fs::is_directory(folder.has_parent_path() ? folder.parent_path() : ".", ec) &&
      fs::create_directory(folder, ec))
    made_folder.folder = folder;
  for (BooleanOp op : ops) {
    refuse_output_over_inputs(output_file(op), {options.a, options.b});
    check_mesh_output(output_file(op));
  }
  const Mesh a = read_mesh(options.a), b = read_mesh(options.b);
  // Both inputs are checked for crossings beside the Boolean, each on a thread of its own (on two cores
  // the wait is about half their sum); a crossing found is reported before anything the Boolean threw,
  // since it explains that better, and its results are dropped.
  std::optional<SelfCrossingCheck> crossings;
  if (!options.allow_self_intersections) crossings.emplace(a, b);
  std::exception_ptr failed;
  // Runs the kernel, keeping what it threw for after the crossing check. The results are initialised
  // straight from the kernel's return (OpenMesh's meshes have no move: an assignment copies them).
  auto guarded = [&](auto compute) -> decltype(compute(nullptr)) {
    try {
      BooleanProgress progress;
      const CliProgress shown("boolean", progress.fraction);
      return compute(&progress);
    } catch (const InsideOutInput& e) {
      failed = std::make_exception_ptr(InputError((e.mesh == 0 ? options.a : options.b) + " is " + e.detail));
    } catch (const DegenerateContact& e) {
      failed = std::make_exception_ptr(InputError(options.a + " and " + options.b + ": " + e.what()));
    } catch (...) {
      failed = std::current_exception();
    }
    return {};
  };
  const BooleanResults results =
      all ? guarded([&](BooleanProgress* p) { return boolean_all(a, b, p); }) : BooleanResults();
  const Mesh single = all ? Mesh() : guarded([&](BooleanProgress* p) { return boolean(a, b, ops[0], p); });  // one assembly
  auto result = [&](BooleanOp op) -> const Mesh& { return all ? results.get(op) : single; };
  auto made = [&](BooleanOp op) { return !all || results.made(op); };
  if (crossings)
    if (const auto crossing = crossings->get())
      throw InputError((crossing->mesh == 0 ? options.a : options.b) + ": crosses itself (faces " +
                       std::to_string(crossing->faces.first) + " and " + std::to_string(crossing->faces.second) +
                       "); a Boolean of it would carry the crossing along (--allow-self-intersections to go on anyway)");
  if (failed) std::rethrow_exception(failed);
  made_folder.folder.clear();  // results are written now: the folder stays whatever comes
  nlohmann::json j{{"a", options.a}, {"b", options.b}, {"results", nlohmann::json::object()}};
  int not_made = 0;
  for (BooleanOp op : ops) {
    if (!made(op)) {  // cannot be a manifold (as CGAL reports it): the others are still written
      std::cerr << "airclay: " << to_string(op) << " of " << options.a << " and " << options.b << ": "
                << results.errors[int(op)] << '\n';
      j["results"][to_string(op)] = {{"error", results.errors[int(op)]}};
      ++not_made;
      continue;
    }
    const fs::path file = output_file(op);
    write_mesh(result(op), file);
    j["results"][to_string(op)] = describe(result(op), file.string());
  }
  if (options.json) std::cout << j.dump() << '\n';
  return not_made == 0 ? 0 : 1;
}

}  // namespace airclay::app
