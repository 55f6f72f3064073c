// `amoeba xdmf`: rewrites a run's ParaView sidecar from its run.h5, so that a run written by an
// earlier build (vx and vy as two scalars) gets the current one (a `velocity` vector too).
#include <cstdio>
#include <filesystem>
#include <string>

#include "cli/command.hpp"
#include "cli/command_line.hpp"
#include "input/one_line.hpp"
#include "io/h5.hpp"
#include "io/run_file.hpp"

namespace amoeba {
namespace {

int cmd_xdmf(int argc, char** argv) {
  std::string dir;
  CLI::App app(
      "amoeba xdmf DIR\n\n"
      "Writes DIR/run.xdmf anew from DIR/run.h5 (schemas/run-file.md): every stored snapshot\n"
      "field as a cell scalar and, with vx and vy, `velocity` as a vector. The run file is only\n"
      "read.",
      "amoeba xdmf");
  app.add_option("dir", dir, "a run directory (amoeba run --out DIR)")
      ->required()
      ->type_name("DIR");
  if (auto code = parse_command_line(app, argc, argv)) return *code;
  const auto h5 = std::filesystem::path(dir) / "run.h5";
  if (!std::filesystem::is_regular_file(h5))
    return bad_arguments(app, "no run file " + h5.string());
  try {
    RunFile(h5.string()).write_xdmf((std::filesystem::path(dir) / "run.xdmf").string());
  } catch (const h5::Error& e) {
    std::fprintf(stderr, "amoeba xdmf: %s: %s\n", h5.c_str(), one_line(e.what()).c_str());
    return kExitBadInput;
  }
  std::printf("%s\n", (std::filesystem::path(dir) / "run.xdmf").c_str());
  return kExitOk;
}

}  // namespace

Command xdmf_command() {
  return {"xdmf", "rewrite a run's ParaView sidecar (run.xdmf) from its run.h5", cmd_xdmf};
}

}  // namespace amoeba
