// The real `amoeba analyze` binary: JSON with the keys the sweep reads, and exit code 2 with
// one line on stderr for a file it cannot use.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/synthetic_run.hpp"
#include "common/amoeba_process.hpp"

namespace amoeba::analysis {
namespace {

// `amoeba analyze ARGS...`.
testing::AmoebaResult run_cli(std::vector<std::string> args) {
  args.insert(args.begin(), "analyze");
  return testing::run_amoeba(args);
}

TEST(Cli, PrintsTheResultAsJson) {
  const std::string path = synthetic::temp_path("cli_run");
  std::vector<synthetic::Frame> frames;
  for (int k = 0; k <= 60; ++k) {
    synthetic::Frame f;
    f.t = 10.0 * k;
    f.centre = Vec2(5 + 0.1 * f.t, 15);
    frames.push_back(f);
  }
  synthetic::write_run(path, {30, 48}, {4, 1.5, 2}, frames);
  const testing::AmoebaResult o = run_cli({path, "--window", "400"});
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const nlohmann::json j = nlohmann::json::parse(o.out);
  for (const char* key : {"classifier_version", "motility_class", "margin", "shape", "rd_pattern",
                          "rd_period", "window", "metrics", "features", "status"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key :
       {"mean_speed", "net_displacement", "path_length", "straightness", "mean_elongation",
        "mean_polarity", "turning_rate", "vacf_first_zero", "cortical_flow", "cytosolic_flow"})
    EXPECT_TRUE(j.at("metrics").contains(key)) << key;
  EXPECT_EQ(j.at("motility_class"), "persistent_runner");
  EXPECT_DOUBLE_EQ(j.at("window")[0].get<double>(), 200);
  EXPECT_DOUBLE_EQ(j.at("window")[1].get<double>(), 600);
  EXPECT_NEAR(j.at("metrics").at("mean_speed").get<double>(), 0.1, 1e-3);
}

TEST(Cli, GarbageFileIsBadInputWithOneLine) {
  const std::string path = synthetic::temp_path("cli_garbage");
  std::ofstream(path) << "garbage\n";
  const testing::AmoebaResult o = run_cli({path});
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_TRUE(o.out.empty());
  ASSERT_FALSE(o.err.empty());
  EXPECT_EQ(o.err.find('\n'), o.err.size() - 1) << o.err;
  EXPECT_NE(o.err.find("amoeba analyze"), std::string::npos);
}

TEST(Cli, BadArgumentsAreBadInput) {
  EXPECT_EQ(run_cli({}).exit_code, 2);
  EXPECT_EQ(run_cli({"x.h5", "--window", "-3"}).exit_code, 2);
  EXPECT_EQ(run_cli({"x.h5", "--bogus"}).exit_code, 2);
  const testing::AmoebaResult help = run_cli({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--window"), std::string::npos);
}

}  // namespace
}  // namespace amoeba::analysis
