// Real sweeps through the `amoeba` binary: kill -9 and resume, crashing and hanging workers,
// a second orchestrator, engine provenance and reclassification.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <random>
#include <set>
#include <tuple>

#include "cli/command.hpp"
#include "helpers.hpp"
#include "sweep/store/store.hpp"

namespace {

using namespace sweep_test;
namespace sw = amoeba::sweep;

// 0 while the database does not exist yet or is being created.
int rows_in_state(const fs::path& db, const std::string& state) {
  if (!fs::exists(db)) return 0;
  try {
    sw::Store store(db, sw::Database::Mode::ReadOnly);
    return store.counts()[sw::point_state_from_string(state)];
  } catch (const sw::DbError&) {
    return 0;
  }
}

// Starts `amoeba ARGS` in the background; the caller owns the pool.
pid_t start(sw::Pool& pool, const std::vector<std::string>& args, const fs::path& dir) {
  std::vector<std::string> argv = {AMOEBA_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  return pool.start({"bg", argv, dir / "bg.stdout", dir / "bg.stderr", 300});
}

// Round 0 of a kill test starts the sweep on 2 workers; every later round resumes it.
pid_t start_round(sw::Pool& pool, int round, const fs::path& sweep, const fs::path& db,
                  const fs::path& dir) {
  std::vector<std::string> args = {"--db", db.string(), "--workers", "2", "--quiet"};
  if (round == 0)
    args.insert(args.begin(), {"sweep", sweep.string()});
  else
    args.insert(args.begin(), "resume");
  return start(pool, args, dir);
}

TEST(Orchestrator, KillNineAtRandomMomentsThenResumeLosesAndDuplicatesNothing) {
  TempDir tmp;
  const auto sweep = write_sweep(tmp.path, 60.0, kFourPoints, {{"max_retries", 0}});
  const fs::path ref_db = tmp.path / "ref" / "ref.db", db = tmp.path / "killed" / "k.db";
  fs::create_directories(ref_db.parent_path());  // --db folders are not created for us
  fs::create_directories(db.parent_path());
  const auto ref =
      run_amoeba({"sweep", sweep.string(), "--db", ref_db.string(), "--workers", "2"}, tmp.path);
  ASSERT_EQ(ref.code, 0) << ref.err;
  const auto reference = results(ref_db);
  ASSERT_EQ(reference.size(), 4u);

  std::mt19937 rng(20261213);
  // Twenty kills at random moments (the soak of results/reliability.md).
  std::uniform_int_distribution<int> delay_ms(150, 900);
  int caught_running = 0;
  for (int round = 0; round < 20; ++round) {
    sw::Pool pool;
    const pid_t pid = start_round(pool, round, sweep, db, tmp.path);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(rng)));
    kill(pid, SIGKILL);  // the orchestrator only: its workers live on as orphans
    while (pool.size()) pool.poll();
    if (fs::exists(db))
      caught_running += rows_in_state(db, "running") + rows_in_state(db, "analyzing");
  }
  EXPECT_GT(caught_running, 0) << "no kill landed while points were in flight";
  const auto last = run_amoeba({"resume", "--db", db.string(), "--workers", "2"}, tmp.path);
  ASSERT_EQ(last.code, 0) << last.err;
  EXPECT_NE((read_text(tmp.path / "bg.stderr") + last.err).find("leftover worker"),
            std::string::npos)
      << "orphans of a killed orchestrator are killed before their points restart";
  expect_same_results(results(db), reference);
  // Interrupted points continued from their checkpoints: none was started afresh.
  sw::Store store(db, sw::Database::Mode::ReadOnly);
  auto q = store.db().prepare("SELECT COUNT(*) FROM points WHERE attempts != 1");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.integer(0), 0);
  // No orphan survived to write into a run directory after the final resume.
  EXPECT_EQ(sw::kill_leftovers(db.parent_path() / "k.runs"), 0);
}

