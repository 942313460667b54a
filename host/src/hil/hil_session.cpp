// cpsdrive::host::hil the host's half of the lockstep (hil_session.hpp).
#include "cpsdrive/host/hil/hil_session.hpp"

#include <algorithm>
#include <cmath>

#include "cpsdrive/base/nearest_rank.hpp"
#include "cpsdrive/fw/can_bits.h"
#include "cpsdrive/fw/can_messages.h"
#include "cpsdrive/host/can/fw_frame.hpp"
#include "cpsdrive/host/hil/actuation.hpp"

namespace cpsdrive::host::hil {
namespace {

constexpr double bus_bitrate_bps = 500'000.0;

bool is_host_id(std::uint32_t id) {
  return (id >= fw::msg_id_sensor_ego && id <= fw::msg_id_sensor_encoder_imu) ||
         id == fw::msg_id_host_heartbeat;
}

}  // namespace

latency_summary summarise_ns(std::vector<std::int64_t> samples) {
  latency_summary s;
  s.samples = samples.size();
  if (samples.empty()) return s;
  std::sort(samples.begin(), samples.end());
  double sum = 0;
  for (std::int64_t v : samples) sum += static_cast<double>(v);
  s.p50_us = static_cast<double>(base::nearest_rank(samples, 0.50)) / 1000.0;
  s.p99_us = static_cast<double>(base::nearest_rank(samples, 0.99)) / 1000.0;
  s.max_us = static_cast<double>(samples.back()) / 1000.0;
  s.mean_us = sum / static_cast<double>(samples.size()) / 1000.0;
  return s;
}

hil_session::hil_session(ecu_link& link, session_options options, std::ostream* candump_log)
    : link_(link), options_(std::move(options)) {
  if (candump_log != nullptr) log_.emplace(*candump_log);
  // Any forward jump of the ACTUATION counter is "some lost" (the steps the ECU missed); a repeated
  // counter or a bad CRC is refused.
  fw::message_rx_init(&rx_, 14);
  start_ = link_.now();
}

void hil_session::log(const fw::can_frame& f, std::chrono::nanoseconds t) {
  fig_.bus_bits += fw::can_frame_bits_exact(f).total_bits;
  if (!log_) return;
  can::frame hf = can::from_fw_frame(f);
  log_->write(can::log_entry{t, options_.log_interface, hf});
}

bool hil_session::on_frame(const fw::can_frame& f, std::chrono::nanoseconds t, std::uint8_t awaited_counter,
                           bool awaiting, fw::actuation_raw* answer) {
  ++fig_.frames_received;
  log(f, t);
  if (is_host_id(f.id)) {
    ++fig_.foreign_host_frames;  // our own frames do not come back (no CAN_RAW_RECV_OWN_MSGS)
    return false;
  }
  const fw::rx_result r = fw::message_rx_check(&rx_, f, nullptr, 0);
  switch (r.verdict) {
    case fw::rx_verdict::unknown_id:
      ++fig_.unknown_id;
      return false;
    case fw::rx_verdict::wrong_dlc:
      ++fig_.wrong_dlc;
      return false;
    case fw::rx_verdict::bad_value:
      ++fig_.bad_value;
      return false;
    case fw::rx_verdict::e2e_rejected:
      if (r.e2e == fw::e2e_status::wrong_crc)
        ++fig_.e2e_wrong_crc;
      else if (r.e2e == fw::e2e_status::repeated)
        ++fig_.e2e_repeated;
      else
        ++fig_.e2e_wrong_sequence;
      return false;
    case fw::rx_verdict::wrong_id:
    case fw::rx_verdict::accepted:
      break;
  }
  if (r.e2e == fw::e2e_status::ok_some_lost) ++fig_.e2e_some_lost;
  if (f.id == fw::msg_id_actuation) {
    fw::actuation_raw a{};
    if (fw::decode_actuation_raw(f, &a) != fw::codec_status::ok) {
      ++fig_.bad_value;
      return false;
    }
    if (awaiting && a.alive_counter == awaited_counter) {
      *answer = a;
      return true;
    }
    ++fig_.late_answers;
    return false;
  }
  if (f.id == fw::msg_id_ecu_status) {
    fw::ecu_status s{};
    if (fw::decode_ecu_status(f, &s) == fw::codec_status::ok) {
      ++fig_.ecu_status_frames;
      fig_.ecu_state = static_cast<int>(s.ecu_state);
      fig_.ecu_override_count = s.override_count;
      fig_.ecu_deadline_misses = s.deadline_misses;
      fig_.ecu_inference_us_max = std::max<std::uint64_t>(fig_.ecu_inference_us_max, s.inference_time_us);
    }
  } else if (f.id == fw::msg_id_fault_codes) {
    fw::fault_codes_raw c{};
    if (fw::decode_fault_codes_raw(f, &c) == fw::codec_status::ok) {
      ++fig_.ecu_fault_frames;
      fig_.ecu_active_faults = c.active_faults;
      fig_.ecu_fault_count = c.fault_count;
    }
  } else if (f.id == fw::msg_id_ecu_heartbeat) {
    ++fig_.ecu_heartbeats;
  }
  (void)t;
  return false;
}

bool hil_session::wait_for_ecu(std::chrono::milliseconds timeout) {
  const std::chrono::nanoseconds until = link_.now() + timeout;
  bool heard = false;
  while (!heard && link_.now() < until) {
    const fw::can_frame hb = host_heartbeat_frame(0);
    const std::chrono::nanoseconds t = link_.now();
    send_frames(std::span<const fw::can_frame>(&hb, 1));
    log(hb, t);
    link_.listen(std::chrono::milliseconds(100), [&](const fw::can_frame& f, std::chrono::nanoseconds at) {
      fw::actuation_raw unused{};
      on_frame(f, at, 0, false, &unused);
      heard = heard || f.id == fw::msg_id_ecu_heartbeat || f.id == fw::msg_id_ecu_status;
      return heard;
    });
  }
  start_ = link_.now();
  return heard;
}

void hil_session::send_frames(std::span<const fw::can_frame> frames) {
  // Heartbeats outside a step: sent as an exchange that awaits nothing within a zero deadline.
  link_.exchange(frames, std::chrono::microseconds{0},
                 [&](const fw::can_frame& f, std::chrono::nanoseconds t) {
                   fw::actuation_raw unused{};
                   on_frame(f, t, 0, false, &unused);
                   return false;
                 });
  fig_.frames_sent += frames.size();
}

sim::vehicle_controls hil_session::step(const sim::platoon_env& env) {
  const sensor_values values = read_sensor_values(env);
  const step_frames sensors = encode_step_frames(values, step_);
  std::vector<fw::can_frame> frames;
  frames.reserve(sensor_frames_per_step + 1);
  if (options_.heartbeat_every_steps > 0 &&
      step_ % static_cast<std::uint64_t>(options_.heartbeat_every_steps) == 0) {
    // Control time, not wall time: the same bytes on every bus.
    frames.push_back(host_heartbeat_frame(
        static_cast<std::uint32_t>(step_ * static_cast<std::uint64_t>(options_.period.count()))));
  }
  frames.insert(frames.end(), sensors.begin(), sensors.end());

  std::vector<std::pair<fw::can_frame, std::chrono::nanoseconds>> received;
  const auto collect = [&](const fw::can_frame& f, std::chrono::nanoseconds t) {
    received.emplace_back(f, t);
    return false;
  };
  if (options_.realtime)
    link_.wait_until(start_ + std::chrono::nanoseconds(static_cast<std::int64_t>(
                                  static_cast<double>(step_) *
                                  static_cast<double>(std::chrono::nanoseconds(options_.period).count()) /
                                  options_.time_scale)),
                     collect);

  const auto counter = static_cast<std::uint8_t>(step_ % 15);
  fw::actuation_raw answer{};
  bool got = false;
  // Frames that came in while pacing are handled (and logged) first, in order of arrival.
  for (const auto& [f, t] : received) {
    fw::actuation_raw unused{};
    on_frame(f, t, counter, false, &unused);
  }
  received.clear();
  const exchange_result x =
      link_.exchange(frames, options_.deadline, [&](const fw::can_frame& f, std::chrono::nanoseconds t) {
        received.emplace_back(f, t);
        return f.id == fw::msg_id_actuation;  // checked below, in order; a bad one does not end the wait
      });
  // The sent frames first (they left before anything of this step came back), then the arrivals.
  for (const fw::can_frame& f : frames) log(f, x.sent_at);
  fig_.frames_sent += frames.size();
  std::chrono::nanoseconds answer_at{};
  for (const auto& [f, t] : received) {
    if (on_frame(f, t, counter, !got, &answer)) {
      got = true;
      answer_at = t;
    }
  }
  // An ACTUATION that failed its check ended the link's wait early: wait on for a good one.
  while (!got) {
    const std::chrono::nanoseconds left = x.sent_at + options_.deadline - link_.now();
    if (left <= std::chrono::nanoseconds::zero()) break;
    bool ended = false;
    link_.listen(std::chrono::duration_cast<std::chrono::microseconds>(left),
                 [&](const fw::can_frame& f, std::chrono::nanoseconds t) {
                   got = on_frame(f, t, counter, true, &answer);
                   if (got) answer_at = t;
                   ended = got;
                   return ended;
                 });
    if (!ended) break;
  }

  if (step_ == 0) fig_.first_sent = x.sent_at;
  step_record rec;
  rec.step = step_;
  sim::vehicle_controls controls{};
  ++fig_.steps;
  if (got) {
    const std::chrono::nanoseconds at = answer_at;  // the good ACTUATION's arrival on the link's clock
    ++fig_.answered;
    outage_ = 0;
    rec.answered = true;
    rec.policy_action = answer.action;
    rec.source = answer.source;
    rec.steer_milli = answer.steer;
    rec.throttle_milli = static_cast<std::int16_t>(answer.throttle);
    rec.brake_milli = static_cast<std::int16_t>(answer.brake);
    rec.latency_ns = (at - x.sent_at).count();
    fig_.latency_ns.push_back(rec.latency_ns);
    if (answer.source < fig_.by_source.size()) ++fig_.by_source[answer.source];
    if (have_previous_answer_) fig_.activation_interval_ns.push_back((at - previous_answer_).count());
    previous_answer_ = at;
    have_previous_answer_ = true;
    fig_.last_answer = at;
    controls = to_controls(answer);
  } else {
    ++fig_.deadline_misses;
    if (outage_ == 0) held_lateral_offset_ = values.lateral_offset;  // the lane to hold
    ++outage_;
    fig_.longest_outage_steps = std::max(fig_.longest_outage_steps, outage_);
    controls = fail_safe_controls(values, held_lateral_offset_);
    rec.steer_milli = static_cast<std::int16_t>(std::lround(controls.steer * 1000.0));
    rec.brake_milli = host_fail_safe_brake_milli;
  }
  records_.push_back(rec);
  ++step_;
  return controls;
}

double hil_session::availability() const {
  return fig_.steps == 0 ? 0.0 : static_cast<double>(fig_.answered) / static_cast<double>(fig_.steps);
}

std::chrono::nanoseconds hil_session::downtime() const {
  return static_cast<std::int64_t>(fig_.deadline_misses) *
         std::chrono::duration_cast<std::chrono::nanoseconds>(options_.period);
}

double hil_session::bus_load() const {
  if (fig_.steps == 0) return 0.0;
  const double seconds =
      static_cast<double>(fig_.steps) * std::chrono::duration<double>(options_.period).count();
  return static_cast<double>(fig_.bus_bits) / (seconds * bus_bitrate_bps);
}

}  // namespace cpsdrive::host::hil
