#include "run_program.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace cpsdrive::test {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::string make_temp_dir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "cpsdrive-cli-test-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + pattern);
  return pattern;
}

started_program start_program(const std::string& program, const std::vector<std::string>& args) {
  // Files, not pipes: a child writing a lot to both streams cannot block on a full pipe.
  started_program p;
  p.dir = make_temp_dir();
  p.out_path = p.dir + "/stdout";
  p.err_path = p.dir + "/stderr";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, p.out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0600);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, p.err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0600);
  std::vector<std::string> argv_text{program};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int rc = ::posix_spawn(&p.pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    std::filesystem::remove_all(p.dir);
    throw std::runtime_error("cannot start " + program);
  }
  return p;
}

program_result finish_program(started_program& p, std::chrono::seconds timeout) {
  program_result r;
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const pid_t w = ::waitpid(p.pid, &status, timeout.count() > 0 ? WNOHANG : 0);
    if (w == p.pid) break;
    if (w < 0 && errno != EINTR) throw std::runtime_error("waitpid failed");
    if (w == 0 && std::chrono::steady_clock::now() > deadline) {
      ::kill(p.pid, SIGKILL);
      ::waitpid(p.pid, &status, 0);
      r.timed_out = true;
      break;
    }
    if (w == 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(p.out_path);
  r.err = slurp(p.err_path);
  std::filesystem::remove_all(p.dir);
  p.pid = -1;
  return r;
}

program_result run_program(const std::string& program, const std::vector<std::string>& args) {
  started_program p = start_program(program, args);
  return finish_program(p, std::chrono::seconds(0));  // no timeout of its own: CTest's is the bound
}

}  // namespace cpsdrive::test
