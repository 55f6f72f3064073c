// Looking at runs: every run plot and the movie on a small real run, checked by content (the
// trajectory's axes are the path and its contours, the series has every row, the movie one frame
// per snapshot, the flow figure has units, one speed scale and the polarity arrow; every picture
// has its axes labelled and no text over another), bad requests refused with nothing written,
// and the sweep report opened in a real headless browser (Debian's chromium) that loads every
// image and follows every link.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <set>
#include <tuple>

#include "helpers.hpp"
#include "../analysis/synthetic_run.hpp"
#include "io/h5.hpp"
#include "sweep/plan/plan.hpp"
#include "sweep/report/report_parts.hpp"
#include "sweep/report/run_plots.hpp"
#include "sweep/store/store.hpp"

namespace sweep_test {
namespace {

// A motile cell from the rotation profile: 32 x 32, 40 s, a snapshot every 2 s.
json motile_scene(double end) {
  json s =
      json::parse(std::ifstream(std::string(AMOEBA_SOURCE_DIR) + "/engine/scenes/motile.json"));
  s["domain"]["N"] = 32;
  s["initial"] = {{"profile", "rotation"}};
  s["time"]["end"] = end;
  s["output"] = {
      {"snapshot_interval", 2.0}, {"series_interval", 0.5}, {"checkpoint_interval", end}};
  return s;
}

class RunPictures : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    tmp_ = new TempDir;
    write_text(tmp_->path / "scene.json", motile_scene(40).dump());
    const Result r = run_amoeba({"run", (tmp_->path / "scene.json").string(), "--out",
                                 (tmp_->path / "run").string(), "--quiet"},
                                tmp_->path);
    ASSERT_EQ(r.code, 0) << r.err;
    json frozen = small_scene(20);
    write_text(tmp_->path / "frozen.json", frozen.dump());
    const Result f = run_amoeba({"run", (tmp_->path / "frozen.json").string(), "--out",
                                 (tmp_->path / "frozen").string(), "--quiet"},
                                tmp_->path);
    ASSERT_EQ(f.code, 0) << f.err;
  }
  static void TearDownTestSuite() { delete tmp_; }

  static fs::path run_h5() { return tmp_->path / "run" / "run.h5"; }
  static fs::path frozen_h5() { return tmp_->path / "frozen" / "run.h5"; }
  static std::vector<double> column(const std::string& name) {
    auto f = amoeba::h5::open_file(run_h5().string(), amoeba::h5::Mode::read);
    return amoeba::h5::read_all(f.get(), name);
  }
  // Runs a picture command; returns its facts (stdout JSON).
  static json picture(const std::vector<std::string>& args) {
    const Result r = run_amoeba(args, tmp_->path);
    EXPECT_EQ(r.code, 0) << r.err;
    return r.code == 0 ? json::parse(r.out) : json::object();
  }
  static TempDir* tmp_;
};
TempDir* RunPictures::tmp_ = nullptr;

void expect_image(const fs::path& png) {
  ASSERT_TRUE(fs::exists(png)) << png;
  EXPECT_GT(fs::file_size(png), 10000u) << png;
  const std::string head = read_text(png).substr(0, 8);
  EXPECT_EQ(head, "\x89PNG\r\n\x1a\n") << png;
}

// What figure_check reports of every picture: each axis with tick labels has a label, and no
// two text boxes overlap.
void expect_guarded(const json& f) {
  ASSERT_TRUE(f.contains("axes_labelled") && f.contains("text_overlaps")) << f;
  EXPECT_EQ(f["axes_labelled"], true) << f["kind"] << ": " << f["unlabelled_axes"];
  EXPECT_EQ(f["text_overlaps"], 0) << f["kind"] << ": " << f["overlapping_texts"];
}

