// cpsdrive::host::monitor SIGINT/SIGTERM as a stop request (stop_signals.hpp).
#include "cpsdrive/host/monitor/stop_signals.hpp"

#include <signal.h>

#include <atomic>

namespace cpsdrive::host::monitor {
namespace {

std::atomic<int> caught{0};  // lock-free int: safe to store from a handler
static_assert(std::atomic<int>::is_always_lock_free);
struct sigaction saved_int {
}, saved_term{};

void on_stop_signal(int sig) {
  int none = 0;
  caught.compare_exchange_strong(none, sig);
}

}  // namespace

stop_signals::stop_signals() {
  caught.store(0);
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: a blocking open() or wait returns EINTR and the loop looks
  ::sigaction(SIGINT, &action, &saved_int);
  ::sigaction(SIGTERM, &action, &saved_term);
}

stop_signals::~stop_signals() {
  ::sigaction(SIGINT, &saved_int, nullptr);
  ::sigaction(SIGTERM, &saved_term, nullptr);
}

bool stop_signals::requested() const {
  return caught.load() != 0;
}

int stop_signals::signal_number() const {
  return caught.load();
}

}  // namespace cpsdrive::host::monitor
