#include "sweep/task/task_result.hpp"

#include <fstream>
#include <iterator>

#include "input/atomic_file.hpp"

namespace amoeba::sweep {

using nlohmann::json;

namespace {

json end_json(const ProcessEnd& e) {
  return {{"ran", e.ran},
          {"signaled", e.signaled},
          {"code", e.code},
          {"timed_out", e.timed_out},
          {"wall_s", e.wall_s}};
}

ProcessEnd end_from(const json& j) {
  return {j.at("ran").get<bool>(), j.at("signaled").get<bool>(), j.at("code").get<int>(),
          j.at("timed_out").get<bool>(), j.at("wall_s").get<double>()};
}

}  // namespace

json to_json(const TaskResult& r) {
  return {{"format", kResultFormat},
          {"point", r.point},
          {"launch", r.launch},
          {"simulation", end_json(r.simulation)},
          {"sim_state", r.sim_state},
          {"sim_reason", r.sim_reason},
          {"sim_cause", r.sim_cause},
          {"sim_message", r.sim_message},
          {"analysis", end_json(r.analysis)},
          {"analysis_output", r.analysis_output},
          {"analysis_message", r.analysis_message},
          {"log_tail", r.log_tail},
          {"stop_requested", r.stop_requested},
          {"ended_by", r.ended_by},
          {"t_reached", r.t_reached},
          {"looks", r.looks},
          {"in_pieces", r.in_pieces}};
}

std::optional<TaskResult> parse_task_result(const std::string& text) {
  const json j = json::parse(text, nullptr, false);
  if (!j.is_object() || j.value("format", "") != kResultFormat) return std::nullopt;
  try {
    TaskResult r;
    r.point = j.at("point").get<std::string>();
    r.launch = j.at("launch").get<std::string>();
    r.simulation = end_from(j.at("simulation"));
    r.sim_state = j.at("sim_state").get<std::string>();
    r.sim_reason = j.at("sim_reason").get<std::string>();
    r.sim_cause = j.value("sim_cause", "");  // absent in results of earlier builds
    r.sim_message = j.at("sim_message").get<std::string>();
    r.analysis = end_from(j.at("analysis"));
    r.analysis_output = j.at("analysis_output");
    if (!r.analysis_output.is_object()) r.analysis_output = nullptr;
    r.analysis_message = j.at("analysis_message").get<std::string>();
    r.log_tail = j.at("log_tail").get<std::string>();
    r.stop_requested = j.at("stop_requested").get<bool>();
    // Absent in results of earlier builds.
    r.ended_by = j.value("ended_by", "");
    r.t_reached = j.value("t_reached", 0.0);
    r.looks = j.value("looks", json::array());
    r.in_pieces = j.value("in_pieces", false);
    if (!r.looks.is_array()) return std::nullopt;
    return r;
  } catch (const json::exception&) {
    return std::nullopt;
  }
}

std::filesystem::path result_path(const std::filesystem::path& run_dir) {
  return run_dir / "result.json";
}

std::optional<TaskResult> read_task_result(const std::filesystem::path& run_dir) {
  std::ifstream in(result_path(run_dir), std::ios::binary);
  if (!in) return std::nullopt;
  return parse_task_result(std::string(std::istreambuf_iterator<char>(in), {}));
}

void write_task_result(const std::filesystem::path& run_dir, const TaskResult& r) {
  // Synced: once a task says it is done, the result must survive the node going down.
  write_atomically(result_path(run_dir), to_json(r).dump() + "\n", true);
}

}  // namespace amoeba::sweep
