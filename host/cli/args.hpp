// cpsdrive::cli options of the subcommands, on CLI11. A subcommand declares each option through
// option_set, typed and checked, so a bad value fails the same way everywhere: CLI11 prefixes the
// option's name ("--steps: value 0 not in range [1, 10000000]") and main() turns the error into exit
// code 2. The checks read the text strictly before CLI11 converts it (CLI11 2.1 alone would accept
// "0x10" as 16 and wrap "-5" into a huge unsigned value). --help shows every option's type, range or
// choices and default.
//
// Only args.cpp and main.cpp include CLI11: each inclusion costs about 10 s of -O3 compile time (its
// global validator objects), so the command files see CLI::App as a declared name only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace cpsdrive::cli {

// Exit codes of the cpsdrive executable (docs/cli.md).
inline constexpr int exit_ok = 0;
inline constexpr int exit_failure = 1;  // the command ran and failed (e.g. the port is taken)
inline constexpr int exit_usage = 2;    // bad command line

// A bad command line found after parsing (e.g. two options that contradict each other): exit 2.
class usage_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Returns "" when `text` is acceptable, else what is wrong with it (CLI11 prefixes the option).
using text_check = std::function<std::string(const std::string& text)>;

// The options of one subcommand. `name` is the long form with its dashes ("--steps"), `type` the
// placeholder shown in --help ("N"); the value bound holds the default, shown in --help, and
// receives what the user gave. Each option may be given once.
class option_set {
 public:
  explicit option_set(CLI::App& app) : app_(app) {}

  // Shown under the options in --help: what the command does, where its doc is.
  void footer(const std::string& text);

  // A decimal integer in [min, max].
  void integer(const std::string& name, int& value, std::int64_t min, std::int64_t max,
               const std::string& type, const std::string& help);
  void integer(const std::string& name, std::size_t& value, std::int64_t min, std::int64_t max,
               const std::string& type, const std::string& help);
  // A decimal integer >= 0 that fits 64 bits (seeds; counts where 0 means "no limit").
  void whole_number(const std::string& name, std::uint64_t& value, const std::string& type,
                    const std::string& help);
  // A finite decimal number in [min, max] (no nan, no inf).
  void real(const std::string& name, double& value, double min, double max, const std::string& type,
            const std::string& help);
  // One of `allowed`, spelled exactly; --help lists them. `required`: the option must be given.
  void choice(const std::string& name, std::string& value, const std::vector<std::string>& allowed,
              const std::string& type, const std::string& help, bool required = false);
  // Any text but the empty string (paths, interface names); `required`: the option must be given.
  void text(const std::string& name, std::string& value, const std::string& type, const std::string& help,
            bool required = false);
  // Text that `check` accepts (e.g. a frame size "800x600").
  void checked_text(const std::string& name, std::string& value, const std::string& type,
                    const std::string& help, text_check check);
  // A flag: false unless given.
  void flag(const std::string& name, bool& value, const std::string& help);
  // --config FILE: the command also reads its options from a file (config_file.hpp); main() splices the
  // file's settings into the command line before parsing (with_config_settings below).
  // `foreign_section`: another command whose files it reads too, taking from them only the settings
  // named in `shared` (eval reads train's config.toml: the task, network, gamma and reward scale).
  void config_file(std::string& path, const std::string& foreign_section = {},
                   const std::vector<std::string>& shared = {});
  // Positional arguments (e.g. can-encode's "signal=value" pairs), any number of them.
  void positionals(const std::string& name, std::vector<std::string>& values, const std::string& type,
                   const std::string& help);

 private:
  CLI::App& app_;
};

// The command line after the program name (args[0] is the command): when the command has --config
// and it is given, the file's settings are inserted after args[0] as options, except those the command
// line gives itself (it wins). Throws usage_error naming the file (and line) for an unreadable file, a
// malformed line, or a setting the command does not have.
std::vector<std::string> with_config_settings(const CLI::App& command, const std::vector<std::string>& args);

// Every option of the parsed command (but --config, --help and the output switches listed in `except`)
// as a configuration file that `--config` reads back to the same settings.
std::string effective_config(const CLI::App& command, const std::vector<std::string>& except);

}  // namespace cpsdrive::cli
