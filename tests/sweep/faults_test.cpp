// Faults from outside the program: an engine that stops (SIGSTOP) until its point's timeout, on
// a real sweep through the `amoeba` binary, which ends with every point finished exactly once
// and the results of an undisturbed sweep; a checkpoint that meets a full disk (a small tmpfs);
// and a disk that fills up during a sweep, which resumes to the undisturbed results.
#include <sys/mount.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>

#include "core/state.hpp"
#include "cli/command.hpp"
#include "helpers.hpp"
#include "io/checkpoint.hpp"
#include "io/h5.hpp"

namespace {

using namespace sweep_test;
namespace sw = amoeba::sweep;

// Engine processes (`amoeba run ...`) whose arguments name a path under `dir`.
std::vector<pid_t> engines_under(const fs::path& dir) {
  std::vector<pid_t> pids;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(e.path() / "cmdline");
    std::vector<std::string> args;
    for (std::string a; std::getline(in, a, '\0');) args.push_back(a);
    if (args.size() < 2 || args[1] != "run") continue;
    for (const auto& a : args)
      if (a.find(dir.string()) != std::string::npos) {
        pids.push_back(std::stoi(name));
        break;
      }
  }
  return pids;
}

std::map<std::string, long> attempts(const fs::path& db) {
  sw::Store store(db, sw::Database::Mode::ReadOnly);
  auto q = store.db().prepare("SELECT point_id, attempts FROM points");
  std::map<std::string, long> out;
  while (q.step()) out[q.text(0)] = q.integer(1);
  return out;
}

pid_t start_sweep(sw::Pool& pool, const fs::path& sweep, const fs::path& db,
                  const fs::path& scratch) {
  return pool.start(
      {"bg",
       {AMOEBA_BINARY, "sweep", sweep.string(), "--db", db.string(), "--workers", "2", "--quiet"},
       scratch / "bg.stdout",
       scratch / "bg.stderr",
       600});
}

int wait_for(sw::Pool& pool) {
  for (;;) {
    for (const auto& o : pool.poll()) return static_cast<int>(o.exit_code());
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

TEST(Faults, AnEngineStoppedBySigstopIsKilledAtItsTimeoutAndItsPointRetried) {
  TempDir tmp;
  // Runs of a few seconds against a 20 s timeout: only the stopped one reaches it.
  const json axes = {{"/species/a/D", {0.07, 0.08}}};
  const auto sweep = write_sweep(tmp.path, 200.0, axes, {{"max_retries", 1}, {"timeout_s", 20}});
  fs::create_directories(tmp.path / "ref");
  fs::create_directories(tmp.path / "stopped");
  const fs::path ref_db = tmp.path / "ref" / "r.db", db = tmp.path / "stopped" / "s.db";
  const auto ref = run_amoeba({"sweep", sweep.string(), "--db", ref_db.string()}, tmp.path);
  ASSERT_EQ(ref.code, 0) << ref.err;

  sw::Pool pool;
  start_sweep(pool, sweep, db, tmp.path);
  std::vector<pid_t> engines;
  for (int i = 0; i < 2000 && engines.empty(); ++i) {
    engines = engines_under(tmp.path / "stopped");
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_FALSE(engines.empty()) << "no engine process seen";
  ASSERT_EQ(kill(engines[0], SIGSTOP), 0) << std::strerror(errno);
  const int code = wait_for(pool);
  EXPECT_EQ(code, 0) << read_text(tmp.path / "bg.stderr");
  expect_same_results(results(db), results(ref_db));
  const auto tries = attempts(db);
  std::multiset<long> counts;
  for (const auto& [id, n] : tries) counts.insert(n);
  EXPECT_EQ(counts, (std::multiset<long>{1, 2})) << "the stopped point took a second attempt";
  EXPECT_TRUE(engines_under(tmp.path / "stopped").empty()) << "the stopped engine was killed";
}

// limits.memory_mb bounds each engine's address space: a grid that fits runs as it would
// without the limit; one whose fields need more fails by name (engine exit 6, out_of_memory)
// after one attempt, though max_retries allows more, and the sweep says some points failed.
TEST(Faults, AnEngineOverItsMemoryLimitFailsByNameAndIsNotRetried) {
  TempDir tmp;
  // N = 32: a few MB of fields; N = 4096: 16.8 M cells, 134 MB a field, far beyond 512 MB.
  const json axes = {{"/domain/N", {32, 4096}}};
  const auto sweep = write_sweep(tmp.path, 20.0, axes, {{"max_retries", 2}, {"memory_mb", 512}});
  const fs::path db = tmp.path / "m.db";
  const auto r = run_amoeba({"sweep", sweep.string(), "--db", db.string(), "--quiet"}, tmp.path);
  EXPECT_EQ(r.code, amoeba::kExitPointsFailed) << r.err;
  sw::Store store(db, sw::Database::Mode::ReadOnly);
  auto q = store.db().prepare(
      "SELECT json_extract(axes_json, '$.\"/domain/N\"'), state, attempts, sim_status, "
      "exit_code, reason FROM points ORDER BY 1");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.integer(0), 32);
  EXPECT_EQ(q.text(1), "finished") << q.text(5);
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.integer(0), 4096);
  EXPECT_EQ(q.text(1), "failed");
  EXPECT_EQ(q.integer(2), 1) << "an out-of-memory point is not retried";
  EXPECT_EQ(q.text(3), "out_of_memory");
  EXPECT_EQ(q.integer(4), amoeba::kExitOutOfMemory);
  EXPECT_NE(q.text(5).find("out of memory (limits.memory_mb = 512 MB)"), std::string::npos)
      << q.text(5);
  // Bad limits are refused before anything runs.
  const auto bad = write_sweep(tmp.path, 20.0, axes, {{"memory_mb", 10}});
  expect_refused({"sweep", bad.string(), "--db", (tmp.path / "b.db").string()}, tmp.path,
                 "limits.memory_mb: must be in [64, 1048576], got 10");
  EXPECT_FALSE(fs::exists(tmp.path / "b.db"));
}

// A tmpfs of `kilobytes` at `dir` (root only); unmounted by the destructor.
struct SmallDisk {
  fs::path dir;
  bool mounted = false;
  SmallDisk(const fs::path& where, std::uintmax_t kilobytes) : dir(where) {
    fs::create_directories(dir);
    const std::string size = "size=" + std::to_string(kilobytes) + "k";
    mounted = mount("tmpfs", dir.c_str(), "tmpfs", 0, size.c_str()) == 0;
  }
  bool grow(std::uintmax_t kilobytes) {
    const std::string size = "size=" + std::to_string(kilobytes) + "k";
    return mount("tmpfs", dir.c_str(), "tmpfs", MS_REMOUNT, size.c_str()) == 0;
  }
  ~SmallDisk() {
    if (mounted) umount2(dir.c_str(), MNT_DETACH);
  }
};

std::uintmax_t bytes_under(const fs::path& dir) {
  std::uintmax_t total = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) total += e.file_size();
  return total;
}

