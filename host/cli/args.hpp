// cpsdrive::cli option checks shared by the subcommands, on CLI11. Every option of every subcommand is
// typed and checked by one of these validators, so a bad value fails the same way everywhere: CLI11
// prefixes the option's name ("--steps: value 0 not in range [1, 10000000]") and main() turns the
// error into exit code 2. The validators check the text strictly before CLI11 converts it (CLI11 2.1
// would accept "0x10" as 16 and wrap "-5" into a huge unsigned value).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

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

// A decimal integer in [min, max]; the help shows the range as "[min, max]".
CLI::Validator integer_in(std::int64_t min, std::int64_t max);
// A decimal integer >= 0 that fits 64 bits (seeds, counts where 0 means "no limit").
CLI::Validator whole_number();
// A finite decimal number in [min, max] (no nan, no inf).
CLI::Validator real_in(double min, double max);
// One of `allowed`, spelled exactly; the help lists them.
CLI::Validator one_of(std::vector<std::string> allowed);
// Any text but the empty string (paths, interface names).
CLI::Validator not_empty();

}  // namespace cpsdrive::cli
