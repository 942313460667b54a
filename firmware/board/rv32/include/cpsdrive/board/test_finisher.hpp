// cpsdrive::board the SiFive test finisher, as QEMU's virt board has it at 0x100000: a bare-metal
// test image writes 0x5555 there to pass or (code << 16) | 0x3333 to fail with a code, and the
// machine ends. Mapped on the board's bus, it lets the same test image end its run on QEMU and on
// the rv32 core (rv32_core::stop_on_finish). 0x7777 (QEMU resets the machine) is recorded as a
// reset request; other values are ignored, as QEMU does.
#pragma once

#include <cstdint>
#include <functional>

#include "cpsdrive/board/peripheral.hpp"

namespace cpsdrive::board {

class test_finisher final : public peripheral {
 public:
  static constexpr std::uint32_t qemu_virt_base = 0x100000u;
  static constexpr std::uint32_t window = 0x1000u;
  static constexpr std::uint32_t pass_value = 0x5555u;
  static constexpr std::uint32_t fail_value = 0x3333u;
  static constexpr std::uint32_t reset_value = 0x7777u;

  enum class status { running, passed, failed, reset_requested };

  const char* name() const override { return "test_finisher"; }
  std::uint32_t read(std::uint32_t offset, unsigned bytes) override;
  void write(std::uint32_t offset, std::uint32_t value, unsigned bytes) override;
  void reset() override;

  status state() const noexcept { return status_; }
  bool finished() const noexcept { return status_ != status::running; }
  // QEMU's exit status for the write: 0 on pass, the code on fail (a fail with code 0 exits 0 there
  // too; passed() tells them apart).
  int exit_code() const noexcept { return exit_code_; }
  bool passed() const noexcept { return status_ == status::passed; }
  cycles when() const noexcept { return when_; }
  std::uint64_t ignored_writes() const noexcept { return ignored_; }

  // Called once per finishing write (pass, fail, reset), after the state is recorded.
  void on_finish(std::function<void(const test_finisher&)> listener) { listener_ = std::move(listener); }

 private:
  status status_ = status::running;
  int exit_code_ = 0;
  cycles when_ = 0;
  std::uint64_t ignored_ = 0;
  std::function<void(const test_finisher&)> listener_;
};

}  // namespace cpsdrive::board