// Early stop end to end: each point runs in pieces with a look after each, stops once its
// class has settled and its row says so; kill -9 at random moments (between pieces, during a
// look) and resume end in the same rows, and the classes are those of full-length runs.
TEST(Orchestrator, EarlyStopEndsSettledRunsAndSurvivesKills) {
  TempDir tmp;
  json base = small_scene(400.0);
  base["output"] = {
      {"snapshot_interval", 10.0}, {"series_interval", 5.0}, {"checkpoint_interval", 400.0}};
  const json early{{"check_interval", 100.0}, {"persistence_time", 50.0}, {"periods", 2.0}};
  const fs::path sweep = tmp.path / "early.json", full_sweep = tmp.path / "full.json";
  write_text(sweep, json{{"base", base},
                         {"axes", kFourPoints},
                         {"run_length", early},
                         {"limits", {{"max_retries", 0}}}}
                        .dump(1));
  write_text(full_sweep, json{{"base", base}, {"axes", kFourPoints}}.dump(1));
  for (const char* d : {"ref", "killed", "full"}) fs::create_directories(tmp.path / d);
  const fs::path ref_db = tmp.path / "ref" / "r.db", db = tmp.path / "killed" / "k.db",
                 full_db = tmp.path / "full" / "f.db";
  auto r =
      run_amoeba({"sweep", sweep.string(), "--db", ref_db.string(), "--workers", "2"}, tmp.path);
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_amoeba({"sweep", full_sweep.string(), "--db", full_db.string(), "--workers", "2"},
                 tmp.path);
  ASSERT_EQ(r.code, 0) << r.err;

  const auto ended = [](const fs::path& file) {
    sw::Store store(file, sw::Database::Mode::ReadOnly);
    const auto t =
        sw::select_points(store.db(), {"point_id", "ended_by", "t_reached", "motility_class"}, {});
    std::map<std::string, std::tuple<std::string, double, std::string>> out;
    for (const auto& row : t.rows)
      out[std::get<std::string>(row[0])] = {std::get<std::string>(row[1]), std::get<double>(row[2]),
                                            std::get<std::string>(row[3])};
    return out;
  };
  const auto reference = ended(ref_db), full = ended(full_db);
  ASSERT_EQ(reference.size(), 4u);
  for (const auto& [id, e] : reference) {
    const auto& [how, t, cls] = e;
    EXPECT_EQ(how, "settled") << id;
    EXPECT_LT(t, 400) << id << ": stopped before time.end";
    EXPECT_GE(t, 200) << id << ": two persistence times after the first look";
    EXPECT_EQ(cls, std::get<2>(full.at(id))) << id << ": the class of the full-length run";
    EXPECT_EQ(std::get<0>(full.at(id)), "end");
    EXPECT_EQ(std::get<1>(full.at(id)), 400);
  }

  // The replay on the full-length runs predicts what the sweep in pieces did, point for point.
  double reached = 0, planned = 0;
  for (const auto& [id, e] : reference) {
    reached += std::get<1>(e);
    planned += std::get<1>(full.at(id));
  }
  const auto replay = run_amoeba(
      {"run-length-check", "--db", full_db.string(), "--policy", early.dump()}, tmp.path);
  ASSERT_EQ(replay.code, 0) << replay.err;
  char row[128];
  std::snprintf(row, sizeof row, "| 2 | 50 | 0.05 | 0.2 | 4 | %.1f %% |", 100 * reached / planned);
  EXPECT_NE(replay.out.find(row), std::string::npos) << row << "\n" << replay.out;
  EXPECT_NE(replay.out.find("| 0 |\n"), std::string::npos) << "no class differs\n" << replay.out;
  for (const char* bad : {R"({"periods": 0})", "{periods", R"({"check_interval": 50})"}) {
    const auto refused = run_amoeba(
        {"run-length-check", "--db", full_db.string(), "--policy", early.dump(), "--policy", bad},
        tmp.path);
    EXPECT_EQ(refused.code, 2) << bad;
    EXPECT_EQ(refused.out, "") << bad;
    EXPECT_EQ(std::count(refused.err.begin(), refused.err.end(), '\n'), 1) << refused.err;
    EXPECT_NE(refused.err.find("--policy"), std::string::npos) << refused.err;
  }

  std::mt19937 rng(20261214);
  std::uniform_int_distribution<int> delay_ms(100, 700);
  for (int round = 0; round < 10; ++round) {
    sw::Pool pool;
    const pid_t pid = start_round(pool, round, sweep, db, tmp.path);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(rng)));
    kill(pid, SIGKILL);
    while (pool.size()) pool.poll();
  }
  r = run_amoeba({"resume", "--db", db.string(), "--workers", "2"}, tmp.path);
  ASSERT_EQ(r.code, 0) << r.err;
  expect_same_results(results(db), results(ref_db));
  EXPECT_EQ(ended(db), reference);
}

