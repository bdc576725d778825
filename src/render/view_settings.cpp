#include "render/view_settings.hpp"

#include "core/error.hpp"

namespace airclay {
namespace {
const std::vector<std::string> kModeNames = {"mono",         "anaglyph-red-blue",  "anaglyph-red-cyan",
                                             "anaglyph-dubois", "side-by-side",    "side-by-side-half",
                                             "top-bottom",   "interlaced"};
}

const std::vector<std::string>& output_mode_names() { return kModeNames; }

std::string to_string(OutputMode mode) { return kModeNames[size_t(mode)]; }

OutputMode parse_output_mode(const std::string& name) {
  for (size_t i = 0; i < kModeNames.size(); ++i)
    if (kModeNames[i] == name) return OutputMode(i);
  std::string all;
  for (const auto& n : kModeNames) all += (all.empty() ? "" : "|") + n;
  throw UsageError("--stereo: unknown mode '" + name + "' (expected " + all + ")");
}

std::string to_string(Layout layout) { return layout == Layout::Single ? "single" : "ortho-cues"; }

Layout parse_layout(const std::string& name) {
  if (name == "single") return Layout::Single;
  if (name == "ortho-cues") return Layout::OrthoCues;
  throw UsageError("--layout: unknown layout '" + name + "' (expected single|ortho-cues)");
}

bool is_stereo(OutputMode mode) { return mode != OutputMode::Mono; }

nlohmann::json to_json(const ViewSettings& s) {
  const StereoSettings& st = s.stereo;
  return {{"layout", to_string(s.layout)},
          {"stereo",
           {{"mode", to_string(st.mode)},
            {"method", st.method == StereoMethod::OffAxis ? "off-axis" : "toe-in"},
            {"multiview", st.multiview},
            {"swap_eyes", st.swap_eyes},
            {"convergence_mm", st.convergence_mm},
            {"eye_separation_mm", st.eye_separation_mm},
            {"parallax_budget", st.parallax_budget},
            {"max_crossed_mm", st.max_crossed_mm}}},
          {"display",
           {{"screen_width_mm", st.setup.screen_width_mm},
            {"viewer_distance_mm", st.setup.viewer_distance_mm},
            {"interocular_mm", st.setup.interocular_mm}}}};
}

namespace {
template <class T>
void read(const nlohmann::json& j, const char* key, T& out, const std::string& where) {
  if (!j.contains(key)) return;
  try {
    out = j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw InputError(where + "." + key + ": wrong type");
  }
}
void positive(double v, const std::string& where, bool zero_ok) {
  if (!(v > 0 || (zero_ok && v == 0))) throw InputError(where + ": must be " + (zero_ok ? "0 (automatic) or " : "") + "positive");
}
}  // namespace

ViewSettings view_settings_from_json(const nlohmann::json& j, ViewSettings base, const std::string& where) {
  if (!j.is_object()) throw InputError(where + ": expected an object");
  try {
    std::string layout = to_string(base.layout);
    read(j, "layout", layout, where);
    base.layout = parse_layout(layout);
    if (j.contains("stereo")) {
      const auto& s = j["stereo"];
      const std::string w = where + ".stereo";
      std::string mode = to_string(base.stereo.mode), method = base.stereo.method == StereoMethod::OffAxis ? "off-axis" : "toe-in";
      read(s, "mode", mode, w);
      base.stereo.mode = parse_output_mode(mode);
      read(s, "method", method, w);
      if (method != "off-axis" && method != "toe-in") throw InputError(w + ".method: expected off-axis or toe-in");
      base.stereo.method = method == "off-axis" ? StereoMethod::OffAxis : StereoMethod::ToeIn;
      read(s, "multiview", base.stereo.multiview, w);
      read(s, "swap_eyes", base.stereo.swap_eyes, w);
      read(s, "convergence_mm", base.stereo.convergence_mm, w);
      read(s, "eye_separation_mm", base.stereo.eye_separation_mm, w);
      read(s, "parallax_budget", base.stereo.parallax_budget, w);
      read(s, "max_crossed_mm", base.stereo.max_crossed_mm, w);
      positive(base.stereo.convergence_mm, w + ".convergence_mm", true);
      positive(base.stereo.eye_separation_mm, w + ".eye_separation_mm", true);
      positive(base.stereo.max_crossed_mm, w + ".max_crossed_mm", true);
    }
    if (j.contains("display")) {
      const auto& d = j["display"];
      const std::string w = where + ".display";
      read(d, "screen_width_mm", base.stereo.setup.screen_width_mm, w);
      read(d, "viewer_distance_mm", base.stereo.setup.viewer_distance_mm, w);
      read(d, "interocular_mm", base.stereo.setup.interocular_mm, w);
      positive(base.stereo.setup.screen_width_mm, w + ".screen_width_mm", false);
      positive(base.stereo.setup.viewer_distance_mm, w + ".viewer_distance_mm", false);
      positive(base.stereo.setup.interocular_mm, w + ".interocular_mm", false);
    }
  } catch (const UsageError& e) {
    throw InputError(where + ": " + e.what());
  }
  return base;
}

}  // namespace airclay
