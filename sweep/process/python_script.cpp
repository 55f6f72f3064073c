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

ScriptResult draw_picture(const fs::path& python, const char* script,
                          const std::vector<std::pair<std::string, std::string>>& files,
                          std::vector<std::string> args, const fs::path& picture,
                          double timeout_s) {
  const fs::path target = fs::absolute(picture);
  const fs::path partial = target.parent_path() / ("." + target.stem().string() + ".partial" +
                                                   target.extension().string());
  for (auto& a : args)
    if (a == "@picture") a = partial.string();
  ScriptResult r = run_python(python, script, files, args, timeout_s);
  std::error_code ec;
  if (r.ok && fs::exists(partial)) {
    fs::rename(partial, target);
    return r;
  }
  fs::remove(partial, ec);
  if (r.ok) r.error = "the script wrote no " + target.filename().string();
  r.ok = false;
  return r;
}

}  // namespace amoeba::sweep
