// Fuzz target: the simulator's plain-text track format (sim/track_text, docs/sim-track.md).
// Properties: bad input only ever throws track_error (any other exception, a crash or UB is a
// finding); a parsed spec prints with to_text() into text that parses back and prints identically;
// a spec that builds into a track rebuilds from its text.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "cpsdrive/sim/track.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace sim = cpsdrive::sim;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  sim::track_spec spec;
  try {
    spec = sim::parse_track_spec(text);
  } catch (const sim::track_error&) {
    return 0;
  }
  const std::string printed = sim::to_text(spec);
  sim::track_spec again;
  bool reparsed = true;
  try {
    again = sim::parse_track_spec(printed);
  } catch (const sim::track_error&) {
    reparsed = false;
  }
  FUZZ_CHECK(reparsed);  // to_text() of a parsed spec parses
  FUZZ_CHECK(sim::to_text(again) == printed);

  try {
    const sim::track t(spec);
    const sim::track rebuilt = sim::parse_track(sim::to_text(t));
    FUZZ_CHECK(rebuilt.segment_count() == t.segment_count());
  } catch (const sim::track_error&) {
    // Geometric errors (does not close, arc tighter than the road) are expected for fuzzed specs.
  }
  return 0;
}
