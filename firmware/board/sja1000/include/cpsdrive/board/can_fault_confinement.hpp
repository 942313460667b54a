// cpsdrive::board CAN fault confinement: the transmit and receive error counters and the rules that
// move them (CAN 2.0B / ISO 11898-1 "fault confinement", which the SJA1000 implements). Modelled:
//   - a transmit error adds 8 to TEC, except that an error-passive transmitter that sees no acknowledge
//     (and no dominant bit in its passive error flag) keeps its count: a node alone on the bus
//     therefore stops at error passive and never goes bus-off from missing acknowledges;
//   - a successful transmission subtracts 1 from TEC (not below 0);
//   - a receive error adds 1 to REC (the +8 for a dominant bit after the receiver's own error flag is
//     not modelled: the model has no bit-level view of error flags);
//   - a successful reception subtracts 1 from REC when it is 1..127 and sets it back to 119 when it is
//     above 127 (the specification allows any value from 119 to 127);
//   - error passive at TEC >= 128 or REC >= 128, bus-off at TEC > 255.
// REC saturates at 255, the width of the SJA1000's RXERR register.
#pragma once

namespace cpsdrive::board {

class can_fault_confinement {
 public:
  void tx_error(bool ack_error) noexcept {
    if (ack_error && passive()) return;
    tec_ += 8;
  }
  void tx_success() noexcept {
    if (tec_ > 0) --tec_;
  }
  void rx_error() noexcept {
    if (rec_ < 255) ++rec_;
  }
  void rx_success() noexcept {
    if (rec_ > 127) {
      rec_ = 119;
    } else if (rec_ > 0) {
      --rec_;
    }
  }

  bool passive() const noexcept { return tec_ >= 128 || rec_ >= 128; }
  bool bus_off() const noexcept { return tec_ > 255; }
  // At least one counter at or above the warning limit (SR.ES against EWLR).
  bool warning(unsigned limit) const noexcept { return tec_ >= limit || rec_ >= limit; }

  unsigned tec() const noexcept { return tec_; }
  unsigned rec() const noexcept { return rec_; }
  // CPU writes in reset mode and the bus-off rules set the counters directly.
  void set(unsigned tec, unsigned rec) noexcept {
    tec_ = tec;
    rec_ = rec;
  }

 private:
  unsigned tec_ = 0;  // may exceed 255 for the moment it takes to go bus-off
  unsigned rec_ = 0;
};

}  // namespace cpsdrive::board
