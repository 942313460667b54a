// The HIL gateway without a kernel bus: the step's frames against the DBC codec, the ECU's command
// against the simulator's actions, the fail-safe law, the session's counting with a scripted link, and
// whole runs of the real firmware on the in-process bus (repeatable, every step answered, the reset
// switch). The SocketCAN runs are in hil_in_uml.sh and hil_faults_in_uml.sh (label hil, inside UML).
#include <catch2/catch.hpp>
#include <cmath>
#include <deque>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "cpsdrive/fw/can_messages.h"
#include "cpsdrive/host/ecu/ecu_node.hpp"
#include "cpsdrive/host/hil/actuation.hpp"
#include "cpsdrive/host/hil/hil_session.hpp"
#include "cpsdrive/host/hil/inproc_link.hpp"
#include "cpsdrive/host/hil/step_frames.hpp"
#include "cpsdrive/sim/evaluation.hpp"

namespace hil = cpsdrive::host::hil;
namespace fw = cpsdrive::fw;
namespace sim = cpsdrive::sim;
using std::chrono::nanoseconds;

namespace {

const std::string weights_dir = CPSDRIVE_SOURCE_DIR "/host/weights/";

std::vector<std::uint8_t> default_weights() {
  return cpsdrive::host::ecu::read_checked_weights(weights_dir + "default16.img");
}

fw::can_frame actuation_frame(std::uint8_t counter, int action, std::int16_t steer, std::uint16_t throttle,
                              std::uint16_t brake, std::uint8_t source = 0) {
  fw::actuation_raw a{};
  a.alive_counter = counter;
  a.action = static_cast<std::uint8_t>(action);
  a.steer = steer;
  a.throttle = throttle;
  a.brake = brake;
  a.gear_request = 7;
  a.source = source;
  fw::can_frame f{};
  REQUIRE(fw::encode_actuation_raw(a, &f) == fw::codec_status::ok);
  return f;
}

// An ECU that answers from a script: per exchange, the frames it "sends back". Frames the host has not
// taken when a wait ends stay queued for the next wait, as in a socket.
struct scripted_link final : hil::ecu_link {
  std::deque<std::vector<fw::can_frame>> answers;
  std::deque<fw::can_frame> queued;
  std::vector<std::vector<fw::can_frame>> sent;
  nanoseconds clock{0};
  std::string name() const override { return "scripted"; }
  nanoseconds now() override { return clock; }
  // Hands queued frames, 300 us apart, to sink until it accepts one or `until` passes.
  bool deliver(nanoseconds until, const hil::frame_sink& sink, nanoseconds* at) {
    while (!queued.empty() && clock + std::chrono::microseconds(300) <= until) {
      clock += std::chrono::microseconds(300);
      const fw::can_frame f = queued.front();
      queued.pop_front();
      if (sink(f, clock)) {
        if (at != nullptr) *at = clock;
        return true;
      }
    }
    clock = std::max(clock, until);
    return false;
  }
  hil::exchange_result exchange(std::span<const fw::can_frame> frames, std::chrono::microseconds deadline,
                                const hil::frame_sink& sink) override {
    hil::exchange_result r;
    r.sent_at = clock;
    sent.emplace_back(frames.begin(), frames.end());
    if (!answers.empty() && deadline.count() > 0) {
      for (const fw::can_frame& f : answers.front()) queued.push_back(f);
      answers.pop_front();
    }
    r.answered = deliver(r.sent_at + deadline, sink, &r.answered_at);
    return r;
  }
  void listen(std::chrono::microseconds d, const hil::frame_sink& sink) override {
    deliver(clock + d, sink, nullptr);
  }
  void wait_until(nanoseconds t, const hil::frame_sink& sink) override { deliver(t, sink, nullptr); }
};

sim::platoon_env started_env(std::uint64_t seed) {
  sim::platoon_env env;
  env.reset(seed);
  return env;
}

}  // namespace