// A tmpfs at `where` half the size of what `reference` holds: the same work fills it midway.
SmallDisk half_of(const fs::path& reference, const fs::path& where) {
  return SmallDisk(where, bytes_under(reference) / 1024 / 2);
}

// The disk fills while the engines write their run files: the sweep stops by name; once space
// is freed, `resume` finishes every point exactly once with the undisturbed results. Where the
// disk fills decides what is damaged, so each run meets its own case: a checkpoint lost after
// the checked flush (read back in a child, refused), a run file HDF5 would crash opening
// (probed in a child, the run started afresh), columns of unequal length (refused).
// Before its fixes, 2 runs in 6 resumed to other results and about 1 in 6 ended with a point
// interrupted (a point queued twice; a SIGSEGV in HDF5's exit handler after a failed write; an
// empty scene.json refused as a bad scene).
TEST(Faults, ADiskThatFillsDuringASweepStopsItAndResumeFinishesEveryPointOnce) {
  TempDir tmp;
  // An engine that meets the full disk exits 7 (a lost checkpoint write is caught by reading it
  // back; a damaged run file makes the resumed run start afresh): its point is interrupted, not
  // failed, so no retry is needed: with none to spare, every point must still finish.
  const auto sweep = write_sweep(tmp.path, 200.0, kFourPoints, {{"max_retries", 0}});
  fs::create_directories(tmp.path / "ref");
  const fs::path ref_db = tmp.path / "ref" / "r.db";
  const auto ref =
      run_amoeba({"sweep", sweep.string(), "--db", ref_db.string(), "--workers", "2"}, tmp.path);
  ASSERT_EQ(ref.code, 0) << ref.err;
  // A disk half the size of what the sweep writes: it fills in the middle of the sweep.
  const std::uintmax_t needed_kb = bytes_under(tmp.path / "ref") / 1024;
  SmallDisk disk = half_of(tmp.path / "ref", tmp.path / "disk");
  if (!disk.mounted) GTEST_SKIP() << "mounting a tmpfs needs root: " << std::strerror(errno);
  const fs::path db = disk.dir / "full.db";

  const auto full =
      run_amoeba({"sweep", sweep.string(), "--db", db.string(), "--workers", "2"}, tmp.path);
  EXPECT_FALSE(full.signaled);
  EXPECT_NE(full.code, 0) << "a sweep that could not write its points did not succeed";
  EXPECT_TRUE(full.err.find("disk is full") != std::string::npos ||
              full.err.find("No space left on device") != std::string::npos)
      << full.err;
  ASSERT_TRUE(disk.grow(4 * needed_kb));
  const auto resumed = run_amoeba({"resume", "--db", db.string(), "--workers", "2"}, tmp.path);
  ASSERT_EQ(resumed.code, 0) << resumed.err
                             << run_amoeba({"query", "--db", db.string(), "--columns",
                                            "point_id,state,attempts,sim_status,reason,log_tail"},
                                           tmp.path)
                                    .out;
  expect_same_results(results(db), results(ref_db));
}

