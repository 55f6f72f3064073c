#pragma once
// Named accuracy presets: "preset": "fast" | "default" | "accurate" in a scene chooses the
// numerical settings of a motile run in one word. A preset fills settings the scene leaves out;
// a setting the scene gives explicitly wins. Their error and cost are measured by the accuracy
// study (`amoeba bench accuracy`, results/accuracy-cost.md): `default` (eps/h = 4) keeps all 14
// validation classes, eps/h = 3 loses a border point.
#include <nlohmann/json.hpp>

#include "scene/preset_table.hpp"

namespace amoeba {

// The scene with its preset's settings filled in where the scene leaves them out (unchanged
// without a "preset" key). Throws InputError naming scene.preset for an unknown name.
nlohmann::json apply_preset(const nlohmann::json& scene);

}  // namespace amoeba
