// Fuzz target: the SCR identification message (`SCR(init a1 ... a19)`), host/scr/scr_codec.
// Properties: never crashes or reads past the input (ASan); the result follows the documented rules
// (accepted exactly when the text before the first NUL starts with "SCR"; defaults unless custom).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "cpsdrive/host/scr/scr_codec.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace scr = cpsdrive::host::scr;
  const std::string_view datagram(reinterpret_cast<const char*>(data), size);
  const scr::scr_init init = scr::parse_init(datagram);
  const std::string_view text = datagram.substr(0, datagram.find('\0'));
  FUZZ_CHECK(init.accepted == (text.substr(0, 3) == "SCR"));
  if (!init.custom_angles) FUZZ_CHECK(init.angles_deg == scr::scr_init::default_angles());
  if (!init.accepted) FUZZ_CHECK(!init.custom_angles);
  return 0;
}