TEST_F(RunPictures, TrajectoryAxesAreThePathAndItsContours) {
  const fs::path png = tmp_->path / "trajectory.png";
  const json f = picture({"plot", "trajectory", run_h5().string(), "-o", png.string()});
  expect_image(png);
  expect_guarded(f);
  ASSERT_TRUE(f.contains("content_extent") && f.contains("margin") && f.contains("time_labels"))
      << f;
  const auto x = column("/timeseries/com_x"), y = column("/timeseries/com_y");
  const json& c = f["content_extent"];
  // The content is the path and the contours about it: it holds the path, and the contours
  // reach past it by about a cell radius (R0 = 5), not by a box.
  EXPECT_LE(c[0].get<double>(), *std::min_element(x.begin(), x.end()));
  EXPECT_GE(c[1].get<double>(), *std::max_element(x.begin(), x.end()));
  EXPECT_LE(c[2].get<double>(), *std::min_element(y.begin(), y.end()));
  EXPECT_GE(c[3].get<double>(), *std::max_element(y.begin(), y.end()));
  EXPECT_GT(c[0].get<double>(), *std::min_element(x.begin(), x.end()) - 2 * 5.0);
  EXPECT_LT(c[1].get<double>(), *std::max_element(x.begin(), x.end()) + 2 * 5.0);
  const double margin = f["margin"];
  EXPECT_DOUBLE_EQ(margin, 0.5 * 5.0);
  EXPECT_LE(f["xlim"][0].get<double>(), c[0].get<double>() - margin + 1e-9);
  EXPECT_GE(f["xlim"][1].get<double>(), c[1].get<double>() + margin - 1e-9);
  EXPECT_LE(f["ylim"][0].get<double>(), c[2].get<double>() - margin + 1e-9);
  EXPECT_GE(f["ylim"][1].get<double>(), c[3].get<double>() + margin - 1e-9);
  EXPECT_EQ(f["contours"], 8);
  EXPECT_GE(f["time_labels"]["placed"].get<int>(), 1);
  // The cell moved: the path is not a point.
  EXPECT_GT(*std::max_element(x.begin(), x.end()) - *std::min_element(x.begin(), x.end()) +
                *std::max_element(y.begin(), y.end()) - *std::min_element(y.begin(), y.end()),
            1.0);
}

