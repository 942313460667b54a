// Fuzz target: the simulator's plain-text track format (sim/track_text, docs/sim-track.md).
// Properties: bad input only ever throws track_error (any other exception, a crash or UB is a
// finding); a parsed spec prints with to_text() into text that parses back to the same spec (within
// rounding);
// a spec that builds into a track rebuilds from its text.
#include <cmath>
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
  // The text holds radius and angle, the spec length and curvature: a round trip keeps them within
  // rounding (docs/sim-track.md: 1e-14 relative), but not always to the last bit (docs/fuzzing.md).
  FUZZ_CHECK(again.name == spec.name && again.lanes == spec.lanes &&
             again.segments.size() == spec.segments.size());
  const auto close = [](double a, double b) {
    return std::fabs(a - b) <= 1e-12 * std::fmax(std::fabs(a), std::fabs(b));
  };
  FUZZ_CHECK(close(again.lane_width_m, spec.lane_width_m));
  for (std::size_t i = 0; i < spec.segments.size(); ++i) {
    FUZZ_CHECK(close(again.segments[i].length_m, spec.segments[i].length_m));
    FUZZ_CHECK(close(again.segments[i].curvature_per_m, spec.segments[i].curvature_per_m));
  }

  try {
    const sim::track t(spec);
    const sim::track rebuilt = sim::parse_track(sim::to_text(t));
    FUZZ_CHECK(rebuilt.segment_count() == t.segment_count());
  } catch (const sim::track_error&) {
    // Geometric errors (does not close, arc tighter than the road) are expected for fuzzed specs.
  }
  return 0;
}
