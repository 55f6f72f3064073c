#pragma once
// Parsing a subcommand's arguments with CLI11, under the exit-code contract of command.hpp:
// --help prints the usage on stdout (exit 0); a bad argument gives one line on stderr naming
// the option and the rule, and exit 2.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "cli/command.hpp"
#include "input/one_line.hpp"

namespace amoeba {

// Parses argv (argv[0] the subcommand) into `app`; nullopt when the command should go on, else
// the exit code to return.
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    return std::nullopt;
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s (see --help)\n", app.get_name().c_str(),
                 one_line(e.what()).c_str());
    return kExitBadInput;
  }
}

// A time in seconds: a finite number > 0 (inf and nan are refused: a run told to stop at
// t = inf would never end).
inline CLI::Validator positive_seconds() {
  return CLI::Validator(
      [](const std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        return end != text.c_str() && *end == '\0' && std::isfinite(v) && v > 0
                   ? ""
                   : "must be a finite number > 0, got " + text;
      },
      "SECONDS");
}

// One line on stderr for an argument combination the parser cannot express; returns exit 2.
inline int bad_arguments(const CLI::App& app, const std::string& rule) {
  std::fprintf(stderr, "%s: %s (see --help)\n", app.get_name().c_str(), one_line(rule).c_str());
  return kExitBadInput;
}

}  // namespace amoeba
