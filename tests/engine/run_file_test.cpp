// The run file and the CLI contract: what a finished run writes, how an instability is
// reported (exit 3, status and reason in the file, file readable), and that a non-finite value
// stops the step loop with a named reason.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "io/diagnostics.hpp"
#include "io/h5.hpp"
#include "scene_fixture.hpp"

namespace amoeba {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json short_scene() {
  return testing::patched(
      testing::preliminary_scene(),
      {{"domain", {{"N", 32}}},
       {"time", {{"end", 10.0}}},
       {"output",
        {{"snapshot_interval", 2.5}, {"series_interval", 0.5}, {"checkpoint_interval", 5.0}}}});
}

TEST(RunFile, FinishedRunHoldsSeriesSnapshotsSceneVersionTimersAndXdmf) {
  const fs::path dir = testing::scratch_dir("runfile");
  const auto r = testing::run_amoeba(
      {"run", testing::write_json(dir / "s.json", short_scene()), "--out", (dir / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("steps/s"), std::string::npos) << "progress on stderr";
  auto f = h5::open_file((dir / "out" / "run.h5").string(), h5::Mode::read);
  const hid_t id = f.get();
  EXPECT_EQ(h5::read_attr_string(id, "status"), "finished");
  EXPECT_EQ(h5::read_attr_string(id, "format"), "amoeba-run/2");
  EXPECT_FALSE(h5::read_attr_string(id, "engine_version").empty());
  const json scene = json::parse(h5::read_attr_string(id, "scene"));
  EXPECT_EQ(scene["domain"]["N"], 32);
  EXPECT_EQ(scene, json::parse(std::ifstream(dir / "out" / "scene.json")));
  for (const auto& c : kSeriesColumns) EXPECT_EQ(h5::dims(id, "/timeseries/" + c)[0], 21u) << c;
  const auto t = h5::read_all(id, "/snapshots/t");
  ASSERT_EQ(t.size(), 5u);
  EXPECT_DOUBLE_EQ(t.back(), 10.0);
  EXPECT_EQ(h5::dims(id, "/snapshots/phi"), (std::vector<hsize_t>{5, 32, 32}));
  EXPECT_FALSE(h5::exists(id, "/snapshots/vx")) << "no velocity in a frozen scene";
  auto timers = h5::open_group(id, "/effects/diffusion");
  EXPECT_GT(h5::read_attr_double(timers.get(), "calls"), 0);
  std::stringstream xdmf;
  xdmf << std::ifstream(dir / "out" / "run.xdmf").rdbuf();
  std::size_t grids = 0;
  for (std::size_t p = 0; (p = xdmf.str().find("GridType=\"Uniform\"", p)) != std::string::npos;
       ++p)
    ++grids;
  EXPECT_EQ(grids, 5u);
  fs::remove_all(dir);
}

TEST(RunFile, InstabilityExitsThreeWithTheNamedReasonInAReadableFile) {
  const fs::path dir = testing::scratch_dir("unstable");
  // dt just under the reaction limit of the initial state: the limit shrinks as the patch
  // forms, and the run must stop naming it rather than produce negative concentrations.
  json j = short_scene();
  j["effects"]["diffusion"]["scheme"] = "implicit";
  j["time"] = {{"end", 60.0}, {"dt", 0.0099}};
  const auto r = testing::run_amoeba(
      {"run", testing::write_json(dir / "s.json", j), "--out", (dir / "out").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("unstable: time: explicit dt"), std::string::npos) << r.output;
  auto f = h5::open_file((dir / "out" / "run.h5").string(), h5::Mode::read);
  EXPECT_EQ(h5::read_attr_string(f.get(), "status"), "unstable");
  EXPECT_NE(h5::read_attr_string(f.get(), "stop_reason").find("reactions"), std::string::npos);
  EXPECT_GT(h5::dims(f.get(), "/timeseries/t")[0], 0u);
  // For programs: the outcome and its cause (numerical: a finer preset may get through).
  const json progress = json::parse(std::ifstream(dir / "out" / "progress.json"));
  EXPECT_EQ(progress["state"], "unstable");
  EXPECT_EQ(progress["cause"], "numerical");
  fs::remove_all(dir);
}

TEST(RunFile, NonFiniteValueStopsTheStepWithANamedReason) {
  Simulation sim(testing::scene_from(short_scene()));
  sim.step(1e-3);
  sim.state().C[kSubstrate][100] = std::numeric_limits<double>::quiet_NaN();
  try {
    sim.step(1e-3);
    FAIL() << "a NaN must stop the run";
  } catch (const Instability& e) {
    EXPECT_NE(std::string(e.what()).find("is not finite"), std::string::npos) << e.what();
  }
}

TEST(RunFile, ArgumentErrorsAreBadInput) {
  EXPECT_EQ(testing::run_amoeba({"run"}).exit_code, 2);
  EXPECT_EQ(testing::run_amoeba({"run", "a.json"}).exit_code, 2);
  EXPECT_EQ(testing::run_amoeba({"run", "--bogus"}).exit_code, 2);
  EXPECT_EQ(testing::run_amoeba({"run", "--resume", "/nonexistent"}).exit_code, 2);
  const auto help = testing::run_amoeba({"run", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("--resume"), std::string::npos);
}

// `amoeba xdmf DIR` writes the sidecar the run itself wrote; what is not a run is refused.
TEST(RunFile, XdmfCommandRewritesTheSidecarAndRefusesWhatIsNotARun) {
  const fs::path dir = testing::scratch_dir("xdmf");
  ASSERT_EQ(testing::run_amoeba({"run", testing::write_json(dir / "s.json", short_scene()), "--out",
                                 (dir / "out").string(), "--quiet"})
                .exit_code,
            0);
  const auto text = [](const fs::path& file) {
    std::stringstream s;
    s << std::ifstream(file).rdbuf();
    return s.str();
  };
  const std::string written = text(dir / "out" / "run.xdmf");
  fs::remove(dir / "out" / "run.xdmf");
  const auto r = testing::run_amoeba({"xdmf", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(text(dir / "out" / "run.xdmf"), written);
  for (const auto& [what, args] : std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"no run file ", {"xdmf", dir.string()}},
           {"required", {"xdmf"}},
           {"cannot open", {"xdmf", (dir / "bad").string()}}}) {
    fs::create_directories(dir / "bad");
    std::ofstream(dir / "bad" / "run.h5") << "not HDF5";
    const auto bad = testing::run_amoeba(args);
    EXPECT_EQ(bad.exit_code, 2) << what;
    EXPECT_NE(bad.err.find(what), std::string::npos) << bad.err;
    EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
  }
  EXPECT_FALSE(fs::exists(dir / "bad" / "run.xdmf"));
  EXPECT_FALSE(fs::exists(dir / "bad" / "run.xdmf.tmp"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace amoeba
