#pragma once
// JSON text from outside (scene and sweep files): parsed with limits, so that no file, however
// malformed, gets further than one JsonError. Refused: invalid JSON or UTF-8, numbers beyond
// the range of a double, nesting deeper than kMaxJsonDepth (recursive dump/copy/compare would
// overflow the stack), and a key given twice in one object (nlohmann would keep the last).
#include <nlohmann/json.hpp>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace amoeba {

inline constexpr int kMaxJsonDepth = 64;
inline constexpr std::uintmax_t kMaxJsonBytes = 64u << 20;  // 64 MiB

struct JsonError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// what() is one line: "not valid JSON (parse error at line 1, ...)", "key \"L\" given twice ...".
nlohmann::json parse_json(const std::string& text);
// Throws JsonError for unreadable or oversized files too.
nlohmann::json parse_json_file(const std::filesystem::path& file);

}  // namespace amoeba
