#pragma once
/// The CLI's command registry. Each cli/cmd_*.cpp registers one command
/// with a static TERRAMOB_REGISTER_COMMAND; main.cpp dispatches on argv[1].
/// Commands only parse options, call io and the library, and write results.

#include <string>
#include <vector>

namespace terramob::cli {

/// Exit codes of every command (documented in README and --help).
enum ExitCode : int {
  kExitOk = 0,        ///< success
  kExitInternal = 1,  ///< unexpected internal error (a bug: please report)
  kExitBadInput = 2,  ///< bad command line or bad input file
  kExitOutput = 3,    ///< an output file could not be written
};

/// Runs a command with argv[0] = command name. Returns an ExitCode; throws
/// InputError / OutputError / boost::program_options::error, mapped by main.
using CommandFunction = int (*)(int argc, char** argv);

struct Command {
  std::string name;
  std::string summary;
  CommandFunction run;
};

bool RegisterCommand(const Command& command);
const std::vector<Command>& Commands();

}  // namespace terramob::cli

#define TERRAMOB_CONCAT_INNER(a, b) a##b
#define TERRAMOB_CONCAT(a, b) TERRAMOB_CONCAT_INNER(a, b)
/// Registers `function` (any expression naming a CommandFunction) at static
/// initialisation.
#define TERRAMOB_REGISTER_COMMAND(name, summary, function)                       \
  static const bool TERRAMOB_CONCAT(terramob_registered_command_, __COUNTER__) = \
      ::terramob::cli::RegisterCommand({name, summary, function})