// An end off the snapshot grid: the last look is at the end (its last snapshot a little
// before), the run is never looked at twice, and a class that never settles goes to the end.
TEST(Orchestrator, EarlyStopWithAnEndOffTheSnapshotGridLooksAtTheEnd) {
  TempDir tmp;
  json base = small_scene(375.0);
  base["output"] = {
      {"snapshot_interval", 10.0}, {"series_interval", 5.0}, {"checkpoint_interval", 400.0}};
  const fs::path sweep = tmp.path / "s.json", db = tmp.path / "s.db";
  write_text(sweep, json{{"base", base},
                         {"axes", {{"/reactions/k1", {2.0}}}},
                         {"run_length", {{"persistence_time", 1000.0}}}}
                        .dump(1));
  const auto r = run_amoeba({"sweep", sweep.string(), "--db", db.string()}, tmp.path);
  ASSERT_EQ(r.code, 0) << r.err;
  sw::Store store(db, sw::Database::Mode::ReadOnly);
  const auto t = sw::select_points(store.db(), {"ended_by", "t_reached", "run_dir"}, {});
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(std::get<std::string>(t.rows[0][0]), "end");
  EXPECT_DOUBLE_EQ(std::get<double>(t.rows[0][1]), 375);
  const json looks =
      json::parse(read_text(fs::path(std::get<std::string>(t.rows[0][2])) / "looks.json"));
  std::vector<double> times;
  for (const auto& l : looks) times.push_back(l["t"].get<double>());
  EXPECT_EQ(times, (std::vector<double>{100, 200, 300, 375}));
}