// A checkpoint written to a disk that has no room for it is refused (not renamed over the last
// good one, no temporary left), and the last good one still reads back whole.
TEST(Faults, ACheckpointThatDoesNotFitIsRefusedAndTheLastGoodOneKept) {
  TempDir tmp;
  SmallDisk disk(tmp.path / "disk", 256);
  if (!disk.mounted) GTEST_SKIP() << "mounting a tmpfs needs root: " << std::strerror(errno);
  const amoeba::Grid g(32, 16.0);
  amoeba::State s(g, 1.0);
  for (std::size_t i = 0; i < g.size(); ++i) s.phi[i] = 0.5, s.C[0][i] = 1.0 + 1e-3 * i;
  amoeba::OutputProgress progress;
  const std::string path = (disk.dir / "checkpoint.h5").string();
  amoeba::write_checkpoint(path, s, progress);
  const auto size = fs::file_size(path);
  // Fill the disk to leave less room than one more checkpoint needs.
  {
    std::ofstream filler(disk.dir / "filler", std::ios::binary);
    const std::string block(4096, 'x');
    while (filler.write(block.data(), block.size())) {
    }
  }
  fs::resize_file(disk.dir / "filler", fs::file_size(disk.dir / "filler") - size / 2);
  s.t = 1.0;
  s.C[0][7] = 42.0;
  // The failing write in a child, which leaves by _exit: HDF5 keeps a file whose close failed
  // on its list and would touch it again at exit (a SIGSEGV there, after the test).
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    int code = 3;
    try {
      amoeba::write_checkpoint(path, s, progress);
      code = 1;  // it should not have fitted
    } catch (const std::exception&) {
      code = 0;
    }
    _exit(code);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "the failing write died by a signal";
  EXPECT_EQ(WEXITSTATUS(status), 0) << "a checkpoint that does not fit was not refused";
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  amoeba::State back(g, 1.0);
  ASSERT_TRUE(amoeba::read_checkpoint(path, back, progress));
  EXPECT_EQ(back.t, 0.0);
  EXPECT_EQ(back.C[0][7], 1.0 + 7e-3);
}

// `amoeba run` on a disk that fills mid-run: exit 7 with one line saying the disk is full (not a
// crash: a sweep keeps the point's attempts), and --resume once space is freed ends where an
// undisturbed run ends, bit for bit.
TEST(Faults, ARunThatMeetsAFullDiskExitsSevenAndResumesWholeOnceSpaceIsFreed) {
  TempDir tmp;
  const fs::path scene = tmp.path / "scene.json";
  write_text(scene, small_scene(200.0).dump(1));
  const auto ref =
      run_amoeba({"run", scene.string(), "--out", (tmp.path / "ref").string(), "-q"}, tmp.path);
  ASSERT_EQ(ref.code, 0) << ref.err;
  SmallDisk disk = half_of(tmp.path / "ref", tmp.path / "disk");
  if (!disk.mounted) GTEST_SKIP() << "mounting a tmpfs needs root: " << std::strerror(errno);
  const fs::path out = disk.dir / "run";
  const auto full = run_amoeba({"run", scene.string(), "--out", out.string(), "-q"}, tmp.path);
  EXPECT_FALSE(full.signaled);
  ASSERT_EQ(full.code, amoeba::kExitDiskFull) << full.err;
  EXPECT_NE(full.err.find("the disk is full"), std::string::npos) << full.err;
  ASSERT_TRUE(disk.grow(4 * (bytes_under(tmp.path / "ref") / 1024)));
  const auto resumed = run_amoeba({"run", "--resume", out.string(), "-q"}, tmp.path);
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  const amoeba::Grid g(32, 16.0);
  amoeba::State a(g, 1.0), b(g, 1.0);
  amoeba::OutputProgress pa, pb;
  ASSERT_TRUE(amoeba::read_checkpoint((tmp.path / "ref" / "checkpoint.h5").string(), a, pa));
  ASSERT_TRUE(amoeba::read_checkpoint((out / "checkpoint.h5").string(), b, pb));
  EXPECT_EQ(a.t, b.t);
  for (int k = 0; k < amoeba::kSpecies; ++k)
    for (std::size_t i = 0; i < g.size(); ++i)
      ASSERT_EQ(a.C[k][i], b.C[k][i]) << "species " << k << ", cell " << i;
}

}  // namespace
