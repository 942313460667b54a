// cpsdrive::base removal of half-written temp files when SIGINT or SIGTERM ends the process.
//
// atomic_file registers its temp file here while it is open. A registration installs a handler for
// SIGINT and SIGTERM, but only where the signal still has its default action (a program
// that handles the signals itself, e.g. with a Boost.Asio signal_set, shuts down through its own
// code, and the destructors remove the temp files). The handler unlinks every registered temp file
// (unlink is async-signal-safe), restores the default action and raises the signal again, so the
// process still ends "killed by SIGINT/SIGTERM" as its parent expects.
//
// Slots are a fixed, static array: no allocation, nothing a signal handler could find half built.
// A program with more than temp_file_slots files open at once still works; the extra ones are
// removed by their destructors only.
#pragma once

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstddef>
#include <cstring>

namespace cpsdrive::base {

inline constexpr std::size_t temp_file_slots = 32;
inline constexpr std::size_t temp_file_path_max = 4096;

namespace detail {

// state: 0 free, 1 claimed (the path is being copied in), 2 published (the handler may unlink it).
struct temp_file_slot {
  std::atomic<int> state{0};
  char path[temp_file_path_max] = {};
};

inline temp_file_slot temp_file_table[temp_file_slots];

inline void remove_temp_files_and_reraise(int sig) {
  for (temp_file_slot& s : temp_file_table) {
    if (s.state.load(std::memory_order_acquire) == 2) ::unlink(s.path);
  }
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

// Checked at every registration (one sigaction call per signal, next to the open() of a file): a
// signal whose action is the default gets the handler; one the program handles is left alone.
inline void install_temp_file_handlers() {
  for (const int sig : {SIGINT, SIGTERM}) {
    struct sigaction current {};
    if (::sigaction(sig, nullptr, &current) != 0 || current.sa_handler != SIG_DFL) continue;
    struct sigaction action {};
    action.sa_handler = remove_temp_files_and_reraise;
    sigemptyset(&action.sa_mask);
    ::sigaction(sig, &action, nullptr);
  }
}

}  // namespace detail

// Registers `path` for removal on SIGINT/SIGTERM; returns the slot (or temp_file_slots when none
// is free or the path is too long: then only the destructor removes it).
inline std::size_t register_temp_file(const char* path) {
  detail::install_temp_file_handlers();
  const std::size_t n = std::strlen(path);
  if (n >= temp_file_path_max) return temp_file_slots;
  for (std::size_t i = 0; i < temp_file_slots; ++i) {
    detail::temp_file_slot& s = detail::temp_file_table[i];
    int expected = 0;
    // Claimed first and published after the copy: the handler only reads a complete path.
    if (!s.state.compare_exchange_strong(expected, 1, std::memory_order_acquire)) continue;
    std::memcpy(s.path, path, n + 1);
    s.state.store(2, std::memory_order_release);
    return i;
  }
  return temp_file_slots;
}

// The file is renamed or removed: nothing left to clean up.
inline void unregister_temp_file(std::size_t slot) {
  if (slot >= temp_file_slots) return;
  detail::temp_file_table[slot].state.store(0, std::memory_order_release);
}

}  // namespace cpsdrive::base