// `status` and `query` while a 2-worker sweep is writing: until the plan is committed a reader
// is told there is no sweep yet (exit 2, by name); from then on every call succeeds, sees every
// point exactly once, in a known state, and a finished row always carries its class (never a
// sweep caught with part of its points, never a row caught half-written).
TEST(Orchestrator, StatusAndQueryWhileASweepWritesReturnConsistentRows) {
  TempDir tmp;
  const auto sweep = write_sweep(tmp.path, 40.0, kFourPoints, json::object());
  const fs::path db = tmp.path / "w.db";
  sw::Pool pool;
  start(pool, {"sweep", sweep.string(), "--db", db.string(), "--workers", "2", "--quiet"},
        tmp.path);
  for (int i = 0; i < 1000 && !fs::exists(db); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const std::set<std::string> states{"pending", "running", "analyzing", "finished", "failed"};
  int reads = 0, finished_seen = 0;
  while (pool.size()) {
    pool.poll();
    const auto q = run_amoeba({"query", "--db", db.string(), "--columns",
                               "point_id,state,motility_class", "--format", "json"},
                              tmp.path);
    if (reads == 0 && q.code == 2 && q.err.find("is not a sweep database") != std::string::npos)
      continue;
    ASSERT_EQ(q.code, 0) << q.err;
    const json rows = json::parse(q.out);
    ASSERT_EQ(rows.size(), 4u) << q.out;
    std::set<std::string> ids;
    for (const auto& row : rows) {
      EXPECT_TRUE(ids.insert(row["point_id"].get<std::string>()).second) << "a point twice";
      const std::string state = row["state"];
      EXPECT_TRUE(states.count(state)) << state;
      if (state == "finished") {
        ++finished_seen;
        EXPECT_TRUE(row["motility_class"].is_string()) << "finished without a class: " << row;
      }
    }
    const auto st = run_amoeba({"status", "--db", db.string()}, tmp.path);
    ASSERT_EQ(st.code, 0) << st.err;
    ++reads;
  }
  EXPECT_GT(reads, 3);
  EXPECT_GT(finished_seen, 0);
  EXPECT_EQ(results(db).size(), 4u);  // each finished, each once
}

// `null` for limits or run_length is the key left out, for the plan and for every later read
// of the stored sweep file (a resume); and a refusal after the plan is stored (here --refine
// without the orchestrator watching) leaves no orchestrator that seems to have died on it.
TEST(Orchestrator, NullLimitsAreTheDefaultsAndARefusalClaimsNothing) {
  TempDir tmp;
  const fs::path sweep = tmp.path / "n.json", db = tmp.path / "n.db";
  write_text(sweep, json{{"base", small_scene(4.0)},
                         {"axes", {{"/species/a/D", {0.07}}}},
                         {"limits", nullptr},
                         {"run_length", nullptr}}
                        .dump());
  auto r = run_amoeba({"sweep", sweep.string(), "--db", db.string(), "--quiet"}, tmp.path);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(results(db).size(), 1u);
  r = run_amoeba({"resume", "--db", db.string(), "--quiet"}, tmp.path);
  EXPECT_EQ(r.code, 0) << r.err;

  const fs::path grid = tmp.path / "g.json", fresh = tmp.path / "f.db";
  write_text(grid, json{{"base", small_scene(4.0)},
                        {"axes", {{"kC", {0.0, 0.01}}, {"k_sigma", {0.0, 0.01}}}}}
                       .dump());
  r = run_amoeba({"sweep", grid.string(), "--db", fresh.string(), "--refine", "1", "--backend",
                  "slurm", "--no-wait"},
                 tmp.path);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--refine: needs the orchestrator to watch the tasks"), std::string::npos)
      << r.err;
  sw::Store store(fresh, sw::Database::Mode::ReadOnly);
  EXPECT_FALSE(store.orchestrator()) << "a refused sweep left an orchestrator row";
}

TEST(Orchestrator, SigtermStopsCleanlyAndResumeContinuesFromCheckpoints) {
  TempDir tmp;
  const auto sweep = write_sweep(tmp.path, 200.0, {{"/species/a/D", {0.07, 0.08}}}, json::object());
  const fs::path db = tmp.path / "t.db";
  sw::Pool pool;
  const pid_t pid =
      start(pool, {"sweep", sweep.string(), "--db", db.string(), "--workers", "2"}, tmp.path);
  // Stop once both engines have started (written their resolved scenes).
  for (int i = 0; i < 1000 && rows_in_state(db, "running") < 2; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  for (int i = 0; i < 1000; ++i) {
    int started = 0;
    for (const auto& e : fs::directory_iterator(tmp.path / "t.runs"))
      started += fs::exists(e.path() / "scene.json");
    if (started == 2) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGTERM);
  std::vector<sw::Outcome> done;
  while (done.empty()) done = pool.poll();
  EXPECT_EQ(done[0].code, 4) << read_text(tmp.path / "bg.stderr");
  EXPECT_EQ(rows_in_state(db, "interrupted"), 2) << read_text(tmp.path / "bg.stderr");
  for (const auto& e : fs::directory_iterator(tmp.path / "t.runs"))
    EXPECT_TRUE(fs::exists(e.path() / "checkpoint.h5")) << "workers checkpoint on SIGTERM";
  const auto r = run_amoeba({"resume", "--db", db.string()}, tmp.path);
  ASSERT_EQ(r.code, 0) << r.err;
  sw::Store store(db, sw::Database::Mode::ReadOnly);
  auto q = store.db().prepare("SELECT attempts, sim_status FROM points");
  while (q.step()) {
    EXPECT_EQ(q.integer(0), 1) << "a resumed point is not a new attempt";
    EXPECT_EQ(q.text(1), "finished");
  }
}

TEST(Orchestrator, CrashingAndHangingWorkersAreRetriedThenFailedWhileOthersFinish) {
  TempDir tmp;
  const json faults = {{"/effects/fault",
                        {{{"kind", "segfault"}, {"at", 0.5}},
                         {{"kind", "abort"}, {"at", 0.5}},
                         {{"kind", "hang"}, {"at", 0.5}},
                         {{"kind", "abort"}, {"at", 1e6}}}}};  // never fires: a healthy point
  const auto sweep = write_sweep(tmp.path, 2.0, faults, {{"max_retries", 1}, {"timeout_s", 4}});
  const fs::path db = tmp.path / "f.db";
  const auto r =
      run_amoeba({"sweep", sweep.string(), "--db", db.string(), "--workers", "2"}, tmp.path);
  ASSERT_EQ(r.code, amoeba::kExitPointsFailed) << r.err;
  sw::Store store(db, sw::Database::Mode::ReadOnly);
  auto q = store.db().prepare(
      "SELECT json_extract(axes_json, '$./effects/fault.kind'), json_extract(axes_json, "
      "'$./effects/fault.at'), state, attempts, sim_status, reason, log_tail FROM points");
  int rows = 0;
  while (q.step()) {
    ++rows;
    const std::string kind = q.text(0), reason = q.text(5);
    SCOPED_TRACE(kind + " at " + q.text(1));
    if (*q.real(1) > 1e5) {
      EXPECT_EQ(q.text(2), "finished");
      EXPECT_EQ(q.integer(3), 1);
      continue;
    }
    EXPECT_EQ(q.text(2), "failed");
    EXPECT_EQ(q.integer(3), 2) << "one retry, then failed";
    const std::string signal_name = kind == "segfault" ? "SIGSEGV" : "SIGABRT";
    if (kind != "hang") {
      EXPECT_NE(reason.find(signal_name), std::string::npos) << reason;
    }
    if (kind == "hang") {
      EXPECT_EQ(q.text(4), "timeout");
      EXPECT_NE(reason.find("timeout"), std::string::npos) << reason;
    } else {
      EXPECT_EQ(q.text(4), "crashed");
    }
  }
  EXPECT_EQ(rows, 4);
  const auto status = run_amoeba({"status", "--db", db.string()}, tmp.path);
  EXPECT_NE(status.out.find("3 failed"), std::string::npos) << status.out;
  EXPECT_NE(status.out.find("SIGSEGV"), std::string::npos) << status.out;
}

// A point that goes numerically unstable at `fast` (forced on grids of at most 48 cells, the
// fast preset's) is re-run afresh at `default` and finishes there; its row records the preset
// that succeeded, the others keep theirs. No retry is spent on it (max_retries 0).
TEST(Orchestrator, APointUnstableAtFastSucceedsAtDefaultAndItsRowSaysSo) {
  TempDir tmp;
  json base = small_scene(2.0);
  base["preset"] = "fast";
  base["domain"].erase("N");  // the preset chooses it: 48 at fast, 64 at default
  base["effects"]["fault"] = {{"kind", "unstable"}, {"at", 0.5}, {"max_N", 1 << 20}};
  const fs::path sweep = tmp.path / "finer.json";
  write_text(sweep, json{{"base", base},
                         {"axes", {{"/effects/fault/max_N", {2, 48}}}},
                         {"limits", {{"max_retries", 0}}}}
                        .dump());
  const fs::path db = tmp.path / "finer.db";
  const auto r = run_amoeba({"sweep", sweep.string(), "--db", db.string(), "--quiet"}, tmp.path);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("re-run afresh at the finer preset 'default'"), std::string::npos) << r.err;
  sw::Store store(db, sw::Database::Mode::ReadOnly);
  auto q = store.db().prepare(
      "SELECT json_extract(axes_json, '$./effects/fault/max_N'), state, attempts, preset, "
      "json_extract(scene_json, '$.preset'), run_dir FROM points ORDER BY 1");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.integer(0), 2);  // never fires
  EXPECT_EQ(q.text(1), "finished");
  EXPECT_EQ(q.integer(2), 1);
  EXPECT_EQ(q.text(3), "fast");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.integer(0), 48);
  EXPECT_EQ(q.text(1), "finished");
  EXPECT_EQ(q.integer(2), 2) << "one attempt at fast, one at default";
  EXPECT_EQ(q.text(3), "default");
  EXPECT_EQ(q.text(4), "fast") << "the planned scene (and so the point id) is unchanged";
  // The run that finished is the finer one: its resolved scene says so.
  const json ran = json::parse(read_text(fs::path(q.text(5)) / "scene.json"));
  EXPECT_EQ(ran["preset"], "default");
  EXPECT_EQ(ran["domain"]["N"], 64);
  EXPECT_FALSE(q.step());
  const auto status = run_amoeba({"status", "--db", db.string()}, tmp.path);
  EXPECT_NE(status.out.find("re-run at a finer preset after a numerical instability: 1 (fast -> "
                            "default)"),
            std::string::npos)
      << status.out;
}

