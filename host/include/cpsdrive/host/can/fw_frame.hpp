// cpsdrive::host::can conversion between the host's frames (can_frame.hpp) and the message set's
// 8-byte classic frames (firmware/include/cpsdrive/fw/can_frame.h). Only classic data frames with
// an 11-bit id exist in the message set; anything else converts to std::nullopt with the reason.
#pragma once

#include <optional>
#include <string>
#include <variant>

#include "cpsdrive/fw/can_frame.h"
#include "cpsdrive/host/can/can_frame.hpp"

namespace cpsdrive::host::can {

// The message set's frame, or why f cannot be one ("extended id", "CAN FD", "remote", "error").
std::variant<fw::can_frame, std::string> to_fw_frame(const frame& f);
frame from_fw_frame(const fw::can_frame& f);

}  // namespace cpsdrive::host::can
