// Checkpoint and restart: a run killed (SIGKILL, or SIGTERM which checkpoints first) and resumed,
// or run in pieces with --until, writes a run file bitwise identical to that of an uninterrupted
// run; --until past time.end extends a run.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "io/diagnostics.hpp"
#include "io/h5.hpp"
#include "io/snapshot_layout.hpp"
#include "scene_fixture.hpp"

namespace amoeba {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// `scheme` names a diffusion scheme, or "imex" for the IMEX integrator (with its adaptive dt,
// whose controller state must survive the restart too), or "float32_kept" for the explicit
// scheme writing a few fields in float32 (compressed rows cut back and written again).
json restart_scene(const std::string& scheme) {
  const bool imex = scheme == "imex", kept = scheme == "float32_kept";
  const std::string diffusion = imex ? "implicit_cytosol" : kept ? "explicit" : scheme;
  json j = testing::patched(
      testing::preliminary_scene(),
      {{"domain", {{"N", 32}}},
       {"initial", {{"perturbation", {{"noise", 0.05}}}}},
       {"effects", {{"diffusion", {{"scheme", diffusion}}}}},
       {"time", {{"end", 300.0}}},
       {"output",
        {{"snapshot_interval", 15.0}, {"series_interval", 1.0}, {"checkpoint_interval", 20.0}}}});
  if (imex) j["time"]["integrator"] = "imex";
  if (kept) {
    j["output"]["fields"] = {"phi", "a", "s"};
    j["output"]["precision"] = "float32";
  }
  if (scheme == "implicit") {  // slower per simulated second: a shorter run, same checks
    j["time"]["end"] = 40.0;
    j["output"] = {
        {"snapshot_interval", 5.0}, {"series_interval", 0.5}, {"checkpoint_interval", 4.0}};
  }
  return j;
}

pid_t spawn_run(const std::vector<std::string>& args) {
  return testing::spawn_amoeba(args);
}

using testing::wait_exit;

void wait_for_checkpoint(const fs::path& dir) {
  for (int i = 0; i < 2000 && !fs::exists(dir / "checkpoint.h5"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

void expect_identical_runs(const fs::path& a, const fs::path& b) {
  auto fa = h5::open_file((a / "run.h5").string(), h5::Mode::read);
  auto fb = h5::open_file((b / "run.h5").string(), h5::Mode::read);
  EXPECT_EQ(h5::read_attr_string(fb.get(), "status"), h5::read_attr_string(fa.get(), "status"));
  std::vector<std::string> paths;
  for (const auto& c : kSeriesColumns) paths.push_back("/timeseries/" + c);
  for (const auto* f : {"t", "origin"}) paths.push_back(std::string("/snapshots/") + f);
  EXPECT_EQ(stored_snapshot_fields(fb.get()), stored_snapshot_fields(fa.get()));
  for (const auto& f : stored_snapshot_fields(fa.get())) paths.push_back("/snapshots/" + f);
  for (const auto& p : paths) {
    const auto va = h5::read_all(fa.get(), p), vb = h5::read_all(fb.get(), p);
    ASSERT_EQ(va.size(), vb.size()) << p;
    ASSERT_GT(va.size(), 0u) << p;
    EXPECT_EQ(0, std::memcmp(va.data(), vb.data(), va.size() * sizeof(double)))
        << p << " differs bitwise";
  }
}

class Restart : public ::testing::TestWithParam<std::string> {};

TEST_P(Restart, KilledAndResumedRunIsBitwiseIdentical) {
  const fs::path dir = testing::scratch_dir("restart-" + GetParam());
  const std::string scene = testing::write_json(dir / "scene.json", restart_scene(GetParam()));
  ASSERT_EQ(wait_exit(spawn_run({"run", scene, "--out", (dir / "whole").string(), "--quiet"})), 0);

  // SIGKILL at an arbitrary moment after the first checkpoint, then resume twice over.
  const fs::path killed = dir / "killed";
  pid_t pid = spawn_run({"run", scene, "--out", killed.string(), "--quiet"});
  wait_for_checkpoint(killed);
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  ::kill(pid, SIGKILL);
  EXPECT_EQ(wait_exit(pid), 128 + SIGKILL);
  // The resumed engine writes progress.json once its stop handlers are in place: only then
  // is SIGTERM a clean stop (a fixed wait loses that race on a loaded machine).
  fs::remove(killed / "progress.json");
  pid = spawn_run({"run", "--resume", killed.string(), "--quiet"});
  for (int i = 0; i < 4000 && !fs::exists(killed / "progress.json"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ::kill(pid, SIGTERM);  // a clean stop: checkpoint, exit 4 (or 0 if it had finished)
  const int code = wait_exit(pid);
  EXPECT_TRUE(code == 4 || code == 0) << code;
  ASSERT_EQ(wait_exit(spawn_run({"run", "--resume", killed.string(), "--quiet"})), 0);
  expect_identical_runs(dir / "whole", killed);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Schemes, Restart,
                         ::testing::Values("explicit", "implicit", "imex", "float32_kept"));

std::string progress_state(const fs::path& dir) {
  std::ifstream in(dir / "progress.json");
  return json::parse(in).at("state").get<std::string>();
}

double progress_t(const fs::path& dir) {
  std::ifstream in(dir / "progress.json");
  return json::parse(in).at("t").get<double>();
}

// What a sweep's early stop does: run to a check time, look, continue. The pieces add up to
// the uninterrupted run bit for bit (check times on the output cadence).
TEST(Restart, RunInPiecesWithUntilIsBitwiseIdentical) {
  const fs::path dir = testing::scratch_dir("until");
  const std::string scene = testing::write_json(dir / "scene.json", restart_scene("imex"));
  ASSERT_EQ(wait_exit(spawn_run({"run", scene, "--out", (dir / "whole").string(), "--quiet"})), 0);
  const fs::path pieces = dir / "pieces";
  ASSERT_EQ(
      wait_exit(spawn_run({"run", scene, "--out", pieces.string(), "--until", "90", "--quiet"})),
      0);
  EXPECT_EQ(progress_state(pieces), "paused");
  EXPECT_DOUBLE_EQ(progress_t(pieces), 90);
  {
    auto f = h5::open_file((pieces / "run.h5").string(), h5::Mode::read);
    EXPECT_EQ(h5::read_attr_string(f.get(), "status"), "paused");
  }
  ASSERT_EQ(wait_exit(spawn_run({"run", "--resume", pieces.string(), "--until", "210", "--quiet"})),
            0);
  EXPECT_DOUBLE_EQ(progress_t(pieces), 210);
  // An --until already behind the checkpoint reports where the run is and changes nothing.
  ASSERT_EQ(wait_exit(spawn_run({"run", "--resume", pieces.string(), "--until", "100", "--quiet"})),
            0);
  EXPECT_DOUBLE_EQ(progress_t(pieces), 210);
  ASSERT_EQ(wait_exit(spawn_run({"run", "--resume", pieces.string(), "--quiet"})), 0);
  EXPECT_EQ(progress_state(pieces), "finished");
  expect_identical_runs(dir / "whole", pieces);

  // Extension: the finished run continued past time.end equals a run told to go that far.
  const fs::path longer = dir / "longer";
  ASSERT_EQ(
      wait_exit(spawn_run({"run", scene, "--out", longer.string(), "--until", "360", "--quiet"})),
      0);
  EXPECT_EQ(progress_state(longer), "finished");
  EXPECT_DOUBLE_EQ(progress_t(longer), 360);
  ASSERT_EQ(wait_exit(spawn_run({"run", "--resume", pieces.string(), "--until", "360", "--quiet"})),
            0);
  expect_identical_runs(longer, pieces);
  // Resuming it without --until would have to cut it back or restart it: refused, untouched.
  const auto before = fs::last_write_time(pieces / "run.h5");
  EXPECT_EQ(wait_exit(spawn_run({"run", "--resume", pieces.string(), "--quiet"})), 2);
  EXPECT_EQ(fs::last_write_time(pieces / "run.h5"), before);
  EXPECT_DOUBLE_EQ(progress_t(pieces), 360);
  fs::remove_all(dir);
}

TEST(Restart, UntilMustBeAFinitePositiveTime) {
  const fs::path dir = testing::scratch_dir("until-bad");
  const std::string scene = testing::write_json(dir / "scene.json", restart_scene("explicit"));
  for (const char* bad : {"0", "-5", "inf", "nan", "ten"}) {
    EXPECT_EQ(wait_exit(spawn_run(
                  {"run", scene, "--out", (dir / "out").string(), "--until", bad, "--quiet"})),
              2)
        << bad;
    EXPECT_FALSE(fs::exists(dir / "out")) << bad;
  }
  fs::remove_all(dir);
}

TEST(Restart, SigtermWritesResumableStatus) {
  const fs::path dir = testing::scratch_dir("sigterm");
  const std::string scene = testing::write_json(dir / "scene.json", restart_scene("explicit"));
  const fs::path out = dir / "out";
  const pid_t pid = spawn_run({"run", scene, "--out", out.string(), "--quiet"});
  wait_for_checkpoint(out);
  ::kill(pid, SIGTERM);
  ASSERT_EQ(wait_exit(pid), 4);
  auto f = h5::open_file((out / "run.h5").string(), h5::Mode::read);
  EXPECT_EQ(h5::read_attr_string(f.get(), "status"), "interrupted");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace amoeba
