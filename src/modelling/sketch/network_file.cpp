#include "modelling/sketch/network_file.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

#include "core/atomic_file.hpp"
#include "core/input_file.hpp"
#include "core/json_text.hpp"
#include "core/error.hpp"
#include "modelling/sketch/network_tools.hpp"

namespace airclay {
namespace {

using nlohmann::json;

glm::dvec3 read_point(const json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 3) throw InputError(where + ": a point must be [x, y, z]");
  glm::dvec3 p;
  for (int k = 0; k < 3; ++k) {
    if (!j[std::size_t(k)].is_number()) throw InputError(where + ": a coordinate is not a number");
    p[k] = j[std::size_t(k)].get<double>();
    if (!std::isfinite(p[k])) throw InputError(where + ": a coordinate is not finite");
  }
  return p;
}

std::vector<glm::dvec3> read_points(const json& j, const std::string& where) {
  if (!j.is_array() || j.size() < 2) throw InputError(where + ": \"points\" must list at least two points");
  std::vector<glm::dvec3> out;
  for (std::size_t i = 0; i < j.size(); ++i) out.push_back(read_point(j[i], where + ".points[" + std::to_string(i) + "]"));
  return out;
}

json point_json(const glm::dvec3& p) { return json::array({p.x, p.y, p.z}); }

bool read_sharp(const json& j, const std::string& where) {
  if (!j.contains("sharp")) return false;
  if (!j["sharp"].is_boolean()) throw InputError(where + ": \"sharp\" must be true or false");
  return j["sharp"].get<bool>();
}

json parse_document(const std::string& text, const std::string& where) {
  const json doc = parse_json(text, where);
  if (!doc.is_object()) throw InputError(where + ": a curve network must be a JSON object");
  return doc;
}

std::string read_text(const std::filesystem::path& path) { return read_input_file(path, "a curve network"); }

}  // namespace

namespace {

CurveNetwork parse_checked_network(const std::string& text, const std::string& where, SketchOptions options) {
  const json doc = parse_document(text, where);
  if (doc.contains("version") && doc["version"] != 1) throw InputError(where + ": unsupported curve network version " + doc["version"].dump());
  if (doc.contains("snap_mm")) {
    if (!doc["snap_mm"].is_number() || !(doc["snap_mm"].get<double>() > 0)) throw InputError(where + ": \"snap_mm\" must be a positive number");
    options.snap_mm = doc["snap_mm"].get<double>();
  }
  if (doc.contains("fit_tolerance_mm")) {
    if (!doc["fit_tolerance_mm"].is_number() || !(doc["fit_tolerance_mm"].get<double>() > 0))
      throw InputError(where + ": \"fit_tolerance_mm\" must be a positive number");
    options.fit.tolerance_mm = doc["fit_tolerance_mm"].get<double>();
  }
  CurveNetwork network;
  if (doc.contains("symmetry")) {
    const json& s = doc["symmetry"];
    if (!s.is_object()) throw InputError(where + ": \"symmetry\" must be an object with \"point\" and \"normal\"");
    SymmetryPlane plane;
    plane.point = read_point(s.value("point", json()), where + ": symmetry.point");
    plane.normal = read_point(s.value("normal", json()), where + ": symmetry.normal");
    if (glm::length(plane.normal) < 1e-12) throw InputError(where + ": the symmetry normal is zero");
    plane.normal = glm::normalize(plane.normal);
    network.set_symmetry(plane);
  }
  if (doc.contains("flipped")) {
    if (!doc["flipped"].is_boolean()) throw InputError(where + ": \"flipped\" must be true or false");
    network.set_flipped(doc["flipped"].get<bool>());
  }
  const bool has_nodes = doc.contains("nodes");
  if (has_nodes) {
    if (!doc["nodes"].is_array()) throw InputError(where + ": \"nodes\" must be a list of points");
    for (std::size_t n = 0; n < doc["nodes"].size(); ++n) network.add_node(read_point(doc["nodes"][n], where + ": nodes[" + std::to_string(n) + "]"));
  }
  if (doc.contains("node_axes")) {
    const json& axes = doc["node_axes"];
    if (!has_nodes || !axes.is_array() || axes.size() != network.nodes().size())
      throw InputError(where + ": \"node_axes\" must list an axis (or null) for each of \"nodes\"");
    for (std::size_t n = 0; n < axes.size(); ++n)
      if (!axes[n].is_null()) network.set_node_axis(int(n), read_point(axes[n], where + ": node_axes[" + std::to_string(n) + "]"));
  }
  const json curves = doc.value("curves", json::array());
  if (!curves.is_array()) throw InputError(where + ": \"curves\" must be a list");
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const std::string at = where + ": curves[" + std::to_string(c) + "]";
    if (!curves[c].is_object()) throw InputError(at + " must be an object");
    std::vector<glm::dvec3> points = read_points(curves[c].value("points", json()), at);
    const bool sharp = read_sharp(curves[c], at);
    if (has_nodes && curves[c].contains("nodes")) {
      const json& ends = curves[c]["nodes"];
      if (!ends.is_array() || ends.size() != 2 || !ends[0].is_number_integer() || !ends[1].is_number_integer())
        throw InputError(at + ": \"nodes\" must be two node indices");
      network.add_curve(ends[0].get<int>(), ends[1].get<int>(), std::move(points), sharp);
    } else {
      add_exact_curve(network, std::move(points), sharp, options.snap_mm);
    }
  }
  const json strokes = doc.value("strokes", json::array());
  if (!strokes.is_array()) throw InputError(where + ": \"strokes\" must be a list");
  for (std::size_t s = 0; s < strokes.size(); ++s) {
    const std::string at = where + ": strokes[" + std::to_string(s) + "]";
    if (!strokes[s].is_object()) throw InputError(at + " must be an object");
    const std::vector<glm::dvec3> points = read_points(strokes[s].value("points", json()), at);
    try {
      add_stroke(network, points, read_sharp(strokes[s], at), options);
    } catch (const InputError& e) {  // a stroke too long, or wound round one place: which one
      throw InputError(at + ": " + e.what());
    }
  }
  const json holes = doc.value("holes", json::array());
  if (!holes.is_array()) throw InputError(where + ": \"holes\" must be a list");
  for (std::size_t h = 0; h < holes.size(); ++h) {
    const std::string at = where + ": holes[" + std::to_string(h) + "]";
    if (holes[h].is_object()) {
      const glm::dvec3 near = read_point(holes[h].value("near", json()), at + ".near");
      try {
        network.add_hole(cycle_near(network, near, false).curve_set());
      } catch (const InputError& e) {
        throw InputError(at + ": " + e.what());
      }
    } else if (holes[h].is_array()) {
      std::vector<int> set;
      for (const json& c : holes[h]) {
        if (!c.is_number_integer()) throw InputError(at + ": a hole lists curve indices");
        set.push_back(c.get<int>());
      }
      network.add_hole(std::move(set));
    } else {
      throw InputError(at + ": a hole is a list of curves or {\"near\": [x, y, z]}");
    }
  }
  const json loops = doc.value("hole_loops", json::array());
  if (!loops.is_array()) throw InputError(where + ": \"hole_loops\" must be a list");
  for (std::size_t h = 0; h < loops.size(); ++h) {
    const std::string at = where + ": hole_loops[" + std::to_string(h) + "]";
    if (!loops[h].is_object()) throw InputError(at + " must be an object");
    try {
      cut_hole(network, read_points(loops[h].value("points", json()), at), options);
    } catch (const InputError& e) {
      throw InputError(at + ": " + e.what());
    }
  }
  const json skins = doc.value("skins", json::array());
  if (!skins.is_array()) throw InputError(where + ": \"skins\" must be a list");
  for (std::size_t s = 0; s < skins.size(); ++s) {
    const std::string at = where + ": skins[" + std::to_string(s) + "]";
    if (!skins[s].is_object()) throw InputError(at + " must be an object");
    SkinOptions skin;
    if (skins[s].contains("guide")) skin.guide = read_points(skins[s]["guide"], at + ".guide");
    if (skins[s].contains("bulge")) {
      if (!skins[s]["bulge"].is_number()) throw InputError(at + ": \"bulge\" must be a number");
      skin.bulge = skins[s]["bulge"].get<double>();
    }
    try {
      const NetworkFace a = cycle_near(network, read_point(skins[s].value("from", json()), at + ".from"));
      const NetworkFace b = cycle_near(network, read_point(skins[s].value("to", json()), at + ".to"));
      skin_loops(network, a, b, skin);
    } catch (const InputError& e) {
      throw InputError(at + ": " + e.what());
    }
  }
  return network;
}

}  // namespace