// Replicates: the database counts each cell's outcomes (view class_frequencies), the plot
// draws one marker per cell with the majority and its probability, and the same seed gives
// the same run (a second sweep of the same file reproduces every class and metric).
TEST(Orchestrator, ReplicatesAreCountedPerCellAndTheSameSeedGivesTheSameClass) {
  TempDir tmp;
  json base = small_scene(4.0);
  base["initial"]["perturbation"] = {{"species", "a"}, {"noise", 0.05}};
  base["mechanics"] = {{"kC", 0.0}, {"k_sigma", 0.0}};  // a diagram's axes (unused when frozen)
  const fs::path sweep = tmp.path / "rep.json";
  write_text(sweep,
             json{{"base", base}, {"axes", {{"kC", {0.0, 0.01}}, {"replicates", 3}}}}.dump());
  const fs::path db1 = tmp.path / "a" / "rep.db", db2 = tmp.path / "b" / "rep.db";
  for (const auto& db : {db1, db2}) {
    fs::create_directories(db.parent_path());
    const auto r = run_amoeba(
        {"sweep", sweep.string(), "--db", db.string(), "--quiet", "--workers", "2"}, tmp.path);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  expect_same_results(results(db2), results(db1));
  // The noise differs between seeds: replicates are distinct runs (one value per seed, as kC
  // does nothing to a frozen cell).
  std::set<double> polarities;
  for (const auto& [id, a] : results(db1))
    polarities.insert(a["metrics"]["mean_polarity"].get<double>());
  EXPECT_EQ(polarities.size(), 3u);
  // Make one replicate of the kC = 0.01 cell disagree, as a seed could.
  {
    sw::Store store(db1, sw::Database::Mode::ReadWrite);
    store.db().exec(
        "UPDATE points SET motility_class = 'persistent_runner' WHERE point_id = (SELECT point_id "
        "FROM points WHERE kC = 0.01 ORDER BY ordinal "
        "LIMIT 1)");
  }
  const auto q =
      run_amoeba({"query", "--db", db1.string(), "--frequencies", "--format", "json"}, tmp.path);
  ASSERT_EQ(q.code, 0) << q.err;
  const json rows = json::parse(q.out);
  ASSERT_EQ(rows.size(), 3u) << rows;  // kC 0: 3 stationary; kC 0.01: 2 stationary, 1 persistent
  int total = 0;
  for (const auto& row : rows) {
    EXPECT_EQ(row["replicates"], 3);
    total += row["runs"].get<int>();
    if (row["outcome"] == "persistent_runner") {
      EXPECT_NEAR(row["frequency"].get<double>(), 1.0 / 3, 1e-12);
    }
  }
  EXPECT_EQ(total, 6);
  const fs::path png = tmp.path / "rep.png";
  const auto plot =
      run_amoeba({"plot", "phase-diagram", "--db", db1.string(), "-o", png.string()}, tmp.path);
  ASSERT_EQ(plot.code, 0) << plot.err;
  EXPECT_TRUE(fs::exists(png));
  const json cells = json::parse(plot.out)["replicated_cells"];
  ASSERT_EQ(cells.size(), 2u) << plot.out;
  for (const auto& cell : cells) {
    EXPECT_EQ(cell["replicates"], 3);
    EXPECT_EQ(cell["majority"], "stationary");
    EXPECT_NEAR(cell["probability"].get<double>(), cell["kC"] == 0.0 ? 1.0 : 2.0 / 3, 1e-12)
        << cell;
  }
  // The legend counts cells, not runs.
  EXPECT_EQ(json::parse(plot.out)["counts"]["stationary"], 2) << plot.out;
}

// Refinement through the real orchestrator: a 3 x 3 grid whose top row is made another class
// (as a border would) gets the 9 new points of its two split cells, runs them, and a second
// `resume --refine` finds nothing left to add.
TEST(Orchestrator, RefineSplitsTheCellsWhoseCornersDifferAndResumesIdempotently) {
  TempDir tmp;
  json base = small_scene(1.0);
  base["mechanics"] = {{"kC", 0.0}, {"k_sigma", 0.0}};
  const fs::path sweep = tmp.path / "ref.json";
  write_text(sweep, json{{"base", base},
                         {"axes", {{"kC", {0.0, 0.02, 0.04}}, {"k_sigma", {-0.02, 0.0, 0.02}}}}}
                        .dump());
  const fs::path db = tmp.path / "ref.db";
  ASSERT_EQ(run_amoeba({"sweep", sweep.string(), "--db", db.string(), "--quiet"}, tmp.path).code,
            0);
  {
    sw::Store store(db, sw::Database::Mode::ReadWrite);
    store.db().exec("UPDATE points SET motility_class = 'persistent_runner' WHERE kC = 0.04");
  }
  const auto r = run_amoeba({"resume", "--db", db.string(), "--quiet", "--refine", "1"}, tmp.path);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("refinement: 9 new point(s)"), std::string::npos) << r.err;
  std::set<std::pair<double, double>> added;
  {
    sw::Store store(db, sw::Database::Mode::ReadOnly);
    auto q = store.db().prepare("SELECT kC, k_sigma, state FROM points WHERE ordinal >= 9");
    while (q.step()) {
      added.insert({*q.real(0), *q.real(1)});
      EXPECT_EQ(q.text(2), "finished");
    }
  }
  const std::set<std::pair<double, double>> expected{{0.02, -0.01}, {0.02, 0.01},  {0.03, -0.02},
                                                     {0.03, -0.01}, {0.03, 0.0},   {0.03, 0.01},
                                                     {0.03, 0.02},  {0.04, -0.01}, {0.04, 0.01}};
  EXPECT_EQ(added, expected);
  const auto again =
      run_amoeba({"resume", "--db", db.string(), "--quiet", "--refine", "1"}, tmp.path);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(again.err.find("refinement:"), std::string::npos) << again.err;
  EXPECT_EQ(results(db).size(), 18u);
  // A sweep without both axes cannot be refined: refused by name, exit 2.
  const auto one_axis =
      write_sweep(tmp.path, 1.0, {{"/species/a/D", {0.07, 0.08}}}, json::object());
  const auto bad = run_amoeba(
      {"sweep", one_axis.string(), "--db", (tmp.path / "x.db").string(), "--refine", "1"},
      tmp.path);
  EXPECT_EQ(bad.code, 2) << bad.err;
  EXPECT_NE(bad.err.find("--refine: the sweep needs a kC and a k_sigma axis"), std::string::npos)
      << bad.err;
  EXPECT_FALSE(fs::exists(tmp.path / "x.db")) << "refused before anything is written";
}

