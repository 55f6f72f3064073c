#include "sweep/task/run_progress.hpp"

#include <cmath>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

namespace amoeba::sweep {

std::optional<RunProgress> parse_run_progress(const std::string& text) {
  const auto doc = nlohmann::json::parse(text, nullptr, false);
  if (!doc.is_object() || doc.value("format", "") != "amoeba-progress/1") return std::nullopt;
  const auto number = [&](const char* key) -> std::optional<double> {
    const auto it = doc.find(key);
    if (it == doc.end() || !it->is_number()) return std::nullopt;
    const double v = it->get<double>();
    return std::isfinite(v) && v >= 0 ? std::optional<double>(v) : std::nullopt;
  };
  const auto state = doc.find("state");
  const auto t = number("t"), t_start = number("t_start"), end = number("end");
  if (state == doc.end() || !state->is_string() || !t || !t_start || !end) return std::nullopt;
  RunProgress p{state->get<std::string>(), *t, *t_start, *end, "", ""};
  if (const auto r = doc.find("reason"); r != doc.end() && r->is_string()) p.reason = *r;
  if (const auto c = doc.find("cause"); c != doc.end() && c->is_string()) p.cause = *c;
  return p;
}

std::optional<RunProgress> read_run_progress(const std::filesystem::path& run_dir) {
  std::ifstream in(run_dir / "progress.json", std::ios::binary);
  if (!in) return std::nullopt;
  return parse_run_progress(std::string(std::istreambuf_iterator<char>(in), {}));
}

}  // namespace amoeba::sweep
