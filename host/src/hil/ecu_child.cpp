// cpsdrive::host::hil cpsdrive-ecu as a child process (ecu_child.hpp).
#include "cpsdrive/host/hil/ecu_child.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace cpsdrive::host::hil {
namespace {

int shell_status(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

}  // namespace

ecu_child::ecu_child(const std::string& program, const std::vector<std::string>& args) {
  std::vector<std::string> all{program};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  // An exec failure travels back through a close-on-exec pipe: EOF means the program runs.
  int report[2];
  if (::pipe2(report, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid_ == 0) {
    // The ECU must not outlive the host: a host killed by a signal runs no destructor.
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);
    ::execv(program.c_str(), argv.data());
    const int err = errno;
    (void)!::write(report[1], &err, sizeof err);
    ::_exit(127);
  }
  ::close(report[1]);
  int err = 0;
  const ssize_t n = ::read(report[0], &err, sizeof err);
  ::close(report[0]);
  if (n == static_cast<ssize_t>(sizeof err)) {
    ::waitpid(pid_, nullptr, 0);
    reaped_ = true;
    throw std::runtime_error(
        "cannot start the ECU '" + program + "': " + std::strerror(err) +
        " (build it: cmake --build build/default --target cpsdrive-ecu, or give --ecu PATH)");
  }
}

ecu_child::~ecu_child() {
  if (!reaped_) stop(std::chrono::milliseconds(2000));
}

bool ecu_child::running() {
  if (reaped_) return false;
  int status = 0;
  const pid_t r = ::waitpid(pid_, &status, WNOHANG);
  if (r == pid_) {
    reaped_ = true;
    status_ = shell_status(status);
    return false;
  }
  return true;
}

void ecu_child::press_reset() {
  if (running()) ::kill(pid_, SIGUSR1);
}

void ecu_child::kill_now() {
  if (!running()) return;
  ::kill(pid_, SIGKILL);
  killed_ = true;
}

int ecu_child::stop(std::chrono::milliseconds grace) {
  if (reaped_) return status_;
  ::kill(pid_, SIGTERM);
  const auto until = std::chrono::steady_clock::now() + grace;
  while (running()) {
    if (std::chrono::steady_clock::now() > until) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
      reaped_ = true;
      status_ = shell_status(status);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return status_;
}

}  // namespace cpsdrive::host::hil