// Refinement points are checked like the sweep's own before any is added: a group whose stored
// scene would now be too short to classify refuses the refinement, exit 2, nothing added.
TEST(Orchestrator, RefinementPointsAreCheckedBeforeAnyIsAdded) {
  TempDir tmp;
  json base = small_scene(1.0);
  base["mechanics"] = {{"kC", 0.0}, {"k_sigma", 0.0}};
  const fs::path sweep = tmp.path / "ref.json";
  write_text(
      sweep,
      json{{"base", base}, {"axes", {{"kC", {0.0, 0.02}}, {"k_sigma", {0.0, 0.02}}}}}.dump());
  const fs::path db = tmp.path / "ref.db";
  ASSERT_EQ(run_amoeba({"sweep", sweep.string(), "--db", db.string(), "--quiet"}, tmp.path).code,
            0);
  {
    sw::Store store(db, sw::Database::Mode::ReadWrite);
    store.db().exec("UPDATE points SET motility_class = 'persistent_runner' WHERE kC = 0.02");
    store.db().exec("UPDATE points SET scene_json = json_set(scene_json, '$.time.end', 0.3)");
  }
  const auto r = run_amoeba({"resume", "--db", db.string(), "--quiet", "--refine", "1"}, tmp.path);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("sweep.base: at point kC="), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("time.end 0.3 s at output.snapshot_interval 0.1 s gives 4 snapshots"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("refinement:"), std::string::npos) << r.err;
  sw::Store store(db, sw::Database::Mode::ReadOnly);
  EXPECT_EQ(store.counts()[sw::PointState::Finished], 4);
  EXPECT_EQ(store.counts().size(), 1u) << "no point added";
}

