#pragma once
// Runs an embedded Python script (the plots) as a worker process in a private scratch folder:
// the script and its input files live there and go with it, whatever happens. The shared
// figure module (sweep/report/figure_check.py) is written there too, for the script to import.
#include <filesystem>
#include <string>
#include <vector>

namespace amoeba::sweep {

struct ScriptResult {
  bool ok = false;
  std::string out;    // its stdout
  std::string error;  // "exit code 1: <its stderr>" when not ok
};

// `files` are written into the scratch folder first ({name, content}); in `args`, "@name"
// stands for the path of such a file.
ScriptResult run_python(const std::filesystem::path& python, const char* script,
                        const std::vector<std::pair<std::string, std::string>>& files,
                        const std::vector<std::string>& args, double timeout_s = 600);

// The temporary name beside `picture` that a script writes it under (the same folder, so the
// rename into place is atomic).
std::filesystem::path partial_picture(const std::filesystem::path& picture);
// Renames the partial of a picture that was drawn into place, or removes it; whether the picture
// is now in place (a drawn picture must have been written).
bool place_picture(const std::filesystem::path& picture, bool drawn);

// A picture drawn by a script: `args` name its file as "@picture", which stands for a temporary
// name beside `picture` (same folder, so the rename is atomic). The picture is renamed into place
// only when the script succeeded and wrote it; otherwise the temporary is removed, r.ok is false
// and nothing is at `picture`.
ScriptResult draw_picture(const std::filesystem::path& python, const char* script,
                          const std::vector<std::pair<std::string, std::string>>& files,
                          std::vector<std::string> args, const std::filesystem::path& picture,
                          double timeout_s = 600);

}  // namespace amoeba::sweep
