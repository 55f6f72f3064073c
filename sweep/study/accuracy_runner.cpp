#include "sweep/study/accuracy_runner.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include "analysis/analyze.hpp"
#include "input/atomic_file.hpp"
#include "io/h5.hpp"
#include "sweep/process/pool.hpp"
#include "sweep/process/stop_signals.hpp"

namespace amoeba::sweep::accuracy {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

std::optional<json> read_result(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  try {
    return json::parse(in);
  } catch (const json::exception&) {
    return std::nullopt;  // a torn file is a case to run again
  }
}

std::string tail(const fs::path& log, std::size_t bytes) {
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str();
  return s.size() > bytes ? s.substr(s.size() - bytes) : s;
}

// Conservation and length of the run, from its time series.
void add_series_facts(const fs::path& run_h5, json& result) {
  try {
    auto f = h5::open_file(run_h5.string(), h5::Mode::read);
    const auto a = h5::read_all(f.get(), "/timeseries/total_a");
    const auto c = h5::read_all(f.get(), "/timeseries/total_c");
    const auto s = h5::read_all(f.get(), "/timeseries/total_s");
    const auto in = h5::read_all(f.get(), "/timeseries/total_in");
    const auto t = h5::read_all(f.get(), "/timeseries/t");
    const auto step = h5::read_all(f.get(), "/timeseries/step");
    double drift = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double m1 = s[i] + a[i] + c[i], m2 = in[i] + c[i];
      const double m1_0 = s[0] + a[0] + c[0], m2_0 = in[0] + c[0];
      drift = std::max({drift, std::abs(m1 - m1_0) / m1_0, std::abs(m2 - m2_0) / m2_0});
    }
    result["mass_drift"] = drift;
    result["sim_end"] = t.empty() ? 0.0 : t.back();
    result["steps"] = step.empty() ? 0.0 : step.back();
  } catch (const std::exception& e) {
    result["series_error"] = e.what();
  }
}

std::string status_of(const Outcome& o) {
  if (o.timed_out) return "timeout";
  if (o.signaled) return "crashed";
  switch (o.code) {
    case 0:
      return "finished";
    case 2:
      return "bad_scene";
    case 3:
      return "unstable";
    default:
      return "crashed";
  }
}

json finish_case(const Case& c, const fs::path& dir, const Outcome& o, bool keep_runs) {
  json r = {{"status", status_of(o)}, {"exit_code", o.code}, {"signaled", o.signaled},
            {"cpu_s", o.cpu_s},       {"wall_s", o.wall_s},  {"end", c.end}};
  const fs::path run_h5 = dir / "run" / "run.h5";
  if (!o.ok()) r["reason"] = tail(dir / "log.txt", 400);
  if (fs::exists(run_h5)) {
    add_series_facts(run_h5, r);
    json analyses = json::object();
    for (double u : c.until) {
      analysis::Thresholds th;
      th.until = u;
      try {
        analyses[until_key(u)] = analysis::analyze_run(run_h5.string(), th).to_json();
      } catch (const std::exception& e) {
        analyses[until_key(u)] = {{"error", e.what()}};
      }
    }
    r["analysis"] = analyses;
  }
  if (!keep_runs) fs::remove_all(dir / "run");
  return r;
}

}  // namespace

std::string until_key(double until) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", until);
  return buf;
}

std::map<std::string, json> load_results(const std::vector<Case>& cases, const fs::path& runs_dir) {
  std::map<std::string, json> results;
  for (const Case& c : cases)
    if (auto r = read_result(runs_dir / c.id / "result.json")) results[c.id] = *r;
  return results;
}

std::map<std::string, json> run_cases(const std::vector<Case>& cases, const RunOptions& opt) {
  std::map<std::string, json> results = load_results(cases, opt.runs_dir);
  std::vector<const Case*> todo;
  for (const Case& c : cases)
    if (!results.count(c.id)) todo.push_back(&c);
  std::fprintf(stderr, "accuracy: %zu cases, %zu done before, %zu to run (%d at a time)\n",
               cases.size(), results.size(), todo.size(), opt.jobs);
  StopSignals stop_signals;
  const auto stopping = [] { return StopSignals::requests() > 0; };
  Pool pool;
  std::map<std::string, const Case*> running;
  std::size_t next = 0, finished = 0;
  while ((next < todo.size() && !stopping()) || pool.size() > 0) {
    while (!stopping() && next < todo.size() && static_cast<int>(pool.size()) < opt.jobs) {
      const Case& c = *todo[next++];
      const fs::path dir = opt.runs_dir / c.id;
      fs::remove_all(dir / "run");  // left by an interrupted study: run afresh
      fs::create_directories(dir);
      write_atomically(dir / "scene.json", c.scene.dump(2) + "\n", false);
      fs::remove(dir / "log.txt");
      pool.start(Job{c.id,
                     {opt.engine.string(), "run", (dir / "scene.json").string(), "--out",
                      (dir / "run").string()},
                     dir / "stdout.txt",
                     dir / "log.txt",
                     opt.timeout_s});
      running[c.id] = &c;
    }
    if (stopping()) pool.signal_all(SIGKILL);
    for (const Outcome& o : pool.poll()) {
      const Case& c = *running.at(o.key);
      running.erase(o.key);
      if (stopping()) continue;  // killed by us: not a result
      const fs::path dir = opt.runs_dir / c.id;
      json r = finish_case(c, dir, o, opt.keep_runs);
      write_atomically(dir / "result.json", r.dump(1) + "\n", false);
      results[c.id] = r;
      ++finished;
      std::fprintf(stderr, "accuracy: [%zu/%zu] %s %s, %.1f cpu s\n", finished, todo.size(),
                   c.id.c_str(), r["status"].get<std::string>().c_str(), o.cpu_s);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (stopping()) std::fprintf(stderr, "accuracy: interrupted; finished cases are kept\n");
  return results;
}

}  // namespace amoeba::sweep::accuracy
