// cpsdrive::host::hil cpsdrive-ecu as a child process of `cpsdrive hil`: started with fork and exec (its
// stderr is ours; it gets SIGTERM when the host dies, PR_SET_PDEATHSIG, so no ECU is left behind), signalled
// (SIGUSR1: the board's reset switch; SIGKILL: a crashed ECU, for the fault tests), stopped with SIGTERM and
// waited for (SIGKILL after a grace period). Part of host/.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace cpsdrive::host::hil {

class ecu_child {
 public:
  // Throws std::runtime_error naming the program when it cannot be started.
  ecu_child(const std::string& program, const std::vector<std::string>& args);
  ~ecu_child();  // stops it if still running
  ecu_child(const ecu_child&) = delete;
  ecu_child& operator=(const ecu_child&) = delete;

  pid_t pid() const noexcept { return pid_; }
  bool running();
  void press_reset();  // SIGUSR1
  void kill_now();     // SIGKILL: no shutdown, no stats file
  // SIGTERM, then waits up to `grace` (SIGKILL after it); returns the exit status as the shell shows
  // it (128 + signal for a signal), or -1 when it was already reaped.
  int stop(std::chrono::milliseconds grace = std::chrono::milliseconds(5000));
  bool killed() const noexcept { return killed_; }

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  bool killed_ = false;
  int status_ = -1;
};

}  // namespace cpsdrive::host::hil
