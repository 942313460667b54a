// Fuzz target: one candump -L log line (host/can/candump_log), and the same bytes as cansend's frame
// syntax. Properties: never throws or crashes (the parser returns errors); a parsed frame is valid;
// a parsed line formats back into a line that parses to the same entry, and formats identically.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

#include "cpsdrive/host/can/candump_log.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace can = cpsdrive::host::can;
  const std::string_view line(reinterpret_cast<const char*>(data), size);

  const auto parsed = can::parse_log_line(line);
  if (const auto* e = std::get_if<can::log_entry>(&parsed)) {
    FUZZ_CHECK(e->f.error || !can::frame_problem(e->f).has_value());
    const std::string text = can::format_log_line(*e);
    const auto again = can::parse_log_line(text);
    const auto* e2 = std::get_if<can::log_entry>(&again);
    FUZZ_CHECK(e2 != nullptr);
    FUZZ_CHECK(e2->f == e->f && e2->interface == e->interface && e2->time == e->time);
    FUZZ_CHECK(can::format_log_line(*e2) == text);
  }

  const auto frame = can::parse_frame(line);
  if (const auto* f = std::get_if<can::frame>(&frame)) {
    FUZZ_CHECK(f->error || !can::frame_problem(*f).has_value());
    const auto again = can::parse_frame(can::format_frame(*f));
    const auto* f2 = std::get_if<can::frame>(&again);
    FUZZ_CHECK(f2 != nullptr && *f2 == *f);
  }
  return 0;
}
