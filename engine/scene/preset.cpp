#include "scene/preset.hpp"

#include "scene/reader.hpp"

namespace amoeba {

namespace {

// Sets obj[key] unless the scene gave it.
void fill(nlohmann::json& obj, const char* key, const nlohmann::json& value) {
  if (!obj.contains(key)) obj[key] = value;
}

}  // namespace

nlohmann::json apply_preset(const nlohmann::json& scene) {
  if (!scene.is_object() || !scene.contains("preset")) return scene;
  const auto& name = scene["preset"];
  const Preset* preset = nullptr;
  for (const auto& p : presets())
    if (name.is_string() && name.get<std::string>() == p.name) preset = &p;
  if (!preset) {
    // The Reader words the rule (and the offending value) as for any other choice.
    Reader(scene, "scene").choice("preset", preset_names(), "");
    throw InputError("scene.preset: unknown preset");  // not reached: choice() throws
  }
  nlohmann::json out = scene;
  // Only objects are filled: a malformed block is left for the scene reader to name.
  if (out.contains("domain") && out["domain"].is_object()) {
    auto& d = out["domain"];
    const bool sized =
        d.contains("L") && d["L"].is_number() && out.contains("eps") && out["eps"].is_number();
    if (sized && d["L"].get<double>() > 0 && out["eps"].get<double>() > 0)
      fill(d, "N", preset_grid_size(*preset, d["L"].get<double>(), out["eps"].get<double>()));
  }
  if (!out.contains("time")) out["time"] = nlohmann::json::object();
  if (out["time"].is_object()) {
    fill(out["time"], "integrator", preset->integrator);
    fill(out["time"], "tolerance", preset->tolerance);
  }
  if (out.contains("effects") && out["effects"].is_object()) {
    auto& e = out["effects"];
    if (e.contains("diffusion") && e["diffusion"].is_object())
      fill(e["diffusion"], "scheme", preset->cytosol_scheme);
    if (e.contains("reinit") && e["reinit"].is_object())
      fill(e["reinit"], "every", preset->reinit_every);
  }
  return out;
}

}  // namespace amoeba
