// cpsdrive::host::monitor the input of the monitor (byte_source.hpp).
#include "cpsdrive/host/monitor/byte_source.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <utility>

namespace cpsdrive::host::monitor {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& reason) {
  throw std::runtime_error("input '" + path + "': " + reason);
}

std::string errno_text(int err) {
  return std::strerror(err);
}

}  // namespace

byte_source::byte_source(std::string path, bool follow) : path_(std::move(path)), follow_(follow) {
  struct stat st {};
  if (::stat(path_.c_str(), &st) != 0) fail(path_, "cannot open: " + errno_text(errno));
  if (S_ISDIR(st.st_mode)) fail(path_, "is a directory");
  // A FIFO is opened blocking: open() waits for a writer, as `cat fifo` does (a signal ends the wait).
  // Anything else non-blocking: a serial port without carrier must not hang the open.
  const int flags = O_RDONLY | O_NOCTTY | O_CLOEXEC | (S_ISFIFO(st.st_mode) ? 0 : O_NONBLOCK);
  fd_ = ::open(path_.c_str(), flags);
  if (fd_ < 0) fail(path_, "cannot open: " + errno_text(errno));
  if (S_ISREG(st.st_mode)) {
    kind_ = source_kind::regular_file;
    return;
  }
  if (::isatty(fd_) == 1) {
    kind_ = source_kind::terminal;
    if (::tcgetattr(fd_, &saved_) != 0) {
      const int err = errno;
      ::close(fd_);
      fd_ = -1;
      fail(path_, "cannot read the terminal settings: " + errno_text(err));
    }
    termios raw = saved_;
    ::cfmakeraw(&raw);
    raw.c_cflag |= CLOCAL | CREAD;
    raw.c_cc[VMIN] = 1;
    raw.c_cc[VTIME] = 0;
    ::cfsetispeed(&raw, B115200);
    ::cfsetospeed(&raw, B115200);
    if (::tcsetattr(fd_, TCSANOW, &raw) != 0) {
      const int err = errno;
      ::close(fd_);
      fd_ = -1;
      fail(path_, "cannot put the terminal in raw mode: " + errno_text(err));
    }
    restore_termios_ = true;
    return;
  }
  kind_ = source_kind::stream;
}

byte_source::~byte_source() {
  if (fd_ < 0) return;
  if (restore_termios_) (void)::tcsetattr(fd_, TCSANOW, &saved_);  // fails harmlessly on a closed pty
  ::close(fd_);
}

std::string byte_source::describe() const {
  switch (kind_) {
    case source_kind::regular_file:
      return follow_ ? "file (followed)" : "file";
    case source_kind::terminal:
      return "terminal";
    case source_kind::stream:
      break;
  }
  return "stream";
}

read_result byte_source::read(std::span<std::uint8_t> buffer, std::chrono::milliseconds wait) {
  if (kind_ == source_kind::regular_file) {
    const ssize_t n = ::read(fd_, buffer.data(), buffer.size());
    if (n < 0) {
      if (errno == EINTR) return {read_status::idle, 0};
      fail(path_, "read error: " + errno_text(errno));
    }
    if (n > 0) {
      offset_ += static_cast<std::uint64_t>(n);
      return {read_status::data, static_cast<std::size_t>(n)};
    }
    if (!follow_) return {read_status::end, 0};
    // Followed: a file that shrank was truncated (or rewritten): read it again from the start.
    struct stat st {};
    if (::fstat(fd_, &st) == 0 && static_cast<std::uint64_t>(st.st_size) < offset_) {
      if (::lseek(fd_, 0, SEEK_SET) < 0) fail(path_, "cannot seek: " + errno_text(errno));
      offset_ = 0;
      return {read_status::idle, 0};
    }
    std::this_thread::sleep_for(wait);
    return {read_status::idle, 0};
  }
  pollfd p{fd_, POLLIN, 0};
  const int ready = ::poll(&p, 1, static_cast<int>(wait.count()));
  if (ready < 0) {
    if (errno == EINTR) return {read_status::idle, 0};
    fail(path_, "poll failed: " + errno_text(errno));
  }
  if (ready == 0) return {read_status::idle, 0};
  const ssize_t n = ::read(fd_, buffer.data(), buffer.size());
  if (n > 0) return {read_status::data, static_cast<std::size_t>(n)};
  if (n == 0) return {read_status::end, 0};  // writers gone, or a hung-up terminal
  if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return {read_status::idle, 0};
  if (errno == EIO && kind_ == source_kind::terminal)
    return {read_status::end, 0};  // the pty's master closed
  fail(path_, "read error: " + errno_text(errno));
}

}  // namespace cpsdrive::host::monitor
