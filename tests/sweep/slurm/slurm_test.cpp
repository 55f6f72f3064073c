// The Slurm backend against a real single-node Slurm (slurmctld, slurmd, munged started by
// start.sh in a scratch folder): a sweep goes through job arrays, array tasks are cancelled
// mid-run with scancel, resume completes, and every point ends once with the local results.
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>

#include "helpers.hpp"
#include "sweep/process/capture.hpp"
#include "sweep/task/run_progress.hpp"

namespace {

using namespace sweep_test;
namespace sw = amoeba::sweep;

const std::string kScripts = std::string(AMOEBA_SOURCE_DIR) + "/tests/sweep/slurm/";

// The daemons go when the test ends, however it ends.
struct Cluster {
  fs::path dir;
  sw::Captured started;
  explicit Cluster(fs::path d) : dir(std::move(d)) {
    started = sw::capture({kScripts + "start.sh", dir.string()});
  }
  ~Cluster() { sw::capture({kScripts + "stop.sh", dir.string()}); }
  Cluster(const Cluster&) = delete;
  Cluster& operator=(const Cluster&) = delete;
};

pid_t start(sw::Pool& pool, const std::vector<std::string>& args, const fs::path& dir) {
  std::vector<std::string> argv = {AMOEBA_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  return pool.start({"bg", argv, dir / "bg.stdout", dir / "bg.stderr", 300});
}

int count_in(const fs::path& db, const std::string& state) {
  sw::Store store(db, sw::Database::Mode::ReadOnly);
  return store.counts()[sw::point_state_from_string(state)];
}

TEST(Slurm, CancelledArrayTasksResumeAndEveryPointEndsOnceAsLocally) {
  TempDir tmp;
  Cluster cluster(tmp.path / "slurm");
  // Only a machine without Slurm's packages, or without root, skips; a Slurm that is there
  // and does not start is a failure, with its logs.
  if (cluster.started.code == 3) GTEST_SKIP() << cluster.started.out;
  ASSERT_EQ(cluster.started.code, 0) << cluster.started.out << cluster.started.err;
  setenv("SLURM_CONF", (cluster.dir / "slurm.conf").c_str(), 1);

  constexpr double kEnd = 200;
  const json axes = {{"/species/a/D", {0.07, 0.08, 0.09}}, {"/reactions/k1", {2.0, 2.1}}};
  const auto sweep = write_sweep(tmp.path, kEnd, axes, json::object());
  const fs::path ref_db = tmp.path / "ref" / "ref.db", db = tmp.path / "s" / "s.db";
  fs::create_directories(ref_db.parent_path());
  fs::create_directories(db.parent_path());
  const auto ref = run_amoeba(
      {"sweep", sweep.string(), "--db", ref_db.string(), "--workers", "2", "--quiet"}, tmp.path);
  ASSERT_EQ(ref.code, 0) << ref.err;
  const auto reference = results(ref_db);
  ASSERT_EQ(reference.size(), 6u);

  // Three array tasks of two points, two at a time.
  sw::Pool pool;
  start(pool,
        {"sweep", sweep.string(), "--db", db.string(), "--backend", "slurm", "--chunk", "2",
         "--array-max", "2", "--quiet"},
        tmp.path);
  // Cancel each of the first two array tasks once one of its points is past a checkpoint.
  std::set<std::string> cancelled_tasks, cancelled_points;
  std::string status_while_running;
  std::vector<sw::Outcome> done;
  while (done.empty()) {
    done = pool.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (cancelled_tasks.size() == 2 || !fs::exists(db)) continue;
    std::vector<sw::TaskRow> tasks;
    try {
      sw::Store store(db, sw::Database::Mode::ReadOnly);
      tasks = store.tasks();
    } catch (const sw::DbError&) {
      continue;  // being created
    }
    for (const auto& t : tasks) {
      if (t.handle.empty() || t.slot > 1 || cancelled_tasks.count(t.handle)) continue;
      const auto p = sw::read_run_progress(db.parent_path() / "s.runs" / t.point_id);
      if (!p || p->state != "running" || p->t < kEnd / 4) continue;
      const auto c = sw::capture({"scancel", t.handle});
      ASSERT_EQ(c.code, 0) << c.err;
      cancelled_tasks.insert(t.handle);
      cancelled_points.insert(t.point_id);
      if (cancelled_tasks.size() == 2) {
        const auto st = run_amoeba({"status", "--db", db.string()}, tmp.path);
        EXPECT_EQ(st.code, 0) << st.err;
        status_while_running = st.out;
      }
    }
  }
  const std::string sweep_err = read_text(tmp.path / "bg.stderr");
  ASSERT_EQ(cancelled_tasks.size(), 2u) << "no task was caught mid-run: " << sweep_err;
  EXPECT_EQ(done[0].code, 4) << "points are left for resume: " << sweep_err;
  EXPECT_NE(status_while_running.find("slurm: "), std::string::npos) << status_while_running;
  EXPECT_NE(status_while_running.find("job array"), std::string::npos) << status_while_running;
  EXPECT_GE(count_in(db, "interrupted"), 2) << sweep_err;
  EXPECT_EQ(count_in(db, "failed"), 0) << sweep_err;

  // Nothing is in flight now: collect has nothing to gather and changes nothing.
  const auto collected = run_amoeba({"collect", "--db", db.string()}, tmp.path);
  EXPECT_EQ(collected.code, 0) << collected.err;

  const auto resumed =
      run_amoeba({"resume", "--db", db.string(), "--backend", "slurm", "--quiet"}, tmp.path);
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  expect_same_results(results(db), reference);

  sw::Store store(db, sw::Database::Mode::ReadOnly);
  EXPECT_TRUE(store.tasks().empty()) << "a task row outlived its result";
  auto q = store.db().prepare("SELECT point_id, attempts, sim_status FROM points");
  while (q.step()) {
    EXPECT_EQ(q.integer(1), 1) << q.text(0) << ": a cancelled task is not a failed attempt";
    EXPECT_EQ(q.text(2), "finished") << q.text(0);
  }
  // The cancelled points continued from their checkpoints instead of starting over.
  for (const auto& id : cancelled_points) {
    const auto p = sw::read_run_progress(db.parent_path() / "s.runs" / id);
    ASSERT_TRUE(p) << id;
    EXPECT_EQ(p->state, "finished") << id;
    EXPECT_GT(p->t_start, 0) << id;
  }
  EXPECT_EQ(sw::kill_leftovers(db.parent_path() / "s.runs"), 0) << "a task outlived the sweep";
}

}  // namespace
