// cpsdrive::cli SocketCAN where the kernel has it, User-Mode Linux where not (uml_rerun.hpp).
#include "cli/uml_rerun.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <system_error>

#include "cpsdrive/host/hil/socketcan_link.hpp"

namespace cpsdrive::cli {
namespace {

std::string shell_quoted(const std::string& a) {
  std::string q(1, '\'');
  for (char c : a) {
    if (c == '\'') {
      q.append("'\\''");
    } else {
      q.push_back(c);
    }
  }
  q.push_back('\'');
  return q;
}

bool opens(const std::string& interface) {
  try {
    host::hil::socketcan_link probe(interface);
    return true;
  } catch (const std::system_error&) {
    return false;
  }
}

}  // namespace

std::optional<std::string> can_interface_problem(const std::string& interface) {
  try {
    host::hil::socketcan_link probe(interface);
    return std::nullopt;
  } catch (const std::system_error& e) {
    // vcan missing but CAN present: create it where we may (root, the vcan module).
    if (e.code().value() == ENODEV && ::geteuid() == 0 && interface.rfind("vcan", 0) == 0) {
      const std::string cmd = "modprobe vcan 2>/dev/null; ip link add dev " + shell_quoted(interface) +
                              " type vcan 2>/dev/null && ip link set up " + shell_quoted(interface);
      if (std::system(cmd.c_str()) == 0 && opens(interface)) return std::nullopt;
    }
    return std::string(e.what());
  }
}

std::vector<std::string> own_arguments(const std::string& subcommand) {
  std::ifstream cmdline("/proc/self/cmdline", std::ios::binary);
  std::vector<std::string> out;
  bool after = false;
  for (std::string a; std::getline(cmdline, a, '\0');) {
    if (after && a != "--inside-uml") out.push_back(a);
    after = after || a == subcommand;
  }
  return out;
}

std::string program_directory() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : exe.parent_path().string();
}

int rerun_in_uml(const std::string& subcommand, const std::vector<std::string>& args, int timeout_s,
                 bool quiet, const std::string& why, int vcans) {
  const std::string runner = CPSDRIVE_SOURCE_DIR "/scripts/uml/run-in-uml.sh";
  if (!quiet) {
    std::cerr << subcommand << ": " << why << "\n"
              << subcommand << ": running inside User-Mode Linux with vcan0.. (scripts/uml/run-in-uml.sh)"
              << std::endl;
  }
  std::string cmd = shell_quoted(runner) + " --timeout " + std::to_string(timeout_s) + " --vcan " +
                    std::to_string(vcans) + " -- " + shell_quoted(program_directory() + "/cpsdrive") + " " +
                    subcommand + " --inside-uml";
  for (const std::string& a : args) {
    cmd.push_back(' ');
    cmd.append(shell_quoted(a));
  }
  const int rc = std::system(cmd.c_str());
  if (rc == -1) throw std::runtime_error("cannot run " + runner);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : 1;
}

}  // namespace cpsdrive::cli
