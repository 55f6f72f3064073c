// Broken artefacts: a truncated, garbage, flipped, unsealed or ill-fitting checkpoint makes
// `amoeba run --resume` say so and start afresh; a failed checkpoint write leaves the previous
// checkpoint valid; a truncated run.h5 gives `amoeba analyze` exit 2 and one line.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "io/checkpoint.hpp"
#include "io/h5.hpp"
#include "scene_fixture.hpp"

namespace amoeba {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A finished short run: snapshots every 2 s over 10 s, checkpoints every 4 s.
fs::path finished_run(const std::string& name) {
  const fs::path dir = testing::scratch_dir(name);
  const json scene = testing::patched(
      testing::preliminary_scene(),
      {{"domain", {{"N", 32}}},
       {"time", {{"end", 10.0}}},
       {"output",
        {{"snapshot_interval", 2.0}, {"series_interval", 0.5}, {"checkpoint_interval", 4.0}}}});
  const std::string file = testing::write_json(dir / "scene.json", scene);
  const auto r = testing::run_amoeba({"run", file, "--out", (dir / "out").string(), "--quiet"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return dir / "out";
}

void truncate_to_half(const fs::path& file) {
  fs::resize_file(file, fs::file_size(file) / 2);
}

void expect_fresh_restart(const fs::path& out, const std::string& why) {
  const auto r = testing::run_amoeba({"run", "--resume", out.string(), "--quiet"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("amoeba run: cannot resume " + out.string()), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(why), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("starting afresh from t = 0"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  auto f = h5::open_file((out / "run.h5").string(), h5::Mode::read);
  EXPECT_EQ(h5::read_attr_string(f.get(), "status"), "finished");
  EXPECT_EQ(h5::dims(f.get(), "/snapshots/t")[0], 6u) << "t = 0, 2, ..., 10 again, once each";
}

TEST(DamagedFiles, TruncatedCheckpointStartsAfresh) {
  const fs::path out = finished_run("ckpt-truncated");
  truncate_to_half(out / "checkpoint.h5");
  expect_fresh_restart(out, "checkpoint.h5: damaged (length or checksum does not match its seal)");
  fs::remove_all(out.parent_path());
}

TEST(DamagedFiles, GarbageCheckpointStartsAfresh) {
  const fs::path out = finished_run("ckpt-garbage");
  std::ofstream(out / "checkpoint.h5", std::ios::binary | std::ios::trunc)
      << "\x89HDF\r\n\x1a\n-garbage";
  expect_fresh_restart(out, "checkpoint.h5: not a sealed amoeba checkpoint");
  fs::remove_all(out.parent_path());
}

TEST(DamagedFiles, FlippedByteOrUnsealedCheckpointStartsAfresh) {
  const fs::path out = finished_run("ckpt-flipped");
  const fs::path file = out / "checkpoint.h5";
  {
    std::fstream f(file, std::ios::binary | std::ios::in | std::ios::out);
    f.seekp(static_cast<std::streamoff>(fs::file_size(file) / 2));
    f.put('\x5a');
  }
  expect_fresh_restart(out, "damaged (length or checksum does not match its seal)");
  {  // A plain HDF5 file in its place (an older build's checkpoint) is not read either.
    auto f = h5::open_file(file.string(), h5::Mode::truncate);
    h5::write_attr(f.get(), "N", std::int64_t{32});
  }
  expect_fresh_restart(out, "not a sealed amoeba checkpoint");
  fs::remove_all(out.parent_path());
}

TEST(DamagedFiles, WellFormedCheckpointThatDoesNotFitStartsAfresh) {
  const fs::path out = finished_run("ckpt-counters");
  State s(Grid(32, 16.0), 1.0);
  s.t = 10.0;
  OutputProgress p;
  p.series_done = -7;
  write_checkpoint((out / "checkpoint.h5").string(), s, p);
  expect_fresh_restart(out, "inconsistent output counters");
  p.series_done = 0;  // far behind its t: a resume would write 20 catch-up rows at once
  write_checkpoint((out / "checkpoint.h5").string(), s, p);
  expect_fresh_restart(out, "do not fit the scene's output cadence");
  fs::remove_all(out.parent_path());
}

TEST(DamagedFiles, FailedCheckpointWriteLeavesThePreviousOneValid) {
  const fs::path dir = testing::scratch_dir("ckpt-write-fails");
  const std::string path = (dir / "checkpoint.h5").string();
  State s(Grid(64, 16.0), 1.0);
  OutputProgress progress;
  s.t = 1.0;
  write_checkpoint(path, s, progress);
  // In a child: a file-size limit far below one checkpoint makes the write fail midway.
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{16 * 1024, 16 * 1024};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    s.t = 2.0;
    try {
      write_checkpoint(path, s, progress);
    } catch (const h5::Error&) {
      ::_exit(0);
    }
    ::_exit(1);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the write under the limit should have failed";
  EXPECT_FALSE(fs::exists(path + ".tmp")) << "no half-written temporary is left";
  State back(Grid(64, 16.0), 1.0);
  ASSERT_TRUE(read_checkpoint(path, back, progress));
  EXPECT_EQ(back.t, 1.0);
  fs::remove_all(dir);
}

TEST(DamagedFiles, TruncatedRunFileIsBadInputForAnalyze) {
  const fs::path out = finished_run("run-truncated");
  truncate_to_half(out / "run.h5");
  const auto r = testing::run_amoeba({"analyze", (out / "run.h5").string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output.rfind("amoeba analyze: " + (out / "run.h5").string() + ": hdf5: ", 0), 0u)
      << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  fs::remove_all(out.parent_path());
}

}  // namespace
}  // namespace amoeba
