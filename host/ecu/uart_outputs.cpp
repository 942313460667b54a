// cpsdrive-ecu: the UART's pty and log (uart_outputs.hpp).
#include "uart_outputs.hpp"

#include <fcntl.h>
#include <stdlib.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>

namespace cpsdrive::ecu_app {
namespace {

std::string errno_text() {
  return std::strerror(errno);
}

// Writes all of it (a log is a regular file: short writes only on signals or a full disk).
bool write_all(int fd, const std::uint8_t* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

}  // namespace

uart_outputs::~uart_outputs() {
  if (log_fd_ >= 0) ::close(log_fd_);
  // Closing the master hangs the pty up, and the hangup discards what its reader (a monitor on the
  // pty) has not read yet: the last record of a run was lost that way. So the bytes still queued for
  // the reader get up to a second to be read first (FIONREAD on the slave: its unread input). The
  // kernel moves what the master wrote into that queue from a work queue, a moment later: the first
  // look waits 50 ms for it.
  if (pty_slave_ >= 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  for (int i = 0; pty_slave_ >= 0 && i < 200; ++i) {
    int queued = 0;
    if (::ioctl(pty_slave_, FIONREAD, &queued) != 0 || queued <= 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (pty_slave_ >= 0) ::close(pty_slave_);
  if (pty_master_ >= 0) ::close(pty_master_);
  if (!link_.empty()) {
    std::error_code ec;
    std::filesystem::remove(link_, ec);
  }
}

void uart_outputs::open_log(const std::string& path) {
  log_fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd_ < 0) throw std::runtime_error("UART log '" + path + "': " + errno_text());
}

std::string uart_outputs::open_pty(const std::string& link) {
  pty_master_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (pty_master_ < 0) throw std::runtime_error("UART pty: posix_openpt: " + errno_text());
  if (::grantpt(pty_master_) != 0 || ::unlockpt(pty_master_) != 0) {
    throw std::runtime_error("UART pty: grantpt/unlockpt: " + errno_text());
  }
  const char* name = ::ptsname(pty_master_);
  if (name == nullptr) throw std::runtime_error("UART pty: ptsname: " + errno_text());
  const std::string path = name;
  pty_slave_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (pty_slave_ < 0) throw std::runtime_error("UART pty '" + path + "': " + errno_text());
  termios t{};
  if (::tcgetattr(pty_slave_, &t) != 0)
    throw std::runtime_error("UART pty '" + path + "': tcgetattr: " + errno_text());
  ::cfmakeraw(&t);
  ::cfsetispeed(&t, B115200);
  ::cfsetospeed(&t, B115200);
  if (::tcsetattr(pty_slave_, TCSANOW, &t) != 0) {
    throw std::runtime_error("UART pty '" + path + "': tcsetattr: " + errno_text());
  }
  if (!link.empty()) {
    std::error_code ec;
    std::filesystem::remove(link, ec);
    std::filesystem::create_symlink(path, link, ec);
    if (ec) throw std::runtime_error("UART pty link '" + link + "': " + ec.message());
    link_ = link;
  }
  return path;
}

void uart_outputs::write(const std::vector<std::uint8_t>& bytes) {
  if (bytes.empty()) return;
  bytes_ += bytes.size();
  if (log_fd_ >= 0 && !write_all(log_fd_, bytes.data(), bytes.size())) {
    throw std::runtime_error("UART log: write failed: " + errno_text());
  }
  if (pty_master_ >= 0) {
    const ssize_t w = ::write(pty_master_, bytes.data(), bytes.size());
    const std::size_t taken = w < 0 ? 0 : static_cast<std::size_t>(w);
    pty_dropped_ += bytes.size() - taken;
  }
}

}  // namespace cpsdrive::ecu_app