TEST_CASE("hil step frames carry the sensor values within one resolution step", "[hil]") {
  sim::platoon_env env = started_env(7);
  for (int k = 0; k < 50; ++k) env.step(5);
  const hil::sensor_values v = hil::read_sensor_values(env);
  const hil::step_frames frames = hil::encode_step_frames(v, 52);
  fw::sensor_ego ego{};
  fw::sensor_gap gap{};
  fw::sensor_beams_a a{};
  fw::sensor_beams_b b{};
  fw::sensor_encoder_imu enc{};
  REQUIRE(fw::decode_sensor_ego(frames[0], &ego) == fw::codec_status::ok);
  REQUIRE(fw::decode_sensor_gap(frames[1], &gap) == fw::codec_status::ok);
  REQUIRE(fw::decode_sensor_beams_a(frames[2], &a) == fw::codec_status::ok);
  REQUIRE(fw::decode_sensor_beams_b(frames[3], &b) == fw::codec_status::ok);
  REQUIRE(fw::decode_sensor_encoder_imu(frames[4], &enc) == fw::codec_status::ok);
  CHECK(ego.alive_counter == 52 % 15);
  CHECK(enc.alive_counter == 52 % 15);
  CHECK(std::abs(ego.speed_mps - v.speed_mps) <= 0.005 + 1e-6);
  CHECK(v.speed_mps > 20.0);  // it is driving
  CHECK(static_cast<int>(ego.gear) == v.gear);
  CHECK(std::abs(ego.lateral_offset - v.lateral_offset) <= 0.0005 + 1e-6);
  CHECK(std::abs(ego.heading_error_rad - v.heading_error_rad) <= 0.001 + 1e-6);
  REQUIRE(v.vehicle_ahead);  // the master car
  CHECK_FALSE(gap.no_vehicle);
  CHECK(std::abs(gap.gap_m - v.gap_m) <= 0.025 + 1e-4);
  CHECK(std::abs(gap.rel_speed_mps - v.rel_speed_mps) <= 0.005 + 1e-6);
  const float beams[9] = {a.beam_0_m, a.beam_1_m, a.beam_2_m, a.beam_3_m, b.beam_4_m,
                          b.beam_5_m, b.beam_6_m, b.beam_7_m, b.beam_8_m};
  for (int i = 0; i < 9; ++i)
    CHECK(std::abs(beams[i] - v.beams_m[static_cast<std::size_t>(i)]) <= 0.1 + 1e-4);
  CHECK(enc.encoder_count == v.encoder_count);
  CHECK(v.encoder_count != 0);  // the wheel has turned in 50 steps
}

TEST_CASE("hil step frames clamp values outside the DBC ranges", "[hil]") {
  hil::sensor_values v;
  v.speed_mps = 150.0;
  v.lateral_offset = 3.5;  // off the road
  v.heading_error_rad = -7.0;
  v.beams_m.fill(250.0);
  v.vehicle_ahead = true;
  v.gap_m = 300.0;
  v.rel_speed_mps = -80.0;
  v.yaw_rate_radps = std::nan("");
  const hil::step_frames frames = hil::encode_step_frames(v, 0);
  fw::sensor_ego ego{};
  fw::sensor_gap gap{};
  fw::sensor_beams_a a{};
  fw::sensor_encoder_imu enc{};
  REQUIRE(fw::decode_sensor_ego(frames[0], &ego) == fw::codec_status::ok);
  REQUIRE(fw::decode_sensor_gap(frames[1], &gap) == fw::codec_status::ok);
  REQUIRE(fw::decode_sensor_beams_a(frames[2], &a) == fw::codec_status::ok);
  REQUIRE(fw::decode_sensor_encoder_imu(frames[4], &enc) == fw::codec_status::ok);
  CHECK(ego.speed_mps == Approx(100.0));
  CHECK(ego.lateral_offset == Approx(2.0));
  CHECK(ego.heading_error_rad == Approx(-3.142));
  CHECK(a.beam_0_m == Approx(200.0));
  CHECK(gap.gap_m == Approx(200.0));
  CHECK(gap.rel_speed_mps == Approx(-50.0));
  CHECK(enc.yaw_rate_radps == Approx(-4.0));  // NaN reads as the low end

  v.vehicle_ahead = false;
  const hil::step_frames none = hil::encode_step_frames(v, 1);
  REQUIRE(fw::decode_sensor_gap(none[1], &gap) == fw::codec_status::ok);
  CHECK(gap.no_vehicle);
  CHECK(gap.rel_speed_mps == 0.0F);
}

TEST_CASE("hil the ECU command of each action is the simulator's controls exactly", "[hil]") {
  const fw::ecu_action_levels levels{};
  for (int action = 0; action < sim::env_action_count; ++action) {
    const int s = action / 3, l = action % 3;
    const std::int16_t steer = s == 0   ? levels.steer_milli
                               : s == 2 ? static_cast<std::int16_t>(-levels.steer_milli)
                                        : 0;
    const auto throttle = static_cast<std::uint16_t>(l == 1   ? levels.hold_milli
                                                     : l == 2 ? levels.accel_milli
                                                              : 0);
    const auto brake = static_cast<std::uint16_t>(l == 0 ? levels.brake_milli : 0);
    fw::actuation_raw a{};
    REQUIRE(fw::decode_actuation_raw(actuation_frame(0, action, steer, throttle, brake), &a) ==
            fw::codec_status::ok);
    const sim::vehicle_controls got = hil::to_controls(a);
    const sim::vehicle_controls want = sim::action_to_controls(action);
    CHECK(got.steer == want.steer);  // bit for bit: the same trajectory as the float policy's action
    CHECK(got.throttle == want.throttle);
    CHECK(got.brake == want.brake);
  }
}

