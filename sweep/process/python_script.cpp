#include "sweep/process/python_script.hpp"

#include <chrono>
#include <fstream>
#include <iterator>
#include <thread>

#include "amoeba/sweep_embedded.hpp"
#include "sweep/process/pool.hpp"
#include "sweep/process/scratch_dir.hpp"

namespace amoeba::sweep {

namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
}  // namespace

ScriptResult run_python(const fs::path& python, const char* script,
                        const std::vector<std::pair<std::string, std::string>>& files,
                        const std::vector<std::string>& args, double timeout_s) {
  ScratchDir scratch("amoeba-py");
  std::ofstream(scratch.path / "script.py") << script;
  // Beside the script, so its `import figure_check` and `import class_style` find the shared
  // modules.
  std::ofstream(scratch.path / "figure_check.py") << kFigureCheckModule;
  std::ofstream(scratch.path / "class_style.py") << kClassStyleModule;
  for (const auto& [name, content] : files) std::ofstream(scratch.path / name) << content;
  std::vector<std::string> argv{python.string(), (scratch.path / "script.py").string()};
  for (const auto& a : args)
    argv.push_back(!a.empty() && a[0] == '@' ? (scratch.path / a.substr(1)).string() : a);
  Pool pool;
  const fs::path out = scratch.path / "script.stdout", err = scratch.path / "script.stderr";
  pool.start(Job{"python", argv, out, err, timeout_s});
  for (;;) {
    for (const auto& o : pool.poll()) {
      ScriptResult r;
      r.ok = o.ok();
      r.out = slurp(out);
      if (!r.ok) r.error = python.string() + " " + o.describe() + ": " + slurp(err);
      return r;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

fs::path partial_picture(const fs::path& picture) {
  const fs::path target = fs::absolute(picture);
  return target.parent_path() /
         ("." + target.stem().string() + ".partial" + target.extension().string());
}

bool place_picture(const fs::path& picture, bool drawn) {
  const fs::path partial = partial_picture(picture);
  std::error_code ec;
  if (drawn && fs::exists(partial)) {
    fs::rename(partial, fs::absolute(picture));
    return true;
  }
  fs::remove(partial, ec);
  return false;
}

ScriptResult draw_picture(const fs::path& python, const char* script,
                          const std::vector<std::pair<std::string, std::string>>& files,
                          std::vector<std::string> args, const fs::path& picture,
                          double timeout_s) {
  for (auto& a : args)
    if (a == "@picture") a = partial_picture(picture).string();
  ScriptResult r = run_python(python, script, files, args, timeout_s);
  if (place_picture(picture, r.ok)) return r;
  if (r.ok) r.error = "the script wrote no " + picture.filename().string();
  r.ok = false;
  return r;
}

}  // namespace amoeba::sweep
