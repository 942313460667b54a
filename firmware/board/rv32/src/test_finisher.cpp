// cpsdrive::board the SiFive test finisher (test_finisher.hpp), with QEMU's virt semantics: the
// low 16 bits of a write are the command, the high 16 bits a fail code.
#include "cpsdrive/board/test_finisher.hpp"

namespace cpsdrive::board {

std::uint32_t test_finisher::read(std::uint32_t, unsigned) {
  return 0;
}

void test_finisher::write(std::uint32_t offset, std::uint32_t value, unsigned) {
  const std::uint32_t command = value & 0xFFFFu;
  if (offset != 0 || finished() ||
      (command != pass_value && command != fail_value && command != reset_value)) {
    ++ignored_;
    return;
  }
  when_ = now_;
  if (command == pass_value) {
    status_ = status::passed;
    exit_code_ = 0;
  } else if (command == fail_value) {
    status_ = status::failed;
    exit_code_ = static_cast<int>(value >> 16);
  } else {
    status_ = status::reset_requested;
    exit_code_ = 0;
  }
  if (listener_) listener_(*this);
}

void test_finisher::reset() {
  status_ = status::running;
  exit_code_ = 0;
  when_ = 0;
  ignored_ = 0;
}

}  // namespace cpsdrive::board
