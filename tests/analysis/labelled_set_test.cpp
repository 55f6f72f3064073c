// The classifier on real runs: the labelled set in tests/analysis/labelled (classifier series
// of 1000 s engine runs, each labelled by looking at its plots, the reason written down), and
// the series format that carries them (it must give the analysis's class exactly).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "analysis/analyze.hpp"
#include "analysis/classifier_series.hpp"
#include "analysis/labelled_set.hpp"
#include "analysis/synthetic_run.hpp"
#include "input/input_error.hpp"
#include "io/h5.hpp"

namespace amoeba::analysis {
namespace {

const std::string kLabelled = std::string(AMOEBA_SOURCE_DIR) + "/tests/analysis/labelled";

// The agreement reached (results/classifier-labelled.md): fewer fails. The tuning set's
// agreement is in-sample and not pinned. The seven held-out batches labelled before version 6
// (238 runs) were in view when version 4, 5 or 6 was chosen (seen_by): their agreement is
// pinned apart from the held-out set's, as a guard.
constexpr int kSeenAgreementReached = 190;       // of 238 (classifier version 6)
constexpr int kSeenShapeAgreementReached = 119;  // of the same 238
// The held-out set of version 6: the eighth and ninth batches, labelled after it was fixed.
constexpr int kHeldOutAgreementReached = 54;       // of 58
constexpr double kHeldOutKappaReached = 0.89;      // 0.898
constexpr int kHeldOutShapeAgreementReached = 18;  // of the same 58

// Runs of sweeps with early stop end where their class had settled (400 s at the earliest
// here); the others cover the classifier's whole 1000 s window.
TEST(LabelledSet, HoldsRealRunsOfAtLeastFourHundredSecondsWithTheirReasons) {
  const LabelledCheck check = check_labelled_set(kLabelled);
  ASSERT_GE(check.runs.size(), 100u);
  std::set<std::string> files, labels;
  for (const auto& r : check.runs) {
    EXPECT_GE(r.duration, 395.0) << r.series;
    EXPECT_GE(r.reason.size(), 20u) << r.series << ": a reason says what the plots show";
    EXPECT_TRUE(files.insert(r.series).second) << r.series << " listed twice";
    labels.insert(r.label);
  }
  EXPECT_GE(labels.size(), 4u) << "the set should cover the classes the engine produces";
}

TEST(LabelledSet, ClassifierReproducesTheHeldOutLabelsAtTheLevelReached) {
  const LabelledCheck check = check_labelled_set(kLabelled);
  RecordProperty("held_out_agreement", std::to_string(check.agree(kHeldOutSet)) + "/" +
                                           std::to_string(check.in(kHeldOutSet).size()));
  RecordProperty("tuning_agreement_in_sample", std::to_string(check.agree(kTuningSet)) + "/" +
                                                   std::to_string(check.in(kTuningSet).size()));
  RecordProperty("held_out_shape_agreement",
                 std::to_string(check.shape_agree(kHeldOutSet)) + "/" +
                     std::to_string(check.shapes_in(kHeldOutSet).size()));
  EXPECT_GE(check.agree(kHeldOutSet), kHeldOutAgreementReached) << check.markdown();
  EXPECT_GE(check.kappa(kHeldOutSet), kHeldOutKappaReached) << check.markdown();
  // Every class the engine produces has labels among the held-out runs.
  std::set<std::string> held_out_labels;
  for (const LabelledRun* r : check.in(kHeldOutSet)) held_out_labels.insert(r->label);
  for (const char* c :
       {"stationary", "persistent_runner", "alternating_runner", "circular_runner", "run_and_turn"})
    EXPECT_TRUE(held_out_labels.count(c)) << "no held-out run labelled " << c;
  EXPECT_GE(check.shape_agree(kHeldOutSet), kHeldOutShapeAgreementReached) << check.markdown();
  EXPECT_GE(check.agree(kSeenSet), kSeenAgreementReached) << check.markdown();
  EXPECT_GE(check.shape_agree(kSeenSet), kSeenShapeAgreementReached) << check.markdown();
  EXPECT_FALSE(check.split_rule.empty());
}

// Cohen's kappa on a confusion of known value: 10 runs, labels 5 A and 5 B, the classifier
// right on 4 A and 3 B: observed 0.7; chance 0.5 x 0.6 + 0.5 x 0.4 = 0.5; kappa 0.4.
TEST(LabelledSet, KappaIsAgreementBeyondChance) {
  LabelledCheck check;
  const auto add = [&](const char* label, const char* predicted, int n) {
    for (int i = 0; i < n; ++i) {
      LabelledRun r;
      r.label = label;
      r.predicted = predicted;
      r.set = kHeldOutSet;
      check.runs.push_back(r);
    }
  };
  add("stationary", "stationary", 4);
  add("stationary", "persistent_runner", 1);
  add("persistent_runner", "persistent_runner", 3);
  add("persistent_runner", "stationary", 2);
  EXPECT_EQ(check.agree(kHeldOutSet), 7);
  EXPECT_NEAR(check.kappa(kHeldOutSet), 0.4, 1e-12);
  EXPECT_EQ(check.kappa(kTuningSet), 0.0);  // empty set
  // Every run right: kappa 1; an undetermined answer is a class of its own, never a match.
  for (auto& r : check.runs) r.predicted = r.label;
  EXPECT_NEAR(check.kappa(kHeldOutSet), 1.0, 1e-12);
  check.runs[0].predicted = "undetermined";
  EXPECT_LT(check.kappa(kHeldOutSet), 1.0);
}

// The two readings of the stationary definition, counted per group: the current reading's
// agreement is in its column, the other reading's in the other.
TEST(LabelledSet, BothReadingsOfStationaryAreCountedPerGroup) {
  LabelledCheck check;
  const auto add = [&](const char* set, const char* seen, const char* label, const char* now,
                       const char* other) {
    LabelledRun r;
    r.set = set;
    r.seen_by = seen;
    r.label = label;
    r.predicted = now;
    r.predicted_other_reading = other;
    check.runs.push_back(r);
  };
  add(kHeldOutSet, "", "stationary", "stationary", "alternating_runner");
  add(kHeldOutSet, "", "alternating_runner", "stationary", "alternating_runner");
  add(kHeldOutSet, "", "alternating_runner", "stationary", "alternating_runner");
  add(kSeenSet, "4", "stationary", "stationary", "stationary");
  const std::string md = check.readings_markdown();  // classified by the footprint reading
  EXPECT_NE(md.find("| held out | 3 | 1 | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| held out, seen by version 4 | 1 | 1 | 1 |"), std::string::npos) << md;
  check.literal_reading = true;  // classified by the literal reading: the columns swap
  const std::string literal = check.readings_markdown();
  EXPECT_NE(literal.find("| held out | 3 | 2 | 1 |"), std::string::npos) << literal;
  check.runs[0].predicted_other_reading = "stationary";
  EXPECT_NE(check.readings_markdown().find("| held out | 3 | 3 | 1 |"), std::string::npos);
  check.literal_reading = false;
  EXPECT_NE(check.readings_markdown().find("| held out | 3 | 1 | 3 |"), std::string::npos);
}

// The series file is the analysis's own input: classifying it gives the same class, margin and
// features as analysing the run.
TEST(ClassifierSeries, RoundTripGivesTheAnalysisClassExactly) {
  using synthetic::Frame;
  std::vector<Frame> frames;
  for (int i = 0; i <= 120; ++i) {
    Frame f;
    f.t = 10.0 * i;
    const double angle = 2 * synthetic::kPi * f.t / 400;
    f.centre = Vec2(15 + 8 * std::cos(angle), 15 + 8 * std::sin(angle));
    f.body_angle = angle + synthetic::kPi / 2;
    f.patch_angle = angle + synthetic::kPi / 2;
    frames.push_back(f);
  }
  const std::string run = synthetic::temp_path("series_run");
  synthetic::write_run(run, {30, 48}, {4, 1.3, 2}, frames);
  const AnalysisResult r = analyze_run(run);
  const std::string file = synthetic::temp_path("series");
  write_classifier_series(file, r.series, {{"what", "test"}});
  const ClassifierSeries s = read_classifier_series(file);
  ASSERT_EQ(s.t.size(), r.samples);
  const Classification c = classify(series_features(s, {}).motility, {});
  EXPECT_EQ(c.motility_class, r.classification.motility_class);
  EXPECT_EQ(c.margin, r.classification.margin);
  EXPECT_EQ(series_features(s, {}).rd.kind, r.rd.kind);
  EXPECT_EQ(r.classification.motility_class, "circular_runner");
  // The shape descriptors travel too: the shape rules on them give the analysis's shape.
  ASSERT_EQ(s.shape.size(), r.samples);
  EXPECT_EQ(run_shape(s.shape, {}), r.shape);
  EXPECT_FALSE(r.shape.empty());
}

// A held-out run whose label was in view when this classifier version was chosen (seen_by) is
// reported apart, never as held-out; without seen_by it stays held-out.
TEST(LabelledSet, ARunSeenByThisVersionIsNoLongerHeldOut) {
  const auto dir = std::filesystem::path(synthetic::temp_path("labelled_seen"));
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(kLabelled + "/rotation_kC0_ks+0.h5", dir / "a.h5",
                             std::filesystem::copy_options::overwrite_existing);
  std::filesystem::copy_file(kLabelled + "/rotation_kC0_ks+0.h5", dir / "b.h5",
                             std::filesystem::copy_options::overwrite_existing);
  std::ofstream(dir / "labels.json")
      << R"({"split": {"rule": "r"}, "runs": [)"
      << R"({"series": "a.h5", "label": "stationary", "reason": "r", "set": "held_out"},)"
      << R"({"series": "b.h5", "label": "stationary", "reason": "r", "set": "held_out", )"
      << R"("seen_by": ")" << kClassifierVersion << R"("}]})";
  const LabelledCheck check = check_labelled_set(dir.string());
  ASSERT_EQ(check.in(kHeldOutSet).size(), 1u);
  EXPECT_EQ(check.in(kHeldOutSet)[0]->series, "a.h5");
  ASSERT_EQ(check.in(kSeenSet).size(), 1u);
  EXPECT_EQ(check.in(kSeenSet)[0]->seen_by, kClassifierVersion);
  EXPECT_NE(check.markdown().find("Held out, then in view"), std::string::npos);
}

// A series written before the cell radius was kept is refused by name, not read as radius 0.
TEST(ClassifierSeries, AFormatOneFileIsRefusedByName) {
  ClassifierSeries s;
  s.t = {0, 10, 20};
  s.centre = {Vec2(1, 1), Vec2(1, 1), Vec2(1, 1)};
  s.patch = s.centre;
  s.cell_radius = 5;
  const std::string file = synthetic::temp_path("series_v1");
  write_classifier_series(file, s, {{"what", "test"}});
  EXPECT_EQ(read_classifier_series(file).cell_radius, 5);
  {
    h5::Handle f = h5::open_file(file, h5::Mode::read_write);
    H5Adelete(f.get(), "format");
    h5::write_attr(f.get(), "format", std::string("amoeba-classifier-series/1"));
  }
  try {
    read_classifier_series(file);
    ADD_FAILURE() << "read a /1 series";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has no cell_radius"), std::string::npos) << e.what();
  }
}

// A broken set names the entry and the rule.
TEST(LabelledSet, MalformedEntriesAreNamed) {
  const auto dir = std::filesystem::path(synthetic::temp_path("labelled_bad"));
  std::filesystem::create_directories(dir);
  auto expect_refused = [&](const std::string& manifest, const std::string& says) {
    std::ofstream(dir / "labels.json") << manifest;
    try {
      check_labelled_set(dir.string());
      ADD_FAILURE() << "accepted " << manifest;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  expect_refused(R"({"runs": {}})", "runs: must be an array");
  expect_refused(R"({"runs": []})", "split.rule: must say how the runs were split");
  const std::string split = R"("split": {"rule": "r"}, )";
  expect_refused("{" + split +
                     R"("runs": [{"series": "x.h5", "label": "fast_runner", )"
                     R"("reason": "r", "set": "tuning"}]})",
                 "runs[0].label: must be one of the five motility classes");
  expect_refused(
      "{" + split + R"("runs": [{"series": "x.h5", "label": "stationary", "set": "tuning"}]})",
      "runs[0].reason: must be a non-empty string");
  expect_refused(
      "{" + split + R"("runs": [{"series": "x.h5", "label": "stationary", "reason": "r"}]})",
      "runs[0].set: must be a non-empty string");
  expect_refused(
      "{" + split +
          R"("runs": [{"series": "x.h5", "label": "stationary", "reason": "r", "set": "test"}]})",
      "runs[0].set: must be tuning or held_out, got test");
  expect_refused("{" + split +
                     R"("runs": [{"series": "missing.h5", "label": "stationary", )"
                     R"("reason": "r", "set": "tuning"}]})",
                 "runs[0].series: missing.h5");
  std::filesystem::copy_file(kLabelled + "/rotation_kC0_ks+0.h5", dir / "ok.h5",
                             std::filesystem::copy_options::overwrite_existing);
  expect_refused("{" + split +
                     R"("runs": [{"series": "ok.h5", "label": "stationary", )"
                     R"("reason": "r", "set": "tuning", "shape": "blob"}]})",
                 "runs[0].shape: must be one of the seven shapes or unsure, got blob");
  const auto seen = [&](const std::string& set, const std::string& version) {
    return "{" + split + R"("runs": [{"series": "ok.h5", "label": "stationary", "reason": "r", )" +
           R"("set": ")" + set + R"(", "seen_by": )" + version + "}]}";
  };
  expect_refused(seen("held_out", "4"), "runs[0].seen_by: must be a classifier version");
  expect_refused(seen("held_out", R"("x")"), "runs[0].seen_by: must be a classifier version");
  expect_refused(seen("held_out", R"("04")"), "runs[0].seen_by: must be a classifier version");
  expect_refused(seen("held_out", R"("99999999999")"),
                 "runs[0].seen_by: must be a classifier version");
  expect_refused(seen("held_out", R"("999")"),
                 "runs[0].seen_by: version 999 is later than this classifier's");
  expect_refused(seen("tuning", R"("1")"),
                 "runs[0].seen_by: only a held-out run can be seen by a later version");
  std::ofstream(dir / "junk.h5") << "not hdf5";
  expect_refused("{" + split +
                     R"("runs": [{"series": "junk.h5", "label": "stationary", )"
                     R"("reason": "r", "set": "held_out"}]})",
                 "runs[0].series: junk.h5");
}

}  // namespace
}  // namespace amoeba::analysis
