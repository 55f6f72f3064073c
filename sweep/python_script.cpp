#include "sweep/python_script.hpp"

#include <chrono>
#include <fstream>
#include <iterator>
#include <thread>

#include "sweep/pool.hpp"
#include "sweep/scratch_dir.hpp"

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

}  // namespace amoeba::sweep
