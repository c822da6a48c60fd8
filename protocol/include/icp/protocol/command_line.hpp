#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <optional>
#include <string>

#ifndef ICP_VERSION
#define ICP_VERSION "unknown"
#endif

/// The command-line conventions every binary of the project keeps (the
/// scripts keep them too): `--help` and `--version` print to standard
/// output and exit 0; a bad option or argument is named on standard error
/// and exits 1 (CLI11's own codes, 106 or 109, say nothing to a shell).
namespace icp::protocol {

/// Parses the command line into `app` (adding `--version`, "NAME VERSION").
/// Returns the exit code when the program should stop now, or nullopt.
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
  const std::string name =
      argc > 0 ? std::filesystem::path(argv[0]).filename().string() : std::string("icpgolog");
  app.set_version_flag("--version", name + " " + ICP_VERSION);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 1;
  }
  return std::nullopt;
}

}  // namespace icp::protocol
