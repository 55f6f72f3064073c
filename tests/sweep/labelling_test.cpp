// Labelling runs: the page `amoeba report --label` writes, driven in a real headless browser
// (Debian's chromium) against a real `amoeba labels serve` on a small real sweep; the server's
// refusals; and the labelled set `amoeba labels export` writes, against the labels table.
#include <gtest/gtest.h>

#include <httplib.h>

#include <regex>

#include "helpers.hpp"
#include "sweep/labels/labels.hpp"

namespace sweep_test {
namespace {

// Point id -> {column -> value as text}, of every finished point.
std::map<std::string, std::map<std::string, std::string>> finished_points(const fs::path& db) {
  amoeba::sweep::Store store(db, amoeba::sweep::Database::Mode::ReadOnly);
  const std::vector<std::string> cols{"point_id", "kC",         "k_sigma",
                                      "profile",  "axes_json",  "motility_class",
                                      "shape",    "mean_speed", "margin"};
  const auto t = amoeba::sweep::select_points(store.db(), cols, {{"state", "finished"}});
  std::map<std::string, std::map<std::string, std::string>> out;
  for (const auto& row : t.rows)
    for (std::size_t i = 0; i < cols.size(); ++i)
      out[std::get<std::string>(row[0])][cols[i]] = amoeba::sweep::value_text(row[i]);
  return out;
}

std::vector<amoeba::sweep::Label> labels_in(const fs::path& db) {
  amoeba::sweep::Store store(db, amoeba::sweep::Database::Mode::ReadOnly);
  return amoeba::sweep::read_labels(store);
}

// `amoeba labels serve` on a free port, as a child process; stopped by SIGTERM.
class Server {
 public:
  Server(const fs::path& db, const fs::path& page, const fs::path& scratch) : scratch_(scratch) {
    pool_.start({"serve",
                 {AMOEBA_BINARY, "labels", "serve", "--db", db.string(), "--page", page.string(),
                  "--port", "0"},
                 scratch / "serve.out",
                 scratch / "serve.err",
                 1800});
    const std::regex line(R"(serving http://127\.0\.0\.1:(\d+)/)");
    while (port_ == 0) {
      std::smatch m;
      const std::string text = read_text(scratch / "serve.out");
      if (std::regex_search(text, m, line)) port_ = std::stoi(m[1]);
      for (const auto& o : pool_.poll()) {
        ADD_FAILURE() << "the server ended: " << o.describe() << " "
                      << read_text(scratch / "serve.err");
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  int port() const { return port_; }
  std::string url(const std::string& path) const {
    return "http://127.0.0.1:" + std::to_string(port_) + path;
  }
  // SIGTERM, then how it ended (a clean stop is exit 0).
  amoeba::sweep::ProcessEnd stop() {
    pool_.signal_all(SIGTERM);
    for (;;) {
      for (const auto& o : pool_.poll()) return o;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  std::string err() const { return read_text(scratch_ / "serve.err"); }

 private:
  amoeba::sweep::Pool pool_;
  fs::path scratch_;
  int port_ = 0;
};

struct Answer {
  int status = 0;
  std::string body;
};

Answer post(int port, const std::string& body, const std::string& type = "application/json") {
  httplib::Client client("127.0.0.1", port);
  const auto r = client.Post("/labels", body, type);
  if (!r) return {-1, httplib::to_string(r.error())};
  return {r->status, r->body};
}

json label_request(const std::string& point, const std::string& cls, const std::string& shape,
                   const std::string& labeller, const std::string& note = "") {
  return {{"point_id", point},
          {"class", cls},
          {"shape", shape},
          {"labeller", labeller},
          {"note", note}};
}

class Labelling : public ::testing::Test {
 protected:
  // Each test is its own process under ctest: its own sweep and page.
  static void SetUpTestSuite() {
    tmp_ = new TempDir;
    db_ = motile_sweep(tmp_->path, "labelling");
    const Result r = run_amoeba({"report", "--db", db_.string(), "--label", "-o", page().string()},
                                tmp_->path, 900);
    ASSERT_EQ(r.code, 0) << r.err;
    ASSERT_EQ(finished_points(db_).size(), 2u);
  }
  static void TearDownTestSuite() { delete tmp_; }
  static fs::path page() { return tmp_->path / "label-page"; }
  static std::string first_point() { return finished_points(db_).begin()->first; }

  static TempDir* tmp_;
  static fs::path db_;
};
TempDir* Labelling::tmp_ = nullptr;
fs::path Labelling::db_;

// Clicks the labelling page's own controls inside a same-origin frame, as a person would, and
// reports the page's status line once its own submit code has had the server's answer.
constexpr const char* kDriver = R"(<!doctype html><html><body><pre id="result">pending</pre>
<iframe id="page" src="/index.html" width="1200" height="800"></iframe>
<script>
const want = WANT;
const frame = document.getElementById('page');
frame.onload = () => {
  const d = frame.contentDocument, out = {};
  const done = () => {
    document.getElementById('result').textContent = 'RESULT' + JSON.stringify(out) + 'END';
  };
  try {
    out.sections = d.querySelectorAll('section.point').length;
    const name = d.getElementById('labeller');
    name.value = want.labeller;
    name.dispatchEvent(new Event('input'));
    const s = d.getElementById('point-' + want.point_id);
    const pick = (group, value) =>
        s.querySelector('input[name="' + group + '-' + want.point_id + '"][value="' + value + '"]');
    pick('class', want.class).click();
    pick('shape', want.shape).click();
    s.querySelector('textarea.note').value = want.note;
    const status = s.querySelector('.status');
    new MutationObserver(() => {
      const said = status.textContent;
      if (!said.startsWith('saved') && !said.startsWith('not saved')) return;
      out.status = status.textContent;
      done();
    }).observe(status, {childList: true, characterData: true, subtree: true});
    s.querySelector('button.save').click();
  } catch (e) {
    out.error = String(e);
    done();
  }
};
</script></body></html>)";

TEST_F(Labelling, ChoosingAClassAndAShapeInTheBrowserStoresExactlyThatLabel) {
  if (!fs::exists("/usr/bin/chromium"))
    GTEST_SKIP() << "chromium is not installed (setup.sh installs it)";
  const std::string point = first_point();
  const json want = label_request(point, "run_and_turn", "fan", "Ada Labeller", "turns at 8 s");
  std::string driver = kDriver;
  driver.replace(driver.find("WANT"), 4, want.dump());
  write_text(page() / "drive.html", driver);

  Server server(db_, page(), tmp_->path);
  ASSERT_NE(server.port(), 0);
  amoeba::sweep::Pool pool;
  const fs::path dom = tmp_->path / "dom.html";
  pool.start({"chromium",
              {"/usr/bin/chromium", "--headless", "--no-sandbox", "--disable-gpu",
               "--user-data-dir=" + (tmp_->path / "chromium-profile").string(),
               "--virtual-time-budget=60000", "--dump-dom", server.url("/drive.html")},
              dom,
              tmp_->path / "chromium.err",
              300});
  bool finished = false;
  while (!finished) {
    for (const auto& o : pool.poll()) {
      ASSERT_TRUE(o.ok()) << o.describe() << read_text(tmp_->path / "chromium.err");
      finished = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_TRUE(server.stop().ok()) << server.err();

  const std::string text = read_text(dom);
  const auto b = text.find("RESULT"), e = text.find("END", b);
  ASSERT_NE(b, std::string::npos) << "the page did not save:\n" << text;
  const json got = json::parse(text.substr(b + 6, e - b - 6));
  ASSERT_FALSE(got.contains("error")) << got.dump();
  EXPECT_EQ(got["sections"], 2);
  EXPECT_EQ(got["status"].get<std::string>().rfind("saved: run_and_turn, fan", 0), 0u)
      << got.dump();

  const auto rows = labels_in(db_);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].point_id, point);
  EXPECT_EQ(rows[0].motility_class, "run_and_turn");
  EXPECT_EQ(rows[0].shape, "fan");
  EXPECT_EQ(rows[0].note, "turns at 8 s");
  EXPECT_EQ(rows[0].labeller, "Ada Labeller");
  EXPECT_TRUE(
      std::regex_match(rows[0].labelled_at, std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)")))
      << rows[0].labelled_at;
}

TEST_F(Labelling, ThePageShowsNoClassifierOutputAndTheAxesOnlyWhenAsked) {
  std::string html = read_text(page() / "index.html");
  // What the labeller reads: the page without its style sheet (CSS has a "margin" of its own).
  const auto style = html.find("<style>"), style_end = html.find("</style>");
  ASSERT_NE(style_end, std::string::npos);
  html.erase(style, style_end - style);
  const auto points = finished_points(db_);
  for (const auto& [id, col] : points) {
    EXPECT_NE(html.find("id=\"point-" + id + "\""), std::string::npos) << id;
    for (const char* kind : {"trajectory.png", "kymograph.png"})
      EXPECT_TRUE(fs::exists(page() / "points" / id / kind)) << id << " " << kind;
    EXPECT_TRUE(fs::exists(page() / "points" / id / "movie.mp4") ||
                fs::exists(page() / "points" / id / "movie.gif"))
        << id;
  }
  // No computed number (speed, margin, period), no axis value, no plot of computed series.
  for (const char* word :
       {"margin", "speed", "period", "kC", "k_sigma", "rotation", "series", "vacf", "undetermined"})
    EXPECT_EQ(html.find(word), std::string::npos) << word;
  for (const auto& [id, col] : points) {
    EXPECT_EQ(html.find(col.at("axes_json")), std::string::npos);
    if (!col.at("mean_speed").empty()) {
      EXPECT_EQ(html.find(col.at("mean_speed")), std::string::npos) << col.at("mean_speed");
    }
  }

  const fs::path shown = tmp_->path / "label-page-axes";
  const Result r = run_amoeba({"report", "--db", db_.string(), "--label", "--show-axes",
                               "--no-movies", "-o", shown.string()},
                              tmp_->path, 900);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string with_axes = read_text(shown / "index.html");
  for (const auto& [id, col] : points) {
    const std::string line =
        "start rotation, kC = " + col.at("kC") + ", k_sigma = " + col.at("k_sigma");
    EXPECT_NE(with_axes.find(line), std::string::npos) << line;
  }
}

TEST_F(Labelling, TheServerRefusesBadRequestsWith400AndWritesNothing) {
  Server server(db_, page(), tmp_->path);
  ASSERT_NE(server.port(), 0);
  const std::string point = first_point();
  json no_labeller = label_request(point, "stationary", "oval", "x");
  no_labeller.erase("labeller");
  json extra = label_request(point, "stationary", "oval", "x");
  extra["margin"] = 0.5;
  json number_class = label_request(point, "stationary", "oval", "x");
  number_class["class"] = 3;
  const std::vector<std::tuple<std::string, std::string, std::string>> bad{
      {label_request("00000000deadbeef", "stationary", "oval", "x").dump(), "application/json",
       "point_id: no finished point"},
      {label_request(point, "spinning", "oval", "x").dump(), "application/json",
       "class: must be one of stationary"},
      {label_request(point, "stationary", "square", "x").dump(), "application/json",
       "shape: must be one of circular"},
      {label_request(point, "stationary", "oval", "x", std::string(2001, 'n')).dump(),
       "application/json", "note: at most 2000 bytes"},
      {no_labeller.dump(), "application/json", "labeller: required"},
      {label_request(point, "stationary", "oval", "  ").dump(), "application/json",
       "labeller: required"},
      {extra.dump(), "application/json", "margin: unknown field"},
      {number_class.dump(), "application/json", "class: must be a string"},
      {"{\"point_id\": ", "application/json", "body: must be a JSON object"},
      {"[1, 2]", "application/json", "body: must be a JSON object"},
      {label_request(point, "stationary", "oval", "x").dump(), "text/plain",
       "Content-Type: must be application/json"},
  };
  for (const auto& [body, type, message] : bad) {
    SCOPED_TRACE(message);
    const Answer a = post(server.port(), body, type);
    EXPECT_EQ(a.status, 400) << a.body;
    EXPECT_EQ(a.body.rfind(message, 0), 0u) << a.body;
    EXPECT_EQ(std::count(a.body.begin(), a.body.end(), '\n'), 1) << a.body;
  }
  EXPECT_TRUE(labels_in(db_).empty());
  // The same server writes a good label: the refusals were the rules, not a dead server.
  const Answer ok = post(server.port(), label_request(point, "stationary", "oval", "x").dump());
  EXPECT_EQ(ok.status, 200) << ok.body;
  EXPECT_EQ(labels_in(db_).size(), 1u);
  EXPECT_TRUE(server.stop().ok()) << server.err();
}

TEST_F(Labelling, TheExportHoldsEveryLabelWithItsPointRunFileAndAxes) {
  const auto points = finished_points(db_);
  const std::string a = points.begin()->first, b = std::next(points.begin())->first;
  const fs::path file = tmp_->path / "labels.json";
  const Result none =
      run_amoeba({"labels", "export", "--db", db_.string(), "-o", file.string()}, tmp_->path);
  ASSERT_EQ(none.code, 0) << none.err;
  EXPECT_EQ(json::parse(read_text(file))["runs"], json::array()) << "nothing labelled yet";
  {
    Server server(db_, page(), tmp_->path);
    ASSERT_NE(server.port(), 0);
    for (const json& l : {label_request(a, "stationary", "circular", "ana", "first look"),
                          label_request(a, "persistent_runner", "oval", "ana", "changed my mind"),
                          label_request(a, "persistent_runner", "egg", "ben"),
                          label_request(b, "unsure", "unsure", "ben", "too short to tell")}) {
      const Answer r = post(server.port(), l.dump());
      ASSERT_EQ(r.status, 200) << r.body;
    }
    EXPECT_TRUE(server.stop().ok()) << server.err();
  }
  const Result r =
      run_amoeba({"labels", "export", "--db", db_.string(), "-o", file.string()}, tmp_->path);
  ASSERT_EQ(r.code, 0) << r.err;
  const json set = json::parse(read_text(file));
  EXPECT_EQ(set["format"], "amoeba-labels/1");
  ASSERT_EQ(set["runs"].size(), 2u);

  // Every row of the table comes back, once, with its point, in the order it was written.
  std::vector<amoeba::sweep::Label> back;
  for (const auto& run : set["runs"]) {
    const std::string id = run["point_id"];
    ASSERT_TRUE(points.count(id)) << id;
    EXPECT_TRUE(fs::exists(run["run_file"].get<std::string>())) << run["run_file"];
    EXPECT_EQ(fs::path(run["run_file"].get<std::string>()).filename(), "run.h5");
    EXPECT_EQ(run["run"]["kC"].dump(), points.at(id).at("kC"));
    EXPECT_EQ(run["run"]["k_sigma"].dump(), points.at(id).at("k_sigma"));
    EXPECT_EQ(run["run"]["profile"], points.at(id).at("profile"));
    EXPECT_EQ(run["run"]["axes"], json::parse(points.at(id).at("axes_json")));
    for (const auto& l : run["labels"])
      back.push_back({id, l["class"].get<std::string>(), l["shape"].get<std::string>(),
                      l["note"].get<std::string>(), l["labeller"].get<std::string>(),
                      l["labelled_at"].get<std::string>()});
  }
  auto rows = labels_in(db_);
  ASSERT_EQ(back.size(), rows.size());
  const auto key = [](const amoeba::sweep::Label& l) {
    return std::tie(l.point_id, l.labelled_at, l.labeller, l.motility_class, l.shape, l.note);
  };
  const auto order = [&](const auto& x, const auto& y) { return key(x) < key(y); };
  std::stable_sort(back.begin(), back.end(), order);
  std::stable_sort(rows.begin(), rows.end(), order);
  for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_TRUE(key(back[i]) == key(rows[i])) << i;

  // The latest label per labeller counts: a and its agreed class, b unsure (no class).
  for (const auto& run : set["runs"]) {
    if (run["point_id"] == a) {
      EXPECT_EQ(run["labels"].size(), 3u);
      EXPECT_EQ(run["labels"][0]["note"], "first look");
      ASSERT_EQ(run["current"].size(), 2u);
      EXPECT_EQ(run["current"][0]["labeller"], "ana");
      EXPECT_EQ(run["current"][0]["class"], "persistent_runner");
      EXPECT_EQ(run["current"][0]["shape"], "oval");
      EXPECT_EQ(run["label"], "persistent_runner");
      EXPECT_EQ(run["reason"], "ana: changed my mind");
      EXPECT_FALSE(run.contains("shape")) << "ana says oval, ben egg";
    } else {
      EXPECT_EQ(run["labels"].size(), 1u);
      EXPECT_FALSE(run.contains("label"));
      EXPECT_FALSE(run.contains("shape"));
    }
  }
}

TEST(LabellingCommands, BadArgumentsAreRefusedInOneLine) {
  TempDir tmp;
  expect_refused({"labels", "serve", "--db", (tmp.path / "x.db").string()}, tmp.path,
                 "--page: required for serve");
  expect_refused(
      {"labels", "serve", "--db", (tmp.path / "x.db").string(), "--page", tmp.path.string()},
      tmp.path, "--db: no database");
  expect_refused({"labels", "serve", "--db", (tmp.path / "x.db").string(), "--page",
                  tmp.path.string(), "--port", "70000"},
                 tmp.path, "--port: must be in 0..65535");
  write_text(tmp.path / "x.db", "");
  expect_refused(
      {"labels", "serve", "--db", (tmp.path / "x.db").string(), "--page", tmp.path.string()},
      tmp.path, "--page: " + tmp.path.string() + " holds no labelling page");
  fs::remove(tmp.path / "x.db");
  expect_refused({"labels", "export", "--db", (tmp.path / "x.db").string()}, tmp.path,
                 "-o: required for export");
  expect_refused({"labels", "export", "--db", (tmp.path / "x.db").string(), "-o",
                  (tmp.path / "l.json").string()},
                 tmp.path, "--db: no database");
  expect_refused({"report", "--db", (tmp.path / "x.db").string(), "--show-axes", "-o",
                  (tmp.path / "r").string()},
                 tmp.path, "--show-axes: only with --label");
  EXPECT_FALSE(fs::exists(tmp.path / "l.json"));
}

}  // namespace
}  // namespace sweep_test
