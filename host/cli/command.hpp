// cpsdrive::cli subcommand registry. A subcommand is one file host/cli/cmd_<name>.cpp holding a
// static `command_registration` (picked up by the build's glob), so adding train, eval or hil means
// adding a file; main() builds the CLI11 app from the registry and dispatches.
#pragma once

#include <functional>
#include <string_view>
#include <vector>

namespace CLI {
class App;
}

namespace cpsdrive::cli {

// What runs once the command line parsed: returns the exit code (throw usage_error for exit code 2,
// any other exception for 1).
using command_runner = std::function<int()>;

struct command {
  std::string_view name;     // as typed: `cpsdrive <name> ...`
  std::string_view summary;  // one line for `cpsdrive --help`
  // Declares the subcommand's options on `app` (a CLI11 subcommand), bound to state the returned
  // runner owns.
  command_runner (*setup)(CLI::App& app);
};

// All registered commands, sorted by name.
std::vector<command> registered_commands();

struct command_registration {
  explicit command_registration(command c);
};

}  // namespace cpsdrive::cli