// A cell at rest until 600 s that then runs straight (a synthetic run file): the timeline
// draws its 15 windows, stationary first and persistent runner last.
TEST(RunTimeline, DrawsTheClassOfEachWindowInTimeOrder) {
  namespace syn = amoeba::analysis::synthetic;
  TempDir tmp;
  const syn::Box box{30, 48};
  std::vector<syn::Frame> frames;
  for (double t = 0; t <= 1200 + 1e-9; t += 10) {
    syn::Frame fr;
    fr.t = t;
    const double run = std::max(0.0, t - 600);
    fr.centre = amoeba::analysis::Vec2(12 + 0.1 * run, 15);
    fr.patch_angle = t < 600 ? 2 * syn::kPi * t / 150 : 0.0;
    fr.origin = syn::co_moving_origin(fr.centre, box);
    frames.push_back(fr);
  }
  const fs::path file = tmp.path / "run.h5";
  syn::write_run(file.string(), box, {4, 1, 2}, frames);
  const auto r = run_amoeba(
      {"plot", "timeline", file.string(), "-o", (tmp.path / "t.png").string()}, tmp.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const json f = json::parse(r.out.substr(0, r.out.find('\n')));
  EXPECT_EQ(f["windows"], 15);
  EXPECT_EQ(f["class_runs"].front(), "stationary") << f.dump();
  EXPECT_EQ(f["class_runs"].back(), "persistent_runner") << f.dump();
  EXPECT_EQ(f["text_overlaps"], 0);
  EXPECT_TRUE(f["axes_labelled"].get<bool>());
}

TEST_F(RunPictures, SeriesVacfKymographAndFlowDrawWhatTheRunHolds) {
  const auto t = column("/timeseries/t");
  const auto snaps = column("/snapshots/t");
  json f = picture({"plot", "series", run_h5().string(), "-o", (tmp_->path / "s.png").string()});
  expect_image(tmp_->path / "s.png");
  EXPECT_EQ(f["samples"], t.size());
  EXPECT_DOUBLE_EQ(f["t"][1].get<double>(), t.back());
  expect_guarded(f);

  f = picture({"plot", "vacf", run_h5().string(), "-o", (tmp_->path / "v.png").string()});
  expect_image(tmp_->path / "v.png");
  const Result a = run_amoeba({"analyze", run_h5().string()}, tmp_->path);
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_EQ(f["lags"], json::parse(a.out)["features"]["vacf"].size());
  EXPECT_GT(f["lags"].get<int>(), 2);
  expect_guarded(f);

  // 40 s hold no 300 s window: the timeline draws none, and says so.
  f = picture({"plot", "timeline", run_h5().string(), "-o", (tmp_->path / "tl.png").string()});
  expect_image(tmp_->path / "tl.png");
  EXPECT_EQ(json::parse(a.out)["timeline"].size(), 0u);
  EXPECT_EQ(f["windows"], 0);
  expect_guarded(f);

  f = picture({"plot", "kymograph", run_h5().string(), "-o", (tmp_->path / "k.png").string()});
  expect_image(tmp_->path / "k.png");
  EXPECT_EQ(f["times"], snaps.size());
  EXPECT_EQ(f["angles"], 180);
  expect_guarded(f);

  f = picture({"plot", "flow", run_h5().string(), "-o", (tmp_->path / "f.png").string()});
  expect_image(tmp_->path / "f.png");
  EXPECT_DOUBLE_EQ(f["t"].get<double>(), snaps.back());
  EXPECT_GT(f["max_cytosolic"].get<double>(), 0);
  EXPECT_GT(f["max_cortical"].get<double>(), 0);
  expect_guarded(f);
  f = picture({"plot", "flow", run_h5().string(), "-o", (tmp_->path / "f10.png").string(), "--time",
               "10.4"});
  EXPECT_DOUBLE_EQ(f["t"].get<double>(), 10.0);
}

// The flow figure as the paper draws it: both panels with x and y in um, the cytosol and the
// cortex on one colour scale of flow speed whose limits span both, streamlines, and the
// polarity arrow along the run's polarity at that time.
TEST_F(RunPictures, FlowFigureHasUnitsOneSpeedScaleStreamlinesAndThePolarity) {
  const json f =
      picture({"plot", "flow", run_h5().string(), "-o", (tmp_->path / "flow.png").string()});
  expect_image(tmp_->path / "flow.png");
  expect_guarded(f);
  for (const char* key :
       {"labels", "colorbar", "shared_scale", "streamlines", "polarity_arrow", "polarity"})
    ASSERT_TRUE(f.contains(key)) << key << " missing: " << f;
  ASSERT_EQ(f["labels"].size(), 2u) << f;
  for (const auto& [panel, xy] : f["labels"].items()) {
    EXPECT_NE(xy[0].get<std::string>().find("um"), std::string::npos) << panel;
    EXPECT_NE(xy[1].get<std::string>().find("um"), std::string::npos) << panel;
  }
  const std::string quantity = f["colorbar"]["quantity"];
  EXPECT_NE(quantity.find("speed"), std::string::npos) << quantity;
  EXPECT_NE(quantity.find("um/s"), std::string::npos) << quantity;
  EXPECT_DOUBLE_EQ(f["colorbar"]["limits"][0].get<double>(), 0);
  EXPECT_DOUBLE_EQ(f["colorbar"]["limits"][1].get<double>(),
                   std::max(f["max_cytosolic"].get<double>(), f["max_cortical"].get<double>()));
  EXPECT_EQ(f["shared_scale"], true);
  EXPECT_GT(f["streamlines"].get<int>(), 0);
  EXPECT_EQ(f["polarity_arrow"], true);
  const auto t = column("/timeseries/t"), px = column("/timeseries/polarity_x"),
             py = column("/timeseries/polarity_y");
  ASSERT_EQ(t.back(), f["t"].get<double>());
  EXPECT_NEAR(f["polarity"][0].get<double>(), px.back(), 1e-12);
  EXPECT_NEAR(f["polarity"][1].get<double>(), py.back(), 1e-12);
}

// Frames counted by ffprobe, independently of the renderer.
int frames_of(const fs::path& movie, const fs::path& scratch) {
  amoeba::sweep::Pool pool;
  const fs::path out = scratch / "ffprobe.out";
  pool.start({"ffprobe",
              {"/usr/bin/ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
               "-show_entries", "stream=nb_read_frames", "-of", "csv=p=0", movie.string()},
              out,
              scratch / "ffprobe.err",
              120});
  for (;;) {
    for (const auto& o : pool.poll()) return o.ok() ? std::stoi(read_text(out)) : -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

TEST_F(RunPictures, MovieHasOneFramePerSnapshot) {
  ASSERT_TRUE(fs::exists("/usr/bin/ffprobe")) << "ffmpeg is not installed (setup.sh installs it)";
  const auto snaps = column("/snapshots/t");
  for (const char* name : {"run.mp4", "run.gif"}) {
    const fs::path movie = tmp_->path / name;
    const json f = picture({"render", run_h5().string(), "-o", movie.string(), "--fps", "8"});
    ASSERT_TRUE(fs::exists(movie)) << name;
    EXPECT_EQ(f["frames"], snaps.size()) << name;
    expect_guarded(f);
    EXPECT_EQ(frames_of(movie, tmp_->path), static_cast<int>(snaps.size())) << name;
    // A frame is composed from a kept background, the field's own pixels and texts rendered
    // once; on the checked frames (the first, the last, the longest tick labels) that must be
    // the very pixels matplotlib draws for the whole figure.
    const auto checked = f["checked_frames"].get<std::vector<int>>();
    EXPECT_EQ(checked.front(), 0) << name;
    EXPECT_EQ(checked.back(), static_cast<int>(snaps.size()) - 1) << name;
    EXPECT_EQ(f["frames_as_drawn_whole"], 0) << name;
    // The box moves with the cell; the ticks are the lab frame's multiples of 5 um in it.
    const auto origin = column("/snapshots/origin");
    const double L = motile_scene(40)["domain"]["L"].get<double>();
    for (const auto& [axis, lo] :
         {std::pair{"x", origin[origin.size() - 2]}, std::pair{"y", origin.back()}}) {
      std::vector<double> want;
      for (double v = std::ceil(lo / 5 - 1e-9) * 5; v <= lo + L + 1e-9; v += 5) want.push_back(v);
      EXPECT_EQ(f["last_frame_ticks"][axis].get<std::vector<double>>(), want) << name << axis;
    }
  }
}

// The report's way: every picture of a point from one Python process. A picture that cannot be
// made (a frozen run has no flow; an unknown kind; a wrong extension) is refused alone, with its
// reason, and leaves no file; the others are drawn with their facts.
TEST_F(RunPictures, OneProcessDrawsAPointsPicturesAndARefusalStopsNoOther) {
  namespace sw = amoeba::sweep;
  const fs::path dir = tmp_->path / "batch";
  fs::create_directories(dir);
  sw::RunPlotOptions o;
  o.run = tmp_->path / "frozen" / "run.h5";
  const std::vector<sw::Picture> pictures = {
      {"trajectory", dir / "trajectory.png"}, {"flow", dir / "flow.png"},
      {"series", dir / "series.png"},         {"contours", dir / "contours.png"},
      {"kymograph", dir / "kymograph.jpg"},   {"movie", dir / "movie.gif"}};
  const auto outcomes = sw::plot_run_pictures(o, pictures);
  ASSERT_EQ(outcomes.size(), pictures.size());
  using Status = sw::PictureOutcome::Status;
  for (std::size_t i : {0u, 2u, 5u}) {
    EXPECT_EQ(outcomes[i].status, Status::drawn) << pictures[i].kind << ": " << outcomes[i].error;
    EXPECT_TRUE(fs::exists(pictures[i].out)) << pictures[i].out;
    EXPECT_EQ(outcomes[i].facts.value("kind", ""), pictures[i].kind);
    expect_guarded(outcomes[i].facts);
  }
  EXPECT_EQ(outcomes[5].facts.value("frames", 0), 11);
  for (std::size_t i : {1u, 3u, 4u}) {
    EXPECT_EQ(outcomes[i].status, Status::refused) << pictures[i].kind;
    EXPECT_FALSE(fs::exists(pictures[i].out)) << pictures[i].out;
  }
  EXPECT_NE(outcomes[1].error.find("has no flow (a frozen-cell run)"), std::string::npos)
      << outcomes[1].error;
  EXPECT_NE(outcomes[3].error.find("unknown plot 'contours'"), std::string::npos);
  EXPECT_NE(outcomes[4].error.find("must name a .png file"), std::string::npos);
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path();
}

TEST_F(RunPictures, BadRequestsAreRefusedInOneLineAndWriteNothing) {
  const fs::path dir = tmp_->path / "bad";
  fs::create_directories(dir);
  const std::string frozen = (tmp_->path / "frozen" / "run.h5").string();
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"plot", "trajectory", run_h5().string(), "-o",
                                 (dir / "t.jpg").string()},
        {"plot", "flow", frozen, "-o", (dir / "f.png").string()},
        {"plot", "spiral", run_h5().string(), "-o", (dir / "s.png").string()},
        {"plot", "series", (dir / "missing.h5").string(), "-o", (dir / "s.png").string()},
        {"plot", "series", run_h5().string(), "-o", (dir / "no" / "s.png").string()},
        {"plot", "flow", run_h5().string(), "-o", (dir / "f.png").string(), "--time", "soon"},
        {"render", run_h5().string(), "-o", (dir / "m.avi").string()},
        {"render", run_h5().string(), "-o", (dir / "m.gif").string(), "--fps", "0"}}) {
    const Result r = run_amoeba(args, tmp_->path);
    EXPECT_EQ(r.code, 2) << args[1] << " " << args.back();
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

// Two finished points of a database (nothing simulated), each with a copy of the fixture's
// frozen run as its run file; their ids.
std::vector<std::string> add_copies_of_the_frozen_run(amoeba::sweep::Store& store,
                                                      const fs::path& db, const fs::path& dir,
                                                      const fs::path& frozen) {
  namespace sw = amoeba::sweep;
  const auto plan = sw::parse_plan(
      json{{"base", small_scene(20)}, {"axes", {{"/mechanics/kC", {0.0, 0.04}}}}}, dir, "copies");
  const auto points = plan.points();
  store.add_points(points, sw::Store::runs_dir_for(db));
  std::vector<std::string> ids;
  for (const auto& p : points) {
    fs::create_directories(sw::Store::runs_dir_for(db) / p.id);
    fs::copy_file(frozen, sw::Store::runs_dir_for(db) / p.id / "run.h5");
    ids.push_back(p.id);
  }
  store.db().prepare("UPDATE points SET state = 'finished', motility_class = 'stationary'").run();
  return ids;
}

// Whatever a database holds reaches a page as text: a value that is markup (a hostile or
// damaged database, a file named like a tag) is escaped in the report and on the labelling
// page, so nothing from the data can add an element or run a script.
TEST_F(RunPictures, TheReportShowsEveryValueOfTheDatabaseAsText) {
  namespace sw = amoeba::sweep;
  TempDir tmp;
  const fs::path db = tmp.path / "<b>bold.db";
  const std::string evil =
      "<script>document.title='owned'</script><img src=x onerror=\"alert(1)\">&amp;";
  {
    sw::Store store(db, sw::Database::Mode::ReadWrite);
    add_copies_of_the_frozen_run(store, db, tmp.path, frozen_h5());
    store.db()
        .prepare(
            "UPDATE points SET profile = ?1, motility_class = ?1, "
            "shape = ?1, rd_pattern = ?1, reason = ?1")
        .bind_all(evil)
        .run();
  }
  const std::string escaped = amoeba::sweep::html_escape(evil);
  ASSERT_EQ(escaped.find('<'), std::string::npos);

  const Result r = run_amoeba(
      {"report", "--db", db.string(), "--no-movies", "-o", (tmp.path / "report").string()},
      tmp.path, 600);
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<fs::path> pages = {tmp.path / "report" / "index.html"};
  for (const auto& e : fs::directory_iterator(tmp.path / "report" / "points"))
    pages.push_back(e.path() / "index.html");
  ASSERT_EQ(pages.size(), 3u);
  const auto scripts = [](const std::string& html) {
    std::size_t n = 0;
    for (auto at = html.find("<script"); at != std::string::npos; at = html.find("<script", at + 1))
      ++n;
    return n;
  };
  for (const auto& page : pages) {
    const std::string html = read_text(page);
    EXPECT_EQ(scripts(html), page == pages[0] ? 1u : 0u) << page << ": the index's own only";
    EXPECT_EQ(html.find("<img src=x"), std::string::npos) << page;
    EXPECT_EQ(html.find("<b>bold"), std::string::npos) << page;
    EXPECT_NE(html.find(escaped), std::string::npos) << page << " does not show the value";
  }
  EXPECT_NE(read_text(pages[0]).find("&lt;b&gt;bold.db"), std::string::npos);

  const Result l = run_amoeba({"report", "--db", db.string(), "--label", "--show-axes",
                               "--no-movies", "-o", (tmp.path / "label").string()},
                              tmp.path, 600);
  ASSERT_EQ(l.code, 0) << l.err;
  const std::string html = read_text(tmp.path / "label" / "index.html");
  EXPECT_EQ(scripts(html), 1u) << "the page's own script only";
  EXPECT_EQ(html.find("<img src=x"), std::string::npos);
  EXPECT_NE(html.find("start " + escaped), std::string::npos);
}

// A report built again (after a resume) draws only what is new: a point whose run file, plot
// kinds and scripts are those of its pictures in the earlier report takes them over; a run file
// written since, or a report asked with movies, is drawn again.
TEST_F(RunPictures, AReportBuiltAgainDrawsOnlyWhatIsNew) {
  namespace sw = amoeba::sweep;
  TempDir tmp;
  const fs::path db = tmp.path / "again.db";
  std::vector<std::string> ids;
  {
    sw::Store store(db, sw::Database::Mode::ReadWrite);
    ids = add_copies_of_the_frozen_run(store, db, tmp.path, frozen_h5());
  }
  const fs::path out = tmp.path / "report";
  const auto report = [&](std::vector<std::string> more) {
    std::vector<std::string> args = {"report", "--db", db.string(), "-o", out.string()};
    args.insert(args.end(), more.begin(), more.end());
    const Result r = run_amoeba(args, tmp.path, 600);
    EXPECT_EQ(r.code, 0) << r.err;
    return r.err;
  };
  const auto trajectory = [&](const std::string& id) {
    return out / "points" / id / "trajectory.png";
  };
  EXPECT_EQ(report({"--no-movies"}).find("taken over"), std::string::npos);
  const auto first = fs::last_write_time(trajectory(ids[0]));
  const std::string picture = read_text(trajectory(ids[0]));
  ASSERT_GT(picture.size(), 1000u);

  EXPECT_NE(report({"--no-movies"}).find("2 of 2 points' pictures taken over"), std::string::npos);
  EXPECT_EQ(fs::last_write_time(trajectory(ids[0])), first) << "drawn again";
  EXPECT_EQ(read_text(trajectory(ids[0])), picture);

  const auto second = fs::last_write_time(trajectory(ids[1]));
  const fs::path run = sw::Store::runs_dir_for(db) / ids[1] / "run.h5";
  fs::last_write_time(run, fs::last_write_time(run) + std::chrono::seconds(5));
  EXPECT_NE(report({"--no-movies"}).find("1 of 2 points' pictures taken over"), std::string::npos);
  EXPECT_EQ(fs::last_write_time(trajectory(ids[0])), first);
  EXPECT_NE(fs::last_write_time(trajectory(ids[1])), second) << "not drawn again";

  EXPECT_EQ(report({}).find("taken over"), std::string::npos) << "the movies are new";
  EXPECT_TRUE(fs::exists(out / "points" / ids[0] / "movie.mp4"));
}

// Every image of the report and of each point page loads, every link resolves; the answer
// comes from chromium itself (DOM dumped after the checks ran).
constexpr const char* kBrowserCheck = R"(<!doctype html><html><body><pre id="result">pending</pre>
<script>
function exists(url) {
  return new Promise(done => {
    const x = new XMLHttpRequest();
    x.responseType = 'arraybuffer';
    x.onload = () => done(!!x.response && x.response.byteLength > 0);
    x.onerror = () => done(false);
    try { x.open('GET', url); x.send(); } catch (e) { done(false); }
  });
}
function text(url) {
  return new Promise(done => {
    const x = new XMLHttpRequest();
    x.onload = () => done(x.responseText || '');
    x.onerror = () => done('');
    try { x.open('GET', url); x.send(); } catch (e) { done(''); }
  });
}
// The table's own script: sort by speed both ways, and filter by each class in turn.
function use_table(d, r) {
  const t = d.getElementById('points');
  if (!t) return;
  const heads = Array.from(t.tHead.rows[0].cells);
  const col = heads.findIndex(h => h.textContent.startsWith('speed'));
  const rows = () => Array.from(t.tBodies[0].rows);
  const speeds = () => rows().map(row => parseFloat(row.cells[col].textContent));
  heads[col].click();
  const up = speeds();
  heads[col].click();
  r.sorted = {up: up, down: speeds()};
  const select = d.getElementById('class-filter');
  r.filtered = [];
  for (const o of Array.from(select.options)) {
    select.value = o.value;
    select.dispatchEvent(new Event('change'));
    r.filtered.push([o.value, rows().filter(x => !x.hidden).map(x => x.dataset.class),
                     d.getElementById('shown').textContent]);
  }
  for (const box of d.querySelectorAll('input.tick')) {
    box.checked = true;
    box.dispatchEvent(new Event('change', {bubbles: true}));
  }
  r.compare = d.getElementById('compare').href;
}
function visit(url) {
  return new Promise(done => {
    const f = document.createElement('iframe');
    f.onload = async () => {
      const d = f.contentDocument;
      const r = {url: url, images: [], links: [], videos: [], pages: [], markers: []};
      for (const a of d.querySelectorAll('area')) {
        const page = a.getAttribute('href') ? await text(a.href) : '';
        const title = '<title>point ' + a.dataset.point + '</title>';
        r.markers.push([a.dataset.point, a.getAttribute('href'), page.includes(title),
                        a.getAttribute('coords'), a.getAttribute('title')]);
      }
      use_table(d, r);
      r.columns = Array.from(d.querySelectorAll('.column')).map(c => c.dataset.point);
      for (const i of d.images)
        r.images.push([i.getAttribute('src'), i.complete && i.naturalWidth > 0]);
      for (const v of d.querySelectorAll('video[src]'))
        r.videos.push([v.getAttribute('src'), await exists(v.src)]);
      for (const a of d.querySelectorAll('a[href]')) {
        r.links.push([a.getAttribute('href'), await exists(a.href)]);
        const href = a.getAttribute('href');
        if (href.startsWith('points/') && href.endsWith('index.html')) r.pages.push(a.href);
      }
      done(r);
    };
    f.src = url;
    document.body.appendChild(f);
  });
}
(async () => {
  const top = await visit('index.html');
  if (top.compare) top.compared = await visit(top.compare);
  const all = [top];
  for (const p of top.pages) all.push(await visit(p));
  document.getElementById('result').textContent = 'RESULT' + JSON.stringify(all) + 'END';
})();
</script></body></html>)";

TEST(SweepReport, EveryImageAndLinkLoadsInAHeadlessBrowser) {
  ASSERT_TRUE(fs::exists("/usr/bin/chromium"))
      << "chromium is not installed (setup.sh installs it)";
  TempDir tmp;
  json base = motile_scene(20);
  base["preset"] = "fast";  // N stays the scene's 32
  const json doc = {{"name", "report"}, {"base", base}, {"axes", {{"kC", {0.0, 0.04}}}}};
  write_text(tmp.path / "sweep.json", doc.dump());
  const fs::path db = tmp.path / "report.db";
  const Result s = run_amoeba({"sweep", (tmp.path / "sweep.json").string(), "--db", db.string(),
                               "--workers", "2", "--quiet"},
                              tmp.path);
  ASSERT_EQ(s.code, 0) << s.err;
  const fs::path out = tmp.path / "report";
  const Result r = run_amoeba({"report", "--db", db.string(), "-o", out.string()}, tmp.path, 600);
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(fs::exists(out / "index.html"));
  for (const auto& e : fs::directory_iterator(tmp.path))
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path();

  write_text(out / "check.html", kBrowserCheck);
  amoeba::sweep::Pool pool;
  const fs::path dom = tmp.path / "dom.html";
  pool.start({"chromium",
              {"/usr/bin/chromium", "--headless", "--no-sandbox", "--disable-gpu",
               "--allow-file-access-from-files", "--virtual-time-budget=30000", "--dump-dom",
               "file://" + (out / "check.html").string()},
              dom,
              tmp.path / "chromium.err",
              240});
  bool finished = false;
  while (!finished) {
    for (const auto& o : pool.poll()) {
      ASSERT_TRUE(o.ok()) << o.describe() << read_text(tmp.path / "chromium.err");
      finished = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const std::string text = read_text(dom);
  const auto b = text.find("RESULT"), e = text.find("END", b);
  ASSERT_NE(b, std::string::npos) << "the browser did not finish the checks:\n" << text;
  const json pages = json::parse(text.substr(b + 6, e - b - 6));
  ASSERT_EQ(pages.size(), 3u) << "the index and one page per point";
  std::size_t images = 0, links = 0, videos = 0;
  for (const auto& page : pages) {
    for (const auto& i : page["images"]) {
      EXPECT_TRUE(i[1].get<bool>()) << page["url"] << ": image " << i[0];
      ++images;
    }
    for (const auto& l : page["links"]) {
      EXPECT_TRUE(l[1].get<bool>()) << page["url"] << ": link " << l[0];
      ++links;
    }
    for (const auto& v : page["videos"]) {
      EXPECT_TRUE(v[1].get<bool>()) << page["url"] << ": video " << v[0];
      ++videos;
    }
  }
  // The phase diagram, and per point six plots (trajectory, series, vacf, timeline, kymograph,
  // flow).
  EXPECT_EQ(images, 1u + 2 * 6);
  EXPECT_EQ(videos, 2u);
  EXPECT_GE(links, 2u * (1 + 5 + 1));
  EXPECT_EQ(pages[0]["pages"].size(), 2u);

  // Each marker of the diagram links to its point's page; the table sorts and filters.
  ASSERT_EQ(pages[0]["markers"].size(), 2u) << pages[0];
  std::set<std::string> marked;
  for (const auto& m : pages[0]["markers"]) {
    EXPECT_EQ(m[1], "points/" + m[0].get<std::string>() + "/index.html") << m;
    EXPECT_TRUE(m[2].get<bool>()) << "the marker's page is not its point's: " << m;
    marked.insert(m[0].get<std::string>());
  }
  EXPECT_EQ(marked.size(), 2u);
  // And it sits on the marker: the picture's pixel at its centre has its class's colour.
  std::vector<std::string> check = {"/usr/bin/python3", "-c", R"(
import sys
sys.path.insert(0, sys.argv[1])
from class_style import CLASSES
from matplotlib.colors import to_rgb
import matplotlib.image
picture = matplotlib.image.imread(sys.argv[2])
for arg in sys.argv[3:]:
    x, y, r, cls = arg.split(",")
    got, want = picture[int(y), int(x)][:3], to_rgb(CLASSES[cls][0])
    print("ok" if max(abs(g - w) for g, w in zip(got, want)) < 0.03 else f"off {arg} {got}")
)",
                                    std::string(AMOEBA_SOURCE_DIR) + "/sweep/report",
                                    (out / "phase-diagram.png").string()};
  for (const auto& m : pages[0]["markers"]) {
    const std::string title = m[4].get<std::string>();
    const auto from = title.find(": ") + 2, to = title.find(" (margin");
    ASSERT_NE(to, std::string::npos) << title;
    check.push_back(m[3].get<std::string>() + "," + title.substr(from, to - from));
  }
  const Result colours = run_program(check, tmp.path);
  ASSERT_EQ(colours.code, 0) << colours.err;
  EXPECT_EQ(colours.out, "ok\nok\n");
  const auto up = pages[0]["sorted"]["up"].get<std::vector<double>>();
  const auto down = pages[0]["sorted"]["down"].get<std::vector<double>>();
  ASSERT_EQ(up.size(), 2u);
  EXPECT_TRUE(std::is_sorted(up.begin(), up.end())) << pages[0]["sorted"];
  EXPECT_TRUE(std::is_sorted(down.rbegin(), down.rend())) << pages[0]["sorted"];
  EXPECT_LT(up.front(), up.back()) << "the two points should differ in speed";
  std::size_t by_class = 0;
  for (const auto& [value, shown, count] :
       pages[0]["filtered"]
           .get<std::vector<std::tuple<std::string, std::vector<std::string>, std::string>>>()) {
    EXPECT_EQ(count, std::to_string(shown.size()));
    if (value.empty()) {
      EXPECT_EQ(shown.size(), 2u) << "'any' shows every row";
      continue;
    }
    for (const auto& c : shown) EXPECT_EQ(c, value);
    by_class += shown.size();
  }
  EXPECT_EQ(by_class, 2u) << "each row is shown under its own class";

  // Both points ticked: the compare link shows them side by side, each with its trajectory,
  // kymograph and class timeline.
  const json& compared = pages[0]["compared"];
  ASSERT_TRUE(compared.is_object()) << pages[0]["compare"];
  EXPECT_EQ(compared["columns"].get<std::set<std::string>>(), marked) << compared["url"];
  EXPECT_EQ(compared["images"].size(), 2u * 3) << compared;
  for (const auto& i : compared["images"])
    EXPECT_TRUE(i[1].get<bool>()) << "compare: image " << i[0];
}

}  // namespace
}  // namespace sweep_test
