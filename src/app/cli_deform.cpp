// `airclay deform`: the selection and transform forms of the design (sphere:, plane:, indices:, sel:;
// translate:, rotate:, def:) turned into a Deformer's regions and handle motion.
#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "core/output_paths.hpp"
#include "core/deformation_files.hpp"
#include "core/error.hpp"
#include "core/mesh_checks.hpp"
#include "core/mesh_io.hpp"
#include "modelling/deformation.hpp"
#include "modelling/deformation_quality.hpp"
#include "modelling/self_intersection.hpp"
#include "modelling/vertex_selection.hpp"

namespace airclay::app {
namespace {

// "a,b,c" -> numbers; exactly `count` of them (or any of `counts`).
std::vector<double> numbers_of(const std::string& what, const std::string& text, std::initializer_list<std::size_t> counts) {
  std::vector<double> out;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) {
    char* end = nullptr;
    const double x = std::strtod(part.c_str(), &end);
    if (part.empty() || *end != '\0' || !std::isfinite(x)) throw UsageError(what + ": '" + part + "' is not a number");
    out.push_back(x);
  }
  if (std::find(counts.begin(), counts.end(), out.size()) == counts.end())
    throw UsageError(what + ": " + std::to_string(out.size()) + " numbers in '" + text + "'");
  return out;
}

std::vector<int> region(const std::string& option, const std::string& spec, const Mesh& mesh) {
  const auto colon = spec.find(':');
  const std::string kind = spec.substr(0, colon), rest = colon == std::string::npos ? "" : spec.substr(colon + 1);
  if (kind == "sphere") {
    const auto x = numbers_of(option, rest, {4});
    return select_vertices(mesh, glm::dmat4(1.0), SphereRegion{{x[0], x[1], x[2]}, x[3]});
  }
  if (kind == "plane") {
    const auto x = numbers_of(option, rest, {4});
    const glm::dvec3 n(x[0], x[1], x[2]);
    if (glm::length(n) == 0) throw UsageError(option + ": the plane's normal is zero");
    return select_vertices(mesh, glm::dmat4(1.0), PlaneRegion{n, x[3]});
  }
  if (kind == "indices") return read_vertex_indices(rest);
  if (kind == "sel") {
    const auto last = rest.rfind(':');
    if (last == std::string::npos) throw UsageError(option + ": sel:FILE:LABEL, the label is missing in '" + spec + "'");
    const std::string file = rest.substr(0, last);
    const int label = int(numbers_of(option, rest.substr(last + 1), {1})[0]);
    const std::vector<int> labels = read_vertex_labels(file);
    if (labels.size() != mesh.n_vertices())
      throw InputError(file + ": " + std::to_string(labels.size()) + " labels for a mesh of " +
                       std::to_string(mesh.n_vertices()) + " vertices");
    std::vector<int> out;
    for (std::size_t v = 0; v < labels.size(); ++v)
      if (labels[v] == label) out.push_back(int(v));
    return out;
  }
  throw UsageError(option + ": '" + spec + "' is not sphere:, plane:, indices: or sel:");
}

// A motion of the command line: its matrix and, for rotate: and translate:, its path (so --steps takes
// a 300° turn the long way, as asked; a def: matrix is taken in fractions about its region's centre).
struct CliMotion {
  glm::dmat4 matrix{1.0};
  MotionPath path;  // empty: def:
};

CliMotion motion(const std::string& option, const std::string& spec) {
  const auto colon = spec.find(':');
  const std::string kind = spec.substr(0, colon), rest = colon == std::string::npos ? "" : spec.substr(colon + 1);
  CliMotion m;
  if (kind == "translate") {
    const auto x = numbers_of(option, rest, {3});
    const glm::dvec3 shift(x[0], x[1], x[2]);
    m.path = [shift](double f) { return glm::translate(glm::dmat4(1.0), f * shift); };
  } else if (kind == "rotate") {
    const auto x = numbers_of(option, rest, {4, 7});
    const glm::dvec3 axis(x[0], x[1], x[2]), centre = x.size() == 7 ? glm::dvec3(x[4], x[5], x[6]) : glm::dvec3(0.0);
    if (glm::length(axis) == 0) throw UsageError(option + ": the rotation axis is zero");
    const double degrees = x[3];
    m.path = [=](double f) {
      return glm::translate(glm::dmat4(1.0), centre) * glm::rotate(glm::dmat4(1.0), glm::radians(f * degrees), glm::normalize(axis)) *
             glm::translate(glm::dmat4(1.0), -centre);
    };
  } else if (kind == "def") {
    m.matrix = read_handle_transform(rest);
    return m;
  } else {
    throw UsageError(option + ": '" + spec + "' is not translate:, rotate: or def:");
  }
  m.matrix = m.path(1.0);
  return m;
}

DeformationEnergy energy_of(const std::string& name) {
  if (name == "membrane") return DeformationEnergy::Membrane;
  if (name == "bending") return DeformationEnergy::Bending;
  if (name == "combined") return DeformationEnergy::Combined;
  if (name == "total") return DeformationEnergy::Total;
  if (name == "total-thesis") return DeformationEnergy::TotalThesis;
  throw UsageError("--energy must be membrane, bending, combined, total or total-thesis, not '" + name + "'");
}

double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

int run_deform(const DeformCliOptions& options) {
  if (options.constraints != "linear" && options.constraints != "detail" && options.constraints != "detail-thesis")
    throw UsageError("--constraints must be linear, detail or detail-thesis, not '" + options.constraints + "'");
  if (!(options.soft >= 0) || !std::isfinite(options.soft)) throw UsageError("--soft must be a positive number");
  if (!(options.tolerance > 0) || !std::isfinite(options.tolerance)) throw UsageError("--tolerance must be a positive number");
  if (options.max_iterations < 1 || options.max_iterations > 100000) throw UsageError("--max-iterations must be 1 to 100000");
  if (options.steps < 1 || options.steps > 1000) throw UsageError("--steps must be 1 to 1000");
  if (options.solver != "direct" && options.solver != "cg")
    throw UsageError("--solver must be direct or cg, not '" + options.solver + "'");
  DeformationOptions o;
  o.energy = energy_of(options.energy);
  o.soft_weight = options.soft;
  o.detail = options.constraints != "linear";
  o.similarity = options.constraints == "detail-thesis";
  o.tolerance = options.tolerance;
  o.max_iterations = options.max_iterations;
  o.steps = options.steps;
  o.solver = options.solver == "cg" ? DeformationSolver::ConjugateGradient : DeformationSolver::Direct;
  if (options.handles.empty() || options.handles.size() != options.transforms.size())
    throw UsageError("each --handle needs its --transform (" + std::to_string(options.handles.size()) + " handles, " +
                     std::to_string(options.transforms.size()) + " transforms)");
  std::vector<CliMotion> handle_motions;
  for (const std::string& spec : options.transforms) handle_motions.push_back(motion("--transform", spec));
  const CliMotion fixed_motion = options.fixed_transform.empty() ? CliMotion{} : motion("--fixed-transform", options.fixed_transform);
  const glm::dmat4 fixed_t = fixed_motion.matrix;
  refuse_output_over_inputs(options.output, {options.mesh});
  check_mesh_output(options.output);
  Mesh mesh = read_mesh(options.mesh);
  const std::vector<int> fixed = region("--fixed", options.fixed, mesh);
  // The handles' union, each vertex knowing whose it is; a vertex in two handles has no one motion.
  std::vector<std::vector<int>> handles;
  std::vector<int> owner(mesh.n_vertices(), -1);
  for (std::size_t k = 0; k < options.handles.size(); ++k) {
    handles.push_back(region("--handle", options.handles[k], mesh));
    for (int v : handles.back()) {
      if (v < 0 || std::size_t(v) >= owner.size()) continue;  // the Deformer names it
      if (owner[std::size_t(v)] >= 0 && owner[std::size_t(v)] != int(k))
        throw UsageError("--handle: vertex " + std::to_string(v) + " lies in handles " + std::to_string(owner[std::size_t(v)] + 1) +
                         " and " + std::to_string(k + 1) + "; handles must not overlap");
      owner[std::size_t(v)] = int(k);
    }
  }
  std::vector<int> handle;
  for (const auto& h : handles) handle.insert(handle.end(), h.begin(), h.end());
  std::sort(handle.begin(), handle.end());
  handle.erase(std::unique(handle.begin(), handle.end()), handle.end());
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Vec3> moved;
  double setup_ms = 0;
  std::size_t free_count = 0;
  DeformationReport report;
  std::vector<glm::dmat4> matrices;
  try {
    const Deformer deformer(mesh, fixed, handle, o);
    setup_ms = ms_since(t0);
    free_count = deformer.free_count();
    auto path = [&](const CliMotion& m, const std::vector<int>& region) {
      return m.path ? m.path : deformer.matrix_path(m.matrix, region);
    };
    if (handles.size() == 1) {
      moved = deformer.deform_along(path(handle_motions[0], handle), path(fixed_motion, fixed), &report);
    } else {
      Deformer::HandleMotions motions;
      for (int v : deformer.handle()) motions.group.push_back(owner[std::size_t(v)]);
      for (std::size_t k = 0; k < handles.size(); ++k) motions.paths.push_back(path(handle_motions[k], handles[k]));
      moved = deformer.deform_handles(motions, path(fixed_motion, fixed), &report);
    }
  } catch (const DeformationError& e) {
    throw InputError(options.mesh + ": " + e.what());
  }
  for (const CliMotion& m : handle_motions) matrices.push_back(m.matrix);
  const double total_ms = ms_since(t0);
  // Never a NaN written: a motion too large for doubles, or a system that broke down.
  for (const Vec3& p : moved)
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw InputError(options.mesh + ": the deformation gives no finite mesh (is the transform too large?); nothing written");
  const bool converged = !o.detail || report.last_change < o.tolerance;
  if (!converged && !options.allow_defects)
    throw InputError(options.mesh + ": the deformation did not converge in " + std::to_string(report.iterations) +
                     " alternations (last change " + std::to_string(report.last_change) + " of the size, tolerance " +
                     std::to_string(o.tolerance) + "); more --steps or --max-iterations, or --allow-defects; nothing written");
  // A result that crosses itself where the rest shape did not is no success (many turns in many steps
  // wound the elephant's legs through each other).
  const bool rest_crosses = find_self_intersection(mesh).has_value();
  Mesh result = mesh;
  for (auto v : result.vertices()) result.set_point(v, moved[std::size_t(v.idx())]);
  const auto crossing = rest_crosses ? std::nullopt : find_self_intersection(result);
  if (crossing && !options.allow_defects)
    throw InputError(options.mesh + ": the deformed mesh crosses itself (faces " + std::to_string(crossing->first) + " and " +
                     std::to_string(crossing->second) + "); fewer turns, more --steps, or --allow-defects; nothing written");
  const double volume_before = mesh_stats(mesh).volume;
  const DeformationTargets targets{fixed, handles[0], fixed_t, matrices[0]};
  DeformationQuality quality = deformation_quality(mesh, moved, &targets);
  for (std::size_t k = 1; k < handles.size(); ++k)
    for (int v : handles[k]) {
      const glm::dvec3 p = to_glm(mesh.point(Mesh::VertexHandle(v)));
      quality.handle_residual = std::max(quality.handle_residual, glm::length(glm::dvec3(matrices[k] * glm::dvec4(p, 1.0)) - to_glm(moved[std::size_t(v)])));
    }
  result.update_normals();
  write_mesh(result, options.output);
  if (options.json)
    std::cout << nlohmann::json{{"output", options.output},
                                {"energy", to_string(o.energy)},
                                {"constraints", o.soft_weight > 0 ? "soft" : "hard"},
                                {"vertices", mesh.n_vertices()},
                                {"fixed", fixed.size()},
                                {"handle", handle.size()},
                                {"handles", handles.size()},
                                {"free", free_count},
                                {"detail", o.detail},
                                {"detail_model", o.detail ? (o.similarity ? "rotations and scales" : "rotations, stretching resisted") : "none"},
                                {"steps", o.detail ? o.steps : 1},
                                {"iterations", report.iterations},
                                {"last_change", report.last_change},
                                {"tolerance", o.tolerance},
                                {"converged", converged},
                                {"crosses_itself", crossing.has_value()},
                                {"rest_crosses_itself", rest_crosses},
                                {"solver", to_string(o.solver)},
                                {"cg_iterations", report.cg_iterations},
                                {"cg_residual", report.cg_residual},
                                {"setup_ms", setup_ms},
                                {"solve_ms", total_ms - setup_ms},
                                {"fixed_residual", quality.fixed_residual},
                                {"handle_residual", quality.handle_residual},
                                {"volume_before", volume_before},
                                {"volume_after", mesh_stats(result).volume},
                                {"arap_energy", quality.arap_energy},
                                {"mean_strain", quality.mean_strain},
                                {"max_strain", quality.max_strain},
                                {"mean_dihedral_change", quality.mean_dihedral_change},
                                {"volume_ratio", quality.volume_ratio},
                                {"area_ratio", quality.area_ratio},
                                {"mean_angle_change", quality.mean_angle_change},
                                {"flipped_faces", quality.flipped_faces},
                                {"detail_residual", quality.detail_residual},
                                {"total_curvature", quality.total_curvature},
                                {"rest_total_curvature", quality.rest_total_curvature}}
                     .dump()
              << '\n';
  return 0;
}

}  // namespace airclay::app
