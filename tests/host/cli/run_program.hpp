// Runs a program (the built `cpsdrive` or an hls tool) as a child process and captures what a user
// would see: the exit status, stdout and stderr, kept apart so a test can check that stdout holds
// exactly one JSON document while progress and errors went to stderr.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace cpsdrive::test {

struct program_result {
  int exit_code = -1;  // -1: did not exit normally (killed by a signal)
  std::string out;
  std::string err;
  bool timed_out = false;  // finish_program's timeout killed it
};

// Runs `program` with `args` (no shell); throws std::runtime_error when it cannot be started.
program_result run_program(const std::string& program, const std::vector<std::string>& args);

// The same in two halves, for a test that talks to the program while it runs (a pty, a growing file,
// a signal): stdin is /dev/null, stdout and stderr go to files in a fresh folder.
struct started_program {
  pid_t pid = -1;
  std::string dir, out_path, err_path;
};
started_program start_program(const std::string& program, const std::vector<std::string>& args);
// Waits for it to exit (SIGKILL after `timeout`, so a hang fails the test instead of the suite; 0 or
// less: no timeout), reads what it printed, removes the folder.
program_result finish_program(started_program& p, std::chrono::seconds timeout = std::chrono::seconds(60));

// A fresh empty folder under the system's temp directory, for files a command writes.
std::string make_temp_dir();

}  // namespace cpsdrive::test