// A scene the engine would refuse is refused at load, in-process, with the engine's message:
// no point of the sweep runs (the healthy one neither), nothing is written.
TEST(Orchestrator, ABadSceneIsRefusedAtLoadWithTheEngineMessage) {
  TempDir tmp;
  const auto sweep = write_sweep(tmp.path, 2.0, {{"/domain/N", {32, -4}}}, {{"max_retries", 3}});
  const fs::path db = tmp.path / "b.db";
  expect_refused({"sweep", sweep.string(), "--db", db.string(), "--quiet"}, tmp.path,
                 "sweep.axes./domain/N: at point /domain/N=-4: scene.domain.N:");
  EXPECT_FALSE(fs::exists(db));
  EXPECT_FALSE(fs::exists(tmp.path / "b.runs"));
}

// Exit codes that tell the truth: a sweep holding failed points exits kExitPointsFailed from
// every command that ends it (sweep, resume, reclassify, collect); a model stop (ill_posed) is
// an outcome and leaves 0; a run file reclassify cannot read fails its point.
TEST(Orchestrator, FailedPointsMakeEveryOrchestratingCommandExitFiveModelStopsDoNot) {
  TempDir tmp;
  const auto sweep = write_sweep(tmp.path, 2.0, {{"/species/a/D", {0.07, 0.08}}}, json::object());
  const fs::path db = tmp.path / "x.db";
  ASSERT_EQ(run_amoeba({"sweep", sweep.string(), "--db", db.string(), "--quiet"}, tmp.path).code,
            0);
  std::vector<sw::PointRow> rows;
  {
    sw::Store store(db, sw::Database::Mode::ReadWrite);
    rows = store.rows_in({sw::PointState::Finished});
    ASSERT_EQ(rows.size(), 2u);
    store.update(rows[0].id, sw::PointState::Failed, {{"sim_status", sw::kIllPosed}});
  }
  for (const char* command : {"resume", "collect"}) {
    const auto r = run_amoeba({command, "--db", db.string()}, tmp.path);
    EXPECT_EQ(r.code, 0) << command << ": " << r.err;
    EXPECT_NE(r.err.find("1 ill-posed"), std::string::npos) << r.err;
  }
  // A broken run file: reclassify records the point's failure and says so by its exit code.
  write_text(rows[1].run_dir / "run.h5", "not HDF5");
  const auto re = run_amoeba({"reclassify", "--db", db.string()}, tmp.path);
  EXPECT_EQ(re.code, amoeba::kExitPointsFailed) << re.err;
  EXPECT_EQ(rows_in_state(db, "failed"), 2);
  for (const char* command : {"resume", "collect"})
    EXPECT_EQ(run_amoeba({command, "--db", db.string()}, tmp.path).code, amoeba::kExitPointsFailed)
        << command;
}