TEST_CASE("hil the host fail-safe brakes and holds the lane as the firmware's does", "[hil]") {
  hil::sensor_values v;
  v.lateral_offset = -0.5;  // the right lane of two: held there, not steered to the road centre
  sim::vehicle_controls c = hil::fail_safe_controls(v, -0.5);
  CHECK(c.steer == 0.0);
  CHECK(c.brake == Approx(0.3));
  CHECK(c.throttle == 0.0);
  v.lateral_offset = -0.3;  // drifted 0.2 to the left of the held offset: steer right
  c = hil::fail_safe_controls(v, -0.5);
  CHECK(c.steer == Approx(-0.06));
  v.lateral_offset = -0.5;
  v.heading_error_rad = -0.04;  // nose right: raw -20, 0.002 rad each -> -40 mrad: steer left
  CHECK(hil::fail_safe_controls(v, -0.5).steer == Approx(0.04));
  v.lateral_offset = 1.5;
  v.heading_error_rad = 0.5;
  CHECK(hil::fail_safe_controls(v, -0.5).steer == Approx(-0.2));  // at most 0.2 of full lock
}

TEST_CASE("hil a silent ECU is a deadline miss per step and the fail-safe", "[hil]") {
  scripted_link link;
  hil::hil_session session(link, {});
  sim::platoon_env env = started_env(3);
  for (int k = 0; k < 10; ++k) {
    const sim::vehicle_controls c = session.step(env);
    CHECK(c.brake == Approx(0.3));
    CHECK(c.throttle == 0.0);
    env.step_controls(c);
  }
  CHECK(session.figures().steps == 10);
  CHECK(session.figures().deadline_misses == 10);
  CHECK(session.figures().longest_outage_steps == 10);
  CHECK(session.availability() == 0.0);
  CHECK(session.downtime() == std::chrono::milliseconds(200));
  // Every step sent its five SENSOR frames; steps 0 and 5 also the heartbeat, first.
  REQUIRE(link.sent.size() == 10);
  CHECK(link.sent[0].size() == 6);
  CHECK(link.sent[0][0].id == fw::msg_id_host_heartbeat);
  CHECK(link.sent[1].size() == 5);
  CHECK(link.sent[1].back().id == fw::msg_id_sensor_encoder_imu);
  CHECK(link.sent[5].size() == 6);
}

