#pragma once
// A point is named by what it simulates: the hash of its resolved scene in canonical form.
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "input/fnv1a.hpp"

namespace amoeba::sweep {

using amoeba::fnv1a64;  // enough to tell a few million scenes apart

// 16 lowercase hex digits of fnv1a64(scene.dump()); dump() sorts object keys, so two scenes
// that compare equal always get the same id whatever order their keys were written in.
std::string point_id(const nlohmann::json& scene);

}  // namespace amoeba::sweep