CurveNetwork parse_curve_network(const std::string& text, const std::string& where, SketchOptions options) {
  try {
    return parse_checked_network(text, where, options);
  } catch (const json::exception& e) {  // a value of a kind no check above expected: still the file's fault
    throw InputError(where + ": " + json_error_text(e));
  }
}

CurveNetwork read_curve_network(const std::filesystem::path& path, SketchOptions options) {
  return parse_curve_network(read_text(path), path.string(), options);
}

std::vector<DrawnStroke> read_drawn_strokes(const std::filesystem::path& path) {
  const json doc = parse_document(read_text(path), path.string());
  std::vector<DrawnStroke> out;
  for (const char* key : {"curves", "strokes"}) {
    const json list = doc.value(key, json::array());
    if (!list.is_array()) throw InputError(path.string() + ": \"" + key + "\" must be a list");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string at = path.string() + ": " + key + "[" + std::to_string(i) + "]";
      if (!list[i].is_object()) throw InputError(at + " must be an object");
      out.push_back({read_points(list[i].value("points", json()), at), read_sharp(list[i], at)});
    }
  }
  return out;
}

std::string curve_network_json(const CurveNetwork& network) {
  json doc;
  doc["format"] = "airclay-curves";
  doc["version"] = 1;
  doc["nodes"] = json::array();
  for (const glm::dvec3& p : network.nodes()) doc["nodes"].push_back(point_json(p));
  bool any_axis = false;
  json axes = json::array();
  for (std::size_t n = 0; n < network.nodes().size(); ++n) {
    const glm::dvec3& a = network.node_axis(int(n));
    any_axis = any_axis || glm::length(a) > 0;
    axes.push_back(glm::length(a) > 0 ? point_json(a) : json());
  }
  if (any_axis) doc["node_axes"] = axes;
  doc["curves"] = json::array();
  for (const NetworkCurve& c : network.curves()) {
    json points = json::array();
    for (const glm::dvec3& p : c.points) points.push_back(point_json(p));
    doc["curves"].push_back({{"nodes", {c.from, c.to}}, {"sharp", c.sharp}, {"points", points}});
  }
  if (!network.holes().empty()) doc["holes"] = network.holes();
  if (network.flipped()) doc["flipped"] = true;
  if (network.symmetry())
    doc["symmetry"] = {{"point", point_json(network.symmetry()->point)}, {"normal", point_json(network.symmetry()->normal)}};
  return doc.dump(1) + "\n";
}

void write_curve_network(const CurveNetwork& network, const std::filesystem::path& path) {
  write_text_atomically(path, curve_network_json(network));
}

}  // namespace airclay
