// cpsdrive::cli the commands that need SocketCAN (hil, hil-bench) on machines whose kernel has none:
// whether the interface can be had (opened, or created where the kernel has vcan and we are root), and
// running the same command inside User-Mode Linux with vcan0 there (scripts/uml/run-in-uml.sh,
// docs/uml-harness.md), passing the command line through unchanged plus --inside-uml.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace cpsdrive::cli {

// std::nullopt when `interface` can be opened; else why not.
std::optional<std::string> can_interface_problem(const std::string& interface);
// This process's arguments after the subcommand's name (from /proc/self/cmdline), without --inside-uml.
std::vector<std::string> own_arguments(const std::string& subcommand);
// The directory of the running program (cpsdrive-ecu is built beside it).
std::string program_directory();
// Runs `cpsdrive <subcommand> --inside-uml <args>` in a UML guest with one vcan; its exit status.
int rerun_in_uml(const std::string& subcommand, const std::vector<std::string>& args, int timeout_s,
                 bool quiet, const std::string& why, int vcans = 1);

}  // namespace cpsdrive::cli
