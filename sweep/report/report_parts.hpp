#pragma once
// What the sweep report and the labelling page share: the folder built beside its place and
// renamed into it only when whole, HTML escaping, and a point's pictures drawn into its folder.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace amoeba::sweep {

std::string html_escape(const std::string& s);

// The output folder of a page: -o is checked (its parent exists; an existing folder is
// replaced only if it holds an index.html), everything is written into path() and commit()
// renames it into place; a folder never committed is removed, so a failure leaves no half page.
class PageFolder {
 public:
  explicit PageFolder(const std::filesystem::path& out);
  ~PageFolder();
  PageFolder(const PageFolder&) = delete;
  PageFolder& operator=(const PageFolder&) = delete;
  const std::filesystem::path& path() const { return build_; }
  const std::filesystem::path& out() const { return out_; }
  void commit();

 private:
  std::filesystem::path out_, build_;
  bool committed_ = false;
};

// A movie of the folder: a player for an .mp4 (with a link to the file), an image for a .gif.
std::string movie_html(const std::string& file);

struct PointPictures {
  std::vector<std::pair<std::string, std::string>> plots;  // {kind, file in the folder}
  std::string movie;                                       // file in the folder, or empty
  // No picture failed (one the run cannot give, a frozen run's flow, is not a failure): only
  // then may a later report take them over.
  bool complete = true;
};

// The run plots of `kinds` and, if `movie`, the movie (mp4, else gif) of one run into `dir`;
// what could not be drawn is named on stderr with `name`.
PointPictures draw_point(const std::string& name, const std::filesystem::path& run_h5,
                         const std::filesystem::path& dir, const std::vector<std::string>& kinds,
                         bool movie, const std::filesystem::path& python);

struct PointToDraw {
  std::string name;
  std::filesystem::path run_h5, dir;
  // The point's folder in the report this one replaces (may not exist): its pictures are taken
  // over, not drawn again, when they were drawn from the same run file (size and time), of the
  // same kinds, by the same scripts.
  std::filesystem::path earlier;
};

// draw_point for every point, `jobs` points at a time (each picture is a process of its own, so
// the threads that start them only wait), or its earlier pictures taken over (hard links, as the
// new report is built beside the old, and said on stderr); the pictures in the order of
// `points`.
std::vector<PointPictures> draw_points(const std::vector<PointToDraw>& points,
                                       const std::vector<std::string>& kinds, bool movie,
                                       const std::filesystem::path& python, int jobs);

}  // namespace amoeba::sweep
