#pragma once
// Typed, path-aware access to a JSON object: every failure names the key path and the rule in
// one line (e.g. "scene.species.a.D: must be > 0, got -1"). A Reader records the keys it was
// asked for, so finish() can reject unknown keys, and writes every value it returns (defaults
// included) into an optional `resolved` object: the fully resolved scene that a run stores.
// Given the block's declaration (scene/options.hpp), the read_* methods take type, range and
// default from it, so each rule is written once.
#include <nlohmann/json.hpp>

#include <functional>
#include <initializer_list>
#include <utility>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "input/input_error.hpp"
#include "scene/options.hpp"

namespace amoeba {

class Reader {
 public:
  Reader(const nlohmann::json& object, std::string path, nlohmann::json* resolved = nullptr,
         const Block* declaration = nullptr);

  const std::string& path() const { return path_; }
  std::string child_path(const std::string& key) const { return path_ + "." + key; }
  bool has(const std::string& key) const;

  // Numbers; `min`/`max` are inclusive unless the *_exclusive flag says otherwise.
  double number(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  double positive(const std::string& key) const;  // > 0
  double positive(const std::string& key, double fallback) const;
  double non_negative(const std::string& key, double fallback) const;  // >= 0
  double in_range(const std::string& key, double lo, double hi, double fallback) const;
  int integer(const std::string& key, int lo, int hi) const;
  int integer(const std::string& key, int lo, int hi, int fallback) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string string(const std::string& key) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  std::string choice(const std::string& key, const std::vector<std::string>& allowed,
                     const std::string& fallback) const;
  std::vector<double> numbers(const std::string& key, std::size_t count) const;
  // Declared options: type, range and default from the declaration; `derived` is the default
  // of an option whose default depends on other values (its doc says how).
  double read_number(const std::string& key) const;
  double read_number(const std::string& key, double derived) const;
  int read_integer(const std::string& key) const;
  bool read_boolean(const std::string& key) const;
  std::string read_string(const std::string& key) const;
  std::string read_choice(const std::string& key) const;
  std::vector<std::string> read_subset(const std::string& key) const;

  Reader object(const std::string& key) const;  // required sub-object
  std::optional<Reader> optional_object(const std::string& key) const;
  const nlohmann::json& raw(const std::string& key) const;  // required, any type

  // Overrides what the resolved scene records for `key` (e.g. a path made absolute).
  void set_resolved(const std::string& key, const nlohmann::json& value) const {
    if (resolved_) (*resolved_)[key] = value;
  }
  // Rejects every key not asked for; call once all keys were read.
  void finish() const;
  [[noreturn]] void fail(const std::string& key, const std::string& rule) const;

 private:
  const nlohmann::json& get(const std::string& key, const char* type) const;
  template <class T>
  T record(const std::string& key, T value) const {
    if (resolved_) (*resolved_)[key] = value;
    return value;
  }
  const Option& declared(const std::string& key) const;
  double read_number(const Option& o, std::optional<double> fallback) const;
  // value, if the declaration's multiple_of allows it (within round-off); else fails.
  double multiple(const Option& o, double value) const;
  // d, if it lies within the bounds; else fails naming them ("must be in (0, 1e+07], got 0").
  double bounded(const std::string& key, double d, std::optional<double> lo, bool lo_exclusive,
                 std::optional<double> hi) const;
  const nlohmann::json* object_;
  nlohmann::json* resolved_;
  const Block* declaration_;
  std::string path_;
  mutable std::set<std::string> seen_;
};

// Reads declared numbers into the members of `target` they are bound to (key -> field), so a
// struct of plain parameters is filled from its block in one statement.
template <class T>
void read_numbers(const Reader& r, T& target,
                  std::initializer_list<std::pair<const char*, double T::*>> fields) {
  for (const auto& [key, member] : fields) target.*member = r.read_number(key);
}

}  // namespace amoeba
