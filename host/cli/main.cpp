// `cpsdrive <command> [options]`: one CLI11 app whose subcommands come from the registry (command.hpp).
// Exit codes (docs/cli.md): 0 ok, 1 the command failed, 2 bad command line, with a message on stderr
// that names the option and the value.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <exception>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/command.hpp"
#include "cpsdrive/base/stdout_check.hpp"

namespace cpsdrive::cli {
namespace {

std::vector<command>& registry() {
  static std::vector<command> commands;  // function-local: safe from static initialisation order
  return commands;
}

// CLI11 reports leftover arguments as "The following arguments were not expected: ..." in reverse
// order; the subcommands allow extras instead, and this names the first one in the project's words.
std::string extras_message(const std::vector<std::string>& extras, const std::string& program) {
  const std::string& first = extras.front();
  if (first.size() > 1 && first[0] == '-') {
    return "unknown option '" + first.substr(0, first.find('=')) + "' (see " + program + " --help)";
  }
  return "unexpected argument '" + first + "' (this command takes no positional arguments; see " + program +
         " --help)";
}

// CLI11's ArgumentMismatch reads "--seed: 1 required N missing" and "--steps: At Most 1 required but
// received 2"; say what happened instead. Other messages ("--steps: value 0 not in range [1, 10]",
// "--log is required") already name the option and the value and pass unchanged.
std::string parse_error_message(const CLI::ParseError& e) {
  const std::string what = e.what();
  const auto colon = what.find(": ");
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) == nullptr || colon == std::string::npos) return what;
  const std::string option = what.substr(0, colon);
  if (what.find(" missing", colon) != std::string::npos) return option + ": needs a value";
  if (what.find("At Most", colon) != std::string::npos) return option + ": given more than once";
  return what;
}

}  // namespace

command_registration::command_registration(command c) {
  registry().push_back(c);
}

std::vector<command> registered_commands() {
  std::vector<command> sorted = registry();
  std::sort(sorted.begin(), sorted.end(), [](const command& a, const command& b) { return a.name < b.name; });
  return sorted;
}

}  // namespace cpsdrive::cli

namespace {

int run_cli(int argc, char** argv) {
  using namespace cpsdrive::cli;
  CLI::App app{"cpsdrive: FPGA autonomous-driving ECU platform, host side.", "cpsdrive"};
  app.footer(
      "`cpsdrive <command> --help` describes a command's options.\n"
      "Exit codes: 0 ok, 1 the command failed, 2 bad command line.");
  app.get_formatter()->column_width(36);
  app.allow_extras();  // `cpsdrive --bogus`: reported by extras_message below
  std::map<std::string, command_runner, std::less<>> runners;
  for (const command& c : registered_commands()) {
    CLI::App* sub = app.add_subcommand(std::string(c.name), std::string(c.summary));
    sub->allow_extras();  // reported by extras_message below
    sub->get_formatter()->column_width(36);
    runners.emplace(std::string(c.name), c.setup(*sub));
    // An option or flag given twice is a usage error (CLI11 counts repeated flags otherwise).
    for (CLI::Option* option : sub->get_options()) {
      if (!option->get_positional()) option->multi_option_policy(CLI::MultiOptionPolicy::Throw);
    }
  }

  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::cerr << app.help();
    return exit_usage;
  }
  // `cpsdrive help [command]` is `--help`; an unknown command gets its own message (CLI11 would say
  // "argument not expected").
  if (args[0] == "help") {
    if (args.size() == 1) {
      std::cout << app.help();
      return exit_ok;
    }
    if (runners.count(args[1]) != 0 && args.size() == 2) {
      std::cout << app.get_subcommand(args[1])->help("cpsdrive");
      return exit_ok;
    }
    std::cerr << "cpsdrive help: expected at most one known command, got '" << args[1]
              << "' (see cpsdrive --help)\n";
    return exit_usage;
  }
  if (args[0].empty() || (args[0][0] != '-' && runners.count(args[0]) == 0)) {
    std::cerr << "cpsdrive: unknown command '" << args[0] << "' (see cpsdrive --help)\n";
    return exit_usage;
  }

  const std::string program = args[0][0] == '-' ? "cpsdrive" : "cpsdrive " + args[0];
  try {
    // A command's --config file becomes options on its command line (args.hpp); CLI11 parses a vector
    // given in reverse order.
    std::vector<std::string> line = args;
    if (args[0][0] != '-') line = with_config_settings(*app.get_subcommand(args[0]), args);
    std::reverse(line.begin(), line.end());
    app.parse(line);
  } catch (const usage_error& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return exit_usage;
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);  // prints the help of the subcommand that asked for it, on stdout, exit 0
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << program << ": " << parse_error_message(e) << "\n";
    return exit_usage;
  }
  if (!app.remaining().empty()) {
    std::cerr << program << ": " << extras_message(app.remaining(), program) << "\n";
    return exit_usage;
  }
  const std::vector<CLI::App*> chosen = app.get_subcommands();
  if (chosen.empty()) {  // only top-level options, e.g. `cpsdrive --`
    std::cerr << app.help();
    return exit_usage;
  }
  CLI::App& sub = *chosen.front();
  if (!sub.remaining().empty()) {
    std::cerr << program << ": " << extras_message(sub.remaining(), program) << "\n";
    return exit_usage;
  }
  try {
    return runners.at(sub.get_name())();
  } catch (const usage_error& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return exit_usage;
  } catch (const std::exception& e) {
    std::cerr << program << ": error: " << e.what() << "\n";
    return exit_failure;
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Help, figures and JSON all go to stdout: a run whose stdout could not be written has failed.
  return cpsdrive::base::exit_code_after_stdout(run_cli(argc, argv), "cpsdrive");
}
