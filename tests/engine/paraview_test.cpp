// ParaView as a client of run.xdmf: a short motile run opened with Debian's pvpython (through
// paraview_check.py, the way a user's script would), its last time step's cell arrays compared
// value for value with run.h5, and a stream tracer on `velocity` that must draw lines in the
// plane of the cell. Skipped, saying so, where pvpython is not installed.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "io/h5.hpp"
#include "scene_fixture.hpp"

namespace amoeba {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// pvpython on PATH, or empty.
std::string find_pvpython() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && ::access((fs::path(dir) / "pvpython").c_str(), X_OK) == 0)
      return (fs::path(dir) / "pvpython").string();
  return "";
}

// A cell from the rotation profile with flow, 32 x 32, a snapshot every 2 s up to 10 s.
json motile_scene() {
  json s =
      json::parse(std::ifstream(std::string(AMOEBA_SOURCE_DIR) + "/engine/scenes/motile.json"));
  s["domain"]["N"] = 32;
  s["initial"] = {{"profile", "rotation"}};
  s["time"]["end"] = 10.0;
  s["output"] = {
      {"snapshot_interval", 2.0}, {"series_interval", 0.5}, {"checkpoint_interval", 10.0}};
  return s;
}

// What paraview_check.py printed (its one JSON line) about DIR/run.xdmf.
json paraview_reads(const std::string& pvpython, const fs::path& xdmf) {
  // No display in a container: offscreen, and nothing is rendered anyway.
  const auto r = testing::run_amoeba(
      {"--force-offscreen-rendering",
       std::string(AMOEBA_SOURCE_DIR) + "/tests/engine/paraview_check.py", xdmf.string()},
      {.binary = pvpython, .cwd = {}, .timeout_s = 300});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto start = r.out.rfind("\n{");
  return json::parse(start == std::string::npos ? r.out : r.out.substr(start + 1), nullptr, false);
}

TEST(ParaView, OpensTheRunWithAVelocityVectorAndTheStoredValues) {
  const std::string pvpython = find_pvpython();
  if (pvpython.empty())
    GTEST_SKIP() << "pvpython is not installed (setup.sh installs Debian's paraview)";
  const fs::path dir = testing::scratch_dir("paraview");
  const auto run = testing::run_amoeba({"run", testing::write_json(dir / "s.json", motile_scene()),
                                        "--out", (dir / "run").string(), "--quiet"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  // A run written before the vector existed gets it by rewriting the sidecar.
  fs::remove(dir / "run" / "run.xdmf");
  const auto rewrite = testing::run_amoeba({"xdmf", (dir / "run").string()});
  ASSERT_EQ(rewrite.exit_code, 0) << rewrite.output;

  const json pv = paraview_reads(pvpython, dir / "run" / "run.xdmf");
  ASSERT_TRUE(pv.is_object()) << "no JSON from pvpython";
  auto f = h5::open_file((dir / "run" / "run.h5").string(), h5::Mode::read);
  const auto times = h5::read_all(f.get(), "/snapshots/t");
  EXPECT_EQ(pv["times"].get<std::vector<double>>(), times);
  EXPECT_EQ(pv["class"], "vtkImageData");
  EXPECT_EQ(pv["dimensions"], json({33, 33, 2})) << "one cell thick, in the x-y plane";
  const auto origin = h5::read_all(f.get(), "/snapshots/origin");
  EXPECT_EQ(pv["origin"][0].get<double>(), origin[origin.size() - 2]) << "the co-moving box";
  EXPECT_EQ(pv["origin"][1].get<double>(), origin.back());
  EXPECT_EQ(pv["vectors"], "velocity");

  const std::size_t n = 32 * 32, last = times.size() - 1;
  const auto row = [&](const std::string& name) {
    const auto all = h5::read_all(f.get(), "/snapshots/" + name);
    return std::vector<double>(all.begin() + static_cast<long>(last * n), all.end());
  };
  // Every stored field as the scalar it was, value for value (float64 both sides).
  for (const char* name : {"phi", "a", "c", "s", "in", "vx", "vy", "p"}) {
    ASSERT_TRUE(pv["arrays"].contains(name)) << name;
    EXPECT_EQ(pv["arrays"][name]["components"], 1) << name;
    EXPECT_EQ(pv["arrays"][name]["values"].get<std::vector<double>>(), row(name)) << name;
  }
  ASSERT_TRUE(pv["arrays"].contains("velocity"));
  EXPECT_EQ(pv["arrays"]["velocity"]["components"], 3);
  const auto v = pv["arrays"]["velocity"]["values"].get<std::vector<double>>();
  const auto vx = row("vx"), vy = row("vy");
  ASSERT_EQ(v.size(), 3 * n);
  double speed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(v[3 * i], vx[i]) << "cell " << i;
    ASSERT_EQ(v[3 * i + 1], vy[i]) << "cell " << i;
    ASSERT_EQ(v[3 * i + 2], 0.0) << "cell " << i;
    speed = std::max(speed, std::hypot(vx[i], vy[i]));
  }
  EXPECT_GT(speed, 1e-3) << "a flow to trace";
  // 21 seeds traced both ways; every line stays in the mid-plane z = h/2.
  EXPECT_GE(pv["stream_lines"].get<int>(), 21) << pv.dump().substr(0, 400);
  EXPECT_GT(pv["stream_points"].get<int>(), 10 * pv["stream_lines"].get<int>());
  const double h = 16.0 / 32;
  EXPECT_NEAR(pv["stream_z"][0].get<double>(), h / 2, 1e-9);
  EXPECT_NEAR(pv["stream_z"][1].get<double>(), h / 2, 1e-9);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace amoeba
