#include "input/json_parse.hpp"

#include <fstream>
#include <set>
#include <vector>

#include "input/one_line.hpp"

namespace amoeba {
namespace {

using nlohmann::json;

// "[json.exception.parse_error.101] parse error at ..." -> "parse error at ...".
std::string without_prefix(const std::string& what) {
  const auto close = what.find("] ");
  return what.rfind("[json.exception.", 0) == 0 && close != std::string::npos
             ? what.substr(close + 2)
             : what;
}

}  // namespace

json parse_json(const std::string& text) {
  std::vector<std::set<std::string>> keys;  // one set per open object
  const auto check = [&](int depth, json::parse_event_t event, json& parsed) {
    if (depth > kMaxJsonDepth)
      throw JsonError("JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    switch (event) {
      case json::parse_event_t::object_start:
        keys.emplace_back();
        break;
      case json::parse_event_t::object_end:
        keys.pop_back();
        break;
      case json::parse_event_t::key: {
        const auto& key = parsed.get_ref<const std::string&>();
        if (!keys.back().insert(key).second)
          throw JsonError("key \"" + key + "\" given twice in one object");
        break;
      }
      default:
        break;
    }
    return true;
  };
  try {
    return json::parse(text, check);
  } catch (const JsonError& e) {
    throw JsonError(one_line(e.what()));
  } catch (const json::exception& e) {
    throw JsonError(one_line("not valid JSON (" + without_prefix(e.what()) + ")"));
  }
}

json parse_json_file(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw JsonError("is a directory");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw JsonError("cannot open file");
  // Bounded read: a scene or sweep is kilobytes, a multi-gigabyte file is a mistake.
  std::string text;
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxJsonBytes)
      throw JsonError("larger than " + std::to_string(kMaxJsonBytes >> 20) + " MiB");
  }
  return parse_json(text);
}

}  // namespace amoeba
