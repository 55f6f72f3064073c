#pragma once
// The report's compare page (compare.html?points=ID,ID,...): the chosen points side by side,
// one column each with its caption and its trajectory, kymograph and class timeline. The page
// holds every point of the sweep and lays out the chosen ones itself (plain JavaScript, offline),
// so a comparison is a link; the report's table builds that link from the ticked rows.
#include <filesystem>
#include <string>
#include <vector>

namespace amoeba::sweep {

struct ComparedPoint {
  std::string id;                     // the point's folder under points/
  std::string caption;                // start, couplings, class, margin, speed
  std::vector<std::string> pictures;  // files in its folder, in the order shown
};

// The run plots a comparison shows, in order, where a point has them.
const std::vector<std::string>& compared_plot_kinds();

void write_compare_page(const std::filesystem::path& file,
                        const std::vector<ComparedPoint>& points);

}  // namespace amoeba::sweep
