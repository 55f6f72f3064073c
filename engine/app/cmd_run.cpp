// `amoeba run`: one scene, end to end.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cli/command.hpp"
#include "cli/command_line.hpp"
#include "scene/runner.hpp"

namespace amoeba {
namespace {

constexpr const char* kRunDescription =
    "amoeba run SCENE.json --out DIR [--until T] [--quiet]\n"
    "amoeba run --resume DIR [--until T] [--quiet]\n\n"
    "Runs a scene (schemas/scene.schema.json; `amoeba schema` prints it) and writes DIR/run.h5\n"
    "(snapshots, time series; format in schemas/run-file.md), DIR/scene.json (the resolved\n"
    "scene), DIR/checkpoint.h5 and DIR/run.xdmf (open in ParaView). Progress goes to stderr.\n"
    "--resume continues DIR from its last checkpoint, bit for bit as an uninterrupted run.\n"
    "--until stops at simulated time T instead of time.end: before it the run is 'paused',\n"
    "after it extended; either way --resume DIR --until T2 continues it.";

constexpr const char* kRunFooter =
    "exit codes: 0 finished (or paused at --until), 2 invalid scene or arguments (nothing "
    "written), 3 stopped on a\n"
    "named instability (reason in run.h5 and on stderr), 4 stopped by SIGINT/SIGTERM after\n"
    "writing a checkpoint (resumable), 6 out of memory, 7 the disk is full (resumable once\n"
    "space is freed).";

int cmd_run(int argc, char** argv) {
  RunOptions o;
  std::string resume_dir;
  CLI::App app(kRunDescription, "amoeba run");
  app.footer(kRunFooter);
  app.add_option("scene", o.scene_path, "the scene file (a new run)");
  auto* out = app.add_option("--out", o.dir, "output directory of a new run")->type_name("DIR");
  app.add_option("--resume", resume_dir, "continue the run in DIR from its checkpoint")
      ->type_name("DIR")
      ->excludes(out);
  double until = 0;
  auto* until_option =
      app.add_option("--until", until, "stop at this simulated time (s) instead of time.end")
          ->type_name("T")
          ->check(positive_seconds());
  app.add_flag("-q,--quiet", o.quiet, "no progress on stderr");
  if (auto code = parse_command_line(app, argc, argv)) return *code;
  o.resume = !resume_dir.empty();
  if (until_option->count() > 0) o.until = until;
  if (o.resume) o.dir = resume_dir;
  if (o.dir.empty() || (o.resume == !o.scene_path.empty()))
    return bad_arguments(app, "give SCENE.json --out DIR, or --resume DIR");
  const int code = run_scene(o);
  // A run that failed on its files (a full disk) leaves by _Exit: HDF5 keeps a file whose
  // close failed on its list and would touch it again in its exit handler, which then died by
  // SIGSEGV instead of exiting 1. Every file of ours is closed by now; stdio is flushed here.
  if (code == kExitFailure || code == kExitOutOfMemory || code == kExitDiskFull) {
    std::fflush(nullptr);
    std::_Exit(code);
  }
  return code;
}

}  // namespace

Command profiles_command();  // engine/app/cmd_profiles.cpp
Command schema_command();    // engine/app/cmd_schema.cpp
Command xdmf_command();      // engine/app/cmd_xdmf.cpp

std::vector<Command> engine_commands() {
  return {{"run", "run one scene into an output directory (HDF5)", cmd_run},
          profiles_command(),
          schema_command(),
          xdmf_command()};
}

}  // namespace amoeba
