// The `amoeba` executable: the composition root that lists every module's subcommands.
#include <cstdio>
#include <cstring>
#include <string>

#include "amoeba/version.hpp"
#include "analysis/cli.hpp"
#include "cli/command.hpp"
#include "cli/guarded.hpp"
#include "input/json_parse.hpp"
#include "sweep/cli/commands.hpp"

namespace amoeba {
std::vector<Command> engine_commands();  // cmd_run.cpp: run, profiles, schema
}  // namespace amoeba

namespace {

std::vector<amoeba::Command> all_commands() {
  std::vector<amoeba::Command> all;
  for (auto list : {amoeba::engine_commands, amoeba::study_commands, amoeba::analysis_commands,
                    amoeba::sweep_commands})
    for (auto& c : list()) all.push_back(c);
  return all;
}

void usage(const std::vector<amoeba::Command>& commands) {
  std::printf(
      "usage: amoeba COMMAND [ARGS]   (amoeba COMMAND --help for each; amoeba --version)\n\n"
      "commands:\n");
  for (const auto& c : commands) std::printf("  %-17s %s\n", c.name.c_str(), c.summary.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  const auto commands = all_commands();
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    usage(commands);
    return argc < 2 ? amoeba::kExitBadInput : amoeba::kExitOk;
  }
  if (!std::strcmp(argv[1], "--version")) {  // the build a result names (engine_version)
    std::printf("amoeba %s\n%s\n", amoeba::kGitDescribe, amoeba::kBuildFlags);
    return amoeba::kExitOk;
  }
  for (const auto& c : commands) {
    if (c.name != argv[1]) continue;
    // The last guard: an error a command did not word itself still ends in one line and an
    // exit code, never in std::terminate's abort.
    const std::string name = std::string("amoeba ") + argv[1];
    return amoeba::guarded<amoeba::JsonError>(
        name + ": error", [&] { return c.run(argc - 1, argv + 1); }, name + ": ");
  }
  std::fprintf(stderr, "amoeba: unknown command '%s' (see amoeba --help)\n", argv[1]);
  return amoeba::kExitBadInput;
}
