#pragma once
// What a scene may hold, declared once (scene/options.hpp): every section's options, and under
// `effects` each registered effect's own declaration. load_scene() reads through it,
// `amoeba schema` prints it as JSON Schema (committed as schemas/scene.schema.json, which a test
// keeps equal), and README's effect table is made from the effects' part.
#include <nlohmann/json.hpp>

#include <memory>
#include <string>

#include "scene/options.hpp"

namespace amoeba {

// The top level of a scene. Adding a top-level key is one declaration here (and its reader).
std::shared_ptr<const Block> scene_options();

// The JSON Schema (draft 2020-12) of a scene.
nlohmann::json scene_schema();

// README's effect table (Markdown): one row per registered effect, in registry order.
std::string effects_table();

}  // namespace amoeba
