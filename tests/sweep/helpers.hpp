#pragma once
// Shared by the sweep tests: scratch folders, running the real `amoeba` binary, small scenes.
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/amoeba_process.hpp"
#include "sweep/process/pool.hpp"
#include "sweep/store/query.hpp"
#include "sweep/store/store.hpp"

namespace sweep_test {

namespace fs = std::filesystem;
using nlohmann::json;

struct TempDir {
  fs::path path;
  TempDir() {
    std::string templ = (fs::temp_directory_path() / "amoeba-sweep-test-XXXXXX").string();
    path = mkdtemp(templ.data());
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

inline std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

inline void write_text(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
}

struct Result {
  bool signaled = false;
  int code = 0;
  std::string out, err;
};

// Runs ARGV (the program's path first) to completion in its own process group
// (tests/common/amoeba_process.hpp); `code` is the exit code, or the signal that ended it.
inline Result run_program(const std::vector<std::string>& argv, const fs::path& /*scratch*/,
                          double timeout_s = 300) {
  amoeba::testing::ProcessOptions o;
  o.timeout_s = timeout_s;
  const auto r = amoeba::testing::run_command(argv, o);
  return {r.signaled, r.signaled ? r.exit_code - 128 : r.exit_code, r.out, r.err};
}

// Runs `amoeba ARGS...` to completion.
inline Result run_amoeba(const std::vector<std::string>& args, const fs::path& scratch,
                         double timeout_s = 300) {
  std::vector<std::string> argv = {AMOEBA_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_program(argv, scratch, timeout_s);
}

// A refusal: exit 2 (no signal) and one line on stderr that holds `message`.
inline Result expect_refused(const std::vector<std::string>& args, const fs::path& scratch,
                             const std::string& message) {
  SCOPED_TRACE(message);
  const auto r = run_amoeba(args, scratch);
  EXPECT_FALSE(r.signaled);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  return r;
}

// A small frozen-shape reaction-diffusion scene: 32 x 32 cells, `end` simulated seconds.
inline json small_scene(double end) {
  std::ifstream in(std::string(AMOEBA_SOURCE_DIR) + "/engine/scenes/preliminary.json");
  json scene = json::parse(in);
  scene["domain"]["N"] = 32;
  scene["time"]["end"] = end;
  scene["output"] = {{"snapshot_interval", end / 10},
                     {"series_interval", end / 20},
                     {"checkpoint_interval", end / 8}};
  return scene;
}

// A sweep file over two reaction-diffusion parameters of a small frozen-shape scene.
inline fs::path write_sweep(const fs::path& dir, double end, const json& axes, const json& limits) {
  const fs::path file = dir / "sweep.json";
  write_text(file, json{{"base", small_scene(end)}, {"axes", axes}, {"limits", limits}}.dump(1));
  return file;
}

// A small real sweep of a motile cell from the rotation profile, 32 x 32, 20 s at `fast`, at
// kC = 0 (no protrusion) and 0.04, into DIR/NAME.db.
inline fs::path motile_sweep(const fs::path& dir, const std::string& name) {
  json base =
      json::parse(std::ifstream(std::string(AMOEBA_SOURCE_DIR) + "/engine/scenes/motile.json"));
  base["preset"] = "fast";
  base["domain"]["N"] = 32;
  base["initial"] = {{"profile", "rotation"}};
  base["time"]["end"] = 20.0;
  base["output"] = {
      {"snapshot_interval", 2.0}, {"series_interval", 0.5}, {"checkpoint_interval", 20.0}};
  write_text(dir / "sweep.json",
             json{{"name", name}, {"base", base}, {"axes", {{"kC", {0.0, 0.04}}}}}.dump());
  const fs::path db = dir / (name + ".db");
  const Result s = run_amoeba(
      {"sweep", (dir / "sweep.json").string(), "--db", db.string(), "--workers", "2", "--quiet"},
      dir);
  EXPECT_EQ(s.code, 0) << s.err;
  return db;
}

inline const json kFourPoints = {{"/species/a/D", {0.07, 0.08}}, {"/reactions/k1", {2.0, 2.1}}};

// Every point of the database, each once and finished: point id -> its analysis.
inline std::map<std::string, json> results(const fs::path& db) {
  amoeba::sweep::Store store(db, amoeba::sweep::Database::Mode::ReadOnly);
  const auto t =
      amoeba::sweep::select_points(store.db(), {"point_id", "state", "analysis_json"}, {});
  std::map<std::string, json> out;
  for (const auto& row : t.rows) {
    const auto id = std::get<std::string>(row[0]);
    EXPECT_EQ(out.count(id), 0u) << "point " << id << " stored twice";
    EXPECT_EQ(std::get<std::string>(row[1]), "finished") << id;
    out[id] = std::holds_alternative<std::string>(row[2])
                  ? json::parse(std::get<std::string>(row[2]))
                  : json();
  }
  return out;
}

// Same classes, shapes and metrics (to round-off) as the reference.
inline void expect_same_results(const std::map<std::string, json>& got,
                                const std::map<std::string, json>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (const auto& [id, w] : want) {
    ASSERT_TRUE(got.count(id)) << id;
    const json& g = got.at(id);
    for (const char* key : {"motility_class", "shape", "rd_pattern", "classifier_version"})
      EXPECT_EQ(g.value(key, json()), w.value(key, json())) << id << " " << key;
    ASSERT_TRUE(g.contains("metrics")) << id;
    for (const auto& [name, value] : w["metrics"].items()) {
      if (!value.is_number()) continue;
      EXPECT_NEAR(g["metrics"][name].get<double>(), value.get<double>(),
                  1e-9 * (1 + std::abs(value.get<double>())))
          << id << " " << name;
    }
  }
}

}  // namespace sweep_test
