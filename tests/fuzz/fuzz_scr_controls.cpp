// Fuzz target: the SCR control message (`(accel ..)(brake ..)(gear ..)(steer ..)...`),
// host/scr/scr_codec. Properties: never crashes or reads past the input (ASan, UBSan: no
// out-of-range float-to-int conversion); every value lands in its documented range; the text after
// the first NUL never matters.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "cpsdrive/host/scr/scr_codec.hpp"
#include "fuzz_check.hpp"

namespace {
bool in(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace scr = cpsdrive::host::scr;
  const std::string_view datagram(reinterpret_cast<const char*>(data), size);
  const scr::scr_controls c = scr::parse_controls(datagram);
  FUZZ_CHECK(in(c.accel, 0.0, 1.0));
  FUZZ_CHECK(in(c.brake, 0.0, 1.0));
  FUZZ_CHECK(in(c.steer, -1.0, 1.0));
  FUZZ_CHECK(in(c.clutch, 0.0, 1.0));
  FUZZ_CHECK(c.gear >= -1 && c.gear <= 6);
  FUZZ_CHECK((c.focus_deg >= -90 && c.focus_deg <= 90) || c.focus_deg == scr::no_focus_request_deg);
  FUZZ_CHECK(c.meta == 0 || c.meta == 1);
  const std::size_t nul = datagram.find('\0');
  if (nul != std::string_view::npos) {
    const scr::scr_controls head = scr::parse_controls(datagram.substr(0, nul));
    FUZZ_CHECK(head.accel == c.accel && head.brake == c.brake && head.steer == c.steer &&
               head.clutch == c.clutch && head.gear == c.gear && head.focus_deg == c.focus_deg &&
               head.meta == c.meta && head.valid == c.valid);
  }
  return 0;
}
