#pragma once
// Shared by the sweep tests: scratch folders, running the real `amoeba` binary, small scenes.
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/pool.hpp"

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

inline void write_text(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

struct Result {
  bool signaled = false;
  int code = 0;
  std::string out, err;
};

// Runs `amoeba ARGS...` to completion (through the pool, so it gets its own process group).
inline Result run_amoeba(const std::vector<std::string>& args, const fs::path& scratch,
                     double timeout_s = 300) {
  amoeba::sweep::Pool pool;
  std::vector<std::string> argv = {AMOEBA_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  const fs::path out = scratch / "cmd.stdout", err = scratch / "cmd.stderr";
  fs::remove(err);
  pool.start({"cmd", argv, out, err, timeout_s});
  for (;;) {
    for (const auto& o : pool.poll()) return {o.signaled, o.code, read_text(out), read_text(err)};
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

// A small frozen-shape reaction-diffusion scene: 32 x 32 cells, `end` simulated seconds.
inline json small_scene(double end) {
  std::ifstream in(std::string(AMOEBA_SOURCE_DIR) + "/engine/scenes/preliminary.json");
  json scene = json::parse(in);
  scene["domain"]["N"] = 32;
  scene["time"]["end"] = end;
  scene["output"] = {{"snapshot_interval", end / 10}, {"series_interval", end / 20},
                     {"checkpoint_interval", end / 8}};
  return scene;
}

}  // namespace sweep_test
