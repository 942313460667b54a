// cpsdrive::sim indeterminate driving conditions (sim/include/cpsdrive/sim/conditions.hpp).
#include "cpsdrive/sim/conditions.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "cpsdrive/base/require.hpp"
#include "cpsdrive/base/splitmix64.hpp"

namespace cpsdrive::sim {

namespace {

constexpr base::arg_check require{"cpsdrive::sim conditions_config"};

bool probability(double p) {
  return std::isfinite(p) && p >= 0.0 && p <= 1.0;
}

bool non_negative(double v) {
  return std::isfinite(v) && v >= 0.0;
}

// A damp road in fog: condensation, not standing water.
constexpr road_surface damp_road{0.85, "damp"};

}  // namespace

std::string_view weather_name(weather w) noexcept {
  switch (w) {
    case weather::clear:
      return "clear";
    case weather::rain:
      return "rain";
    case weather::fog:
      return "fog";
  }
  return "clear";
}

std::optional<weather> parse_weather(std::string_view name) noexcept {
  for (int i = 0; i < weather_count; ++i) {
    const auto w = static_cast<weather>(i);
    if (name == weather_name(w)) return w;
  }
  return std::nullopt;
}

weather_effects effects_of(weather w) noexcept {
  weather_effects e{};
  switch (w) {
    case weather::clear:
      e.surface = dry_road;
      e.beam_noise = sensor_noise{0.05, 0.0, 1.0};
      e.speed_factor = 1.0;
      break;
    case weather::rain:
      e.surface = wet_road;
      e.beam_noise = sensor_noise{0.3, 0.02, 0.9};
      e.speed_factor = 0.92;
      break;
    case weather::fog:
      e.surface = damp_road;
      e.beam_noise = sensor_noise{0.2, 0.01, 0.35};
      e.speed_factor = 0.85;
      break;
  }
  return e;
}

void validate(const conditions_config& c) {
  require(static_cast<int>(c.fixed_weather) < weather_count, "fixed_weather is not a weather");
  require(non_negative(c.extra_range_sigma_m), "extra_range_sigma_m must be >= 0");
  require(probability(c.extra_dropout_probability), "extra_dropout_probability must be in [0, 1]");
  require(non_negative(c.speed_sensor_sigma_mps), "speed_sensor_sigma_mps must be >= 0");
  require(non_negative(c.random_max_range_sigma_m), "random_max_range_sigma_m must be >= 0");
  require(probability(c.random_max_dropout_probability), "random_max_dropout_probability must be in [0, 1]");
  require(c.actuation_delay_steps >= 0 && c.actuation_delay_steps <= max_actuation_delay_steps,
          "actuation_delay_steps must be in [0, 50]");
  require(c.random_max_actuation_delay_steps >= 0 &&
              c.random_max_actuation_delay_steps <= max_actuation_delay_steps,
          "random_max_actuation_delay_steps must be in [0, 50]");
  require(non_negative(c.sudden_lane_change_per_min), "sudden_lane_change_per_min must be >= 0");
  require(non_negative(c.random_max_sudden_lane_change_per_min),
          "random_max_sudden_lane_change_per_min must be >= 0");
}

episode_conditions resolve_conditions(const conditions_config& c, std::uint64_t seed) {
  validate(c);
  base::splitmix64 rng = base::splitmix64_stream(seed, conditions_stream_id);
  const auto weather_draw = static_cast<int>(rng.next() % static_cast<std::uint64_t>(weather_count));
  const double sigma_draw = rng.next_uniform(0.0, c.random_max_range_sigma_m);
  const double dropout_draw = rng.next_uniform(0.0, c.random_max_dropout_probability);
  const auto delay_draw =
      static_cast<int>(rng.next() % static_cast<std::uint64_t>(c.random_max_actuation_delay_steps + 1));
  const double cut_in_draw = rng.next_uniform(0.0, c.random_max_sudden_lane_change_per_min);

  episode_conditions out{};
  out.sky = c.random_weather ? static_cast<weather>(weather_draw) : c.fixed_weather;
  out.effects = effects_of(out.sky);
  const double extra_sigma = c.random_sensor_noise ? sigma_draw : c.extra_range_sigma_m;
  const double extra_dropout = c.random_sensor_noise ? dropout_draw : c.extra_dropout_probability;
  sensor_noise& n = out.effects.beam_noise;
  n.range_sigma_m = std::hypot(n.range_sigma_m, extra_sigma);
  n.dropout_probability = 1.0 - (1.0 - n.dropout_probability) * (1.0 - extra_dropout);
  out.speed_sensor_sigma_mps = c.speed_sensor_sigma_mps;
  out.actuation_delay_steps = c.random_actuation_delay ? delay_draw : c.actuation_delay_steps;
  out.sudden_lane_change_per_min = c.random_sudden_lane_changes ? cut_in_draw : c.sudden_lane_change_per_min;
  return out;
}

std::string describe(const episode_conditions& c) {
  char buf[160];
  std::snprintf(buf, sizeof buf,
                "%s, delay %d steps, noise %.2f m, dropout %.1f%%, range %.0f%%, cut-ins %.2f/min",
                std::string(weather_name(c.sky)).c_str(), c.actuation_delay_steps,
                c.effects.beam_noise.range_sigma_m, 100.0 * c.effects.beam_noise.dropout_probability,
                100.0 * c.effects.beam_noise.range_scale, c.sudden_lane_change_per_min);
  return buf;
}

}  // namespace cpsdrive::sim