TEST_CASE("hil the session refuses bad answers and counts them by kind", "[hil]") {
  scripted_link link;
  fw::can_frame bad_crc = actuation_frame(0, 4, 0, 150, 0);
  bad_crc.data[0] ^= 0x5A;
  fw::can_frame too_short = actuation_frame(0, 4, 0, 150, 0);
  too_short.dlc = 5;
  const fw::can_frame good0 = actuation_frame(0, 4, 0, 150, 0);
  const fw::can_frame late0 = good0;  // step 0's answer again, during step 1: repeated counter
  const fw::can_frame wrong_counter = actuation_frame(7, 4, 0, 150, 0);  // no step waits for it
  const fw::can_frame good1 = actuation_frame(1, 1, 120, 150, 0, 1);
  link.answers.push_back({bad_crc, too_short, good0});
  link.answers.push_back({late0, wrong_counter, good1});
  hil::hil_session session(link, {});
  sim::platoon_env env = started_env(3);
  const sim::vehicle_controls c0 = session.step(env);
  CHECK(c0.throttle == Approx(0.15));
  env.step_controls(c0);
  const sim::vehicle_controls c1 = session.step(env);
  CHECK(c1.steer == Approx(0.12));
  const hil::session_figures& f = session.figures();
  CHECK(f.answered == 2);
  CHECK(f.deadline_misses == 0);
  CHECK(f.e2e_wrong_crc == 1);
  CHECK(f.wrong_dlc == 1);
  CHECK(f.e2e_repeated == 1);
  // Counter 7 after 0 is a forward jump the host's receiver accepts as "some lost" (the ECU may have
  // missed steps), but no step waits for it: a late answer. Counter 1 after 7 is again a forward jump.
  CHECK(f.late_answers == 1);
  CHECK(f.e2e_some_lost == 2);
  CHECK(f.by_source[1] == 1);  // step 1 was a safety override
  REQUIRE(session.records().size() == 2);
  CHECK(session.records()[1].policy_action == 1);
  CHECK(session.records()[0].latency_ns == 900'000);  // the third reply, 3 x 300 us after sending
}

TEST_CASE("hil weight images the accelerator would refuse are refused by name", "[hil]") {
  const std::string corrupt = "hil-corrupt.img";
  {
    std::vector<std::uint8_t> bytes = default_weights();
    bytes[100] ^= 0x01;
    std::ofstream(corrupt, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  }
  CHECK_THROWS_WITH(cpsdrive::host::ecu::read_checked_weights(corrupt),
                    Catch::Contains("refused") && Catch::Contains("hil-corrupt.img"));
  CHECK_THROWS_WITH(cpsdrive::host::ecu::read_checked_weights(weights_dir + "paper12.img"),
                    Catch::Contains("not the network the board's accelerator is built for"));
  CHECK_THROWS_WITH(cpsdrive::host::ecu::read_checked_weights("no-such-weights.img"),
                    Catch::Contains("cannot be opened"));
}

namespace {

struct inproc_run {
  std::vector<hil::step_record> records;
  hil::session_figures figures;
  sim::evaluated_episode episode;
  std::uint64_t boots = 0;
  std::size_t uart_bytes = 0;
};

inproc_run run_inproc(std::uint64_t seed, int steps, int reset_before_step = -1) {
  hil::inproc_link link(default_weights());
  hil::session_options o;
  o.realtime = true;  // board time: the car's 50 Hz at no cost
  hil::hil_session session(link, o);
  REQUIRE(session.wait_for_ecu(std::chrono::milliseconds(2000)));
  sim::env_config cfg;
  cfg.world.max_episode_steps = steps;
  sim::platoon_env env(cfg);
  sim::reference_driver reference;
  int k = 0;
  const sim::controls_policy policy = [&](const sim::platoon_env& e) {
    if (k++ == reset_before_step) link.ecu().press_reset_switch();
    return session.step(e);
  };
  inproc_run r;
  r.episode = sim::evaluate_episode(env, policy, reference, seed);
  r.records = session.records();
  r.figures = session.figures();
  r.boots = link.ecu().app().stats.boots;
  r.uart_bytes = link.uart().size();
  return r;
}

}  // namespace

TEST_CASE("hil the firmware drives on the in-process bus the same way every run", "[hil]") {
  const inproc_run a = run_inproc(11, 600);
  const inproc_run b = run_inproc(11, 600);
  REQUIRE(a.records.size() == 600);
  CHECK(a.figures.deadline_misses == 0);
  CHECK(a.figures.answered == 600);
  CHECK_FALSE(a.episode.summary.collided);
  CHECK(a.episode.summary.distance_m > 400.0);  // 12 s at about 35 m/s
  CHECK(a.figures.e2e_wrong_crc + a.figures.e2e_repeated + a.figures.e2e_wrong_sequence == 0);
  CHECK(a.figures.ecu_status_frames >= 100);  // 10 Hz for 12 s of board time
  CHECK(a.uart_bytes > 0);                    // telemetry: the wheel turned
  bool all_same = a.records.size() == b.records.size();
  for (std::size_t i = 0; all_same && i < a.records.size(); ++i) {
    all_same = a.records[i].policy_action == b.records[i].policy_action &&
               a.records[i].source == b.records[i].source &&
               a.records[i].steer_milli == b.records[i].steer_milli &&
               a.records[i].latency_ns == b.records[i].latency_ns;
  }
  CHECK(all_same);
  CHECK(a.episode.summary.total_reward == b.episode.summary.total_reward);
  // The policy does use more than one action.
  std::set<int> actions;
  for (const auto& r : a.records) actions.insert(r.policy_action);
  CHECK(actions.size() >= 3);
}

TEST_CASE("hil the ECU restarted by its reset switch resumes driving", "[hil]") {
  const inproc_run r = run_inproc(12, 400, 150);
  CHECK(r.boots == 2);
  CHECK_FALSE(r.episode.summary.collided);
  // It answers again: every one of the last 200 steps.
  std::size_t answered_tail = 0;
  for (std::size_t i = 200; i < r.records.size(); ++i) answered_tail += r.records[i].answered ? 1 : 0;
  CHECK(answered_tail == r.records.size() - 200);
  CHECK(r.figures.deadline_misses <= 5);  // the restart itself may cost a step or two
}