TEST(Orchestrator, ASecondOrchestratorOnTheSameDatabaseIsRefused) {
  TempDir tmp;
  const auto sweep = write_sweep(tmp.path, 30.0, {{"/species/a/D", {0.07}}}, json::object());
  const fs::path db = tmp.path / "l.db";
  sw::Pool pool;
  start(pool, {"sweep", sweep.string(), "--db", db.string(), "--quiet"}, tmp.path);
  // Wait until the first one has claimed the database.
  for (int i = 0; i < 500 && rows_in_state(db.string(), "running") == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  for (const std::vector<std::string>& second :
       {std::vector<std::string>{"resume", "--db", db.string()},
        std::vector<std::string>{"sweep", sweep.string(), "--db", db.string()},
        std::vector<std::string>{"reclassify", "--db", db.string()}}) {
    const auto r = run_amoeba(second, tmp.path);
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("refusing: orchestrator pid"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("is already working on"), std::string::npos) << r.err;
  }
  std::vector<sw::Outcome> done;
  while (done.empty()) done = pool.poll();
  EXPECT_EQ(done[0].code, 0) << read_text(tmp.path / "bg.stderr");
  EXPECT_EQ(rows_in_state(db, "finished"), 1);
}

TEST(Orchestrator, ResumeRefusesToMixEngineBuildsAndReclassifyReanalyses) {
  TempDir tmp;
  const auto sweep = write_sweep(tmp.path, 4.0, {{"/species/a/D", {0.07, 0.08}}}, json::object());
  const fs::path db = tmp.path / "e.db";
  ASSERT_EQ(run_amoeba({"sweep", sweep.string(), "--db", db.string(), "--quiet"}, tmp.path).code,
            0);
  std::string before;
  {
    sw::Store store(db, sw::Database::Mode::ReadWrite);
    const auto rows = store.rows_in({sw::PointState::Finished});
    ASSERT_EQ(rows.size(), 2u);
    // Pretend another build made one point, and that an old classifier labelled the other.
    store.update(rows[0].id, {{"engine_version", "v0-old (Debug)"}});
    store.update(rows[1].id, {{"classifier_version", "stale"}, {"motility_class", "stale"}});
    store.add_points({{"0000000000000000", small_scene(4.0), json::object()}},
                     db.parent_path() / "e.runs");
  }
  const auto refused = run_amoeba({"resume", "--db", db.string()}, tmp.path);
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.err.find("engine build 'v0-old (Debug)'"), std::string::npos) << refused.err;
  EXPECT_EQ(rows_in_state(db, "pending"), 1) << "nothing ran";
  const auto allowed =
      run_amoeba({"resume", "--db", db.string(), "--allow-engine-change"}, tmp.path);
  EXPECT_EQ(allowed.code, 0) << allowed.err;
  EXPECT_EQ(rows_in_state(db, "finished"), 3);

  const auto mtime = fs::last_write_time(tmp.path / "e.runs" / "0000000000000000" / "run.h5");
  const auto re = run_amoeba({"reclassify", "--db", db.string()}, tmp.path);
  ASSERT_EQ(re.code, 0) << re.err;
  sw::Store store(db, sw::Database::Mode::ReadOnly);
  auto q = store.db().prepare("SELECT classifier_version, motility_class, state FROM points");
  while (q.step()) {
    EXPECT_NE(q.text(0), "stale");
    EXPECT_NE(q.text(1), "stale");
    EXPECT_EQ(q.text(2), "finished");
  }
  EXPECT_EQ(fs::last_write_time(tmp.path / "e.runs" / "0000000000000000" / "run.h5"), mtime)
      << "reclassify must not simulate again";
}

}  // namespace
