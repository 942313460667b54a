// Runs a program (the built `cpsdrive` or an hls tool) as a child process and captures what a user
// would see: the exit status, stdout and stderr, kept apart so a test can check that stdout holds
// exactly one JSON document while progress and errors went to stderr.
#pragma once

#include <string>
#include <vector>

namespace cpsdrive::test {

struct program_result {
  int exit_code = -1;  // -1: did not exit normally (killed by a signal)
  std::string out;
  std::string err;
};

// Runs `program` with `args` (no shell); throws std::runtime_error when it cannot be started.
program_result run_program(const std::string& program, const std::vector<std::string>& args);

// A fresh empty folder under the system's temp directory, for files a command writes.
std::string make_temp_dir();

}  // namespace cpsdrive::test
