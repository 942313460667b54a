// Writes frames encoded by the cpsdrive codec, one per line, for tests/firmware/can/check_with_canmatrix.py:
//   ID#HEXDATA name=value name=value ...
// (candump-style id and data; the values are the physical values the frame was encoded from, or the
// raw value for crc, or NONE for a sentinel). `--perturb` shifts one printed value by two resolution
// steps, so the checker's failure path is tested as well.
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "cpsdrive/fw/can_messages.h"

using namespace cpsdrive::fw;

namespace {

bool perturb = false;
int failures = 0;

void emit(codec_status st, const can_frame& f, std::vector<std::pair<std::string, std::string>> values) {
  if (st != codec_status::ok) {
    std::fprintf(stderr, "encode of 0x%03X failed: %s\n", static_cast<unsigned>(f.id), codec_status_name(st));
    ++failures;
    return;
  }
  std::printf("%03X#", static_cast<unsigned>(f.id));
  for (int i = 0; i < f.dlc; ++i) std::printf("%02X", f.data[i]);
  const message_desc* m = find_message(f.id);
  if (m != nullptr && m->e2e) values.insert(values.begin(), {"crc", std::to_string(f.data[0])});
  for (const auto& [name, value] : values) std::printf(" %s=%s", name.c_str(), value.c_str());
  std::printf("\n");
}

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.9g", v);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--perturb") == 0) perturb = true;
  }
  can_frame f{};

  actuation a{3,
              actuation_action::right_accelerate,
              -0.25f,
              0.8f,
              0.0f,
              gear_request_auto,
              actuation_source::safety_override};
  emit(encode_actuation(a, &f), f,
       {{"alive_counter", "3"},
        {"action", "8"},
        {"steer", num(perturb ? a.steer + 0.002 : a.steer)},
        {"throttle", num(a.throttle)},
        {"brake", num(a.brake)},
        {"gear_request", "7"},
        {"source", "1"}});
  actuation a2{14,
               actuation_action::left_brake,
               1.0f,
               0.0f,
               1.0f,
               actuation_gear_request::neutral,
               actuation_source::fail_safe};
  emit(encode_actuation(a2, &f), f,
       {{"alive_counter", "14"},
        {"action", "0"},
        {"steer", num(a2.steer)},
        {"throttle", num(a2.throttle)},
        {"brake", num(a2.brake)},
        {"gear_request", "0"},
        {"source", "2"}});

  fault_codes fc{fault_bit(fault_code::deadline_miss) | fault_bit(fault_code::host_heartbeat_lost),
                 fault_code::host_heartbeat_lost, 513};
  emit(encode_fault_codes(fc, &f), f,
       {{"active_faults", std::to_string(fc.active_faults)}, {"last_fault", "8"}, {"fault_count", "513"}});

  sensor_ego e{9, sensor_ego_gear::gear_4, 27.78f, 0.123f, -0.456f, -1.234f};
  emit(encode_sensor_ego(e, &f), f,
       {{"alive_counter", "9"},
        {"gear", "4"},
        {"speed", num(e.speed_mps)},
        {"brake", num(e.brake)},
        {"lateral_offset", num(e.lateral_offset)},
        {"heading_error", num(e.heading_error_rad)}});
  sensor_ego e2{0, sensor_ego_gear::neutral, 100.0f, 1.0f, 2.0f, 3.142f};
  emit(encode_sensor_ego(e2, &f), f,
       {{"alive_counter", "0"},
        {"gear", "0"},
        {"speed", num(e2.speed_mps)},
        {"brake", num(e2.brake)},
        {"lateral_offset", num(e2.lateral_offset)},
        {"heading_error", num(e2.heading_error_rad)}});

  sensor_gap g{9, false, 37.5f, -3.21f};  // a vehicle ahead
  emit(encode_sensor_gap(g, &f), f,
       {{"alive_counter", "9"}, {"gap", num(g.gap_m)}, {"rel_speed", num(g.rel_speed_mps)}});
  sensor_gap g2{10, true, 0.0f, 0.0f};  // none
  emit(encode_sensor_gap(g2, &f), f, {{"alive_counter", "10"}, {"gap", "NONE"}, {"rel_speed", "0"}});

  sensor_beams_a ba{9, 3.1f, 12.0f, 200.0f, 0.0f};
  emit(encode_sensor_beams_a(ba, &f), f,
       {{"alive_counter", "9"},
        {"beam_0", num(ba.beam_0_m)},
        {"beam_1", num(ba.beam_1_m)},
        {"beam_2", num(ba.beam_2_m)},
        {"beam_3", num(ba.beam_3_m)}});
  sensor_beams_b bb{9, 150.3f, 47.9f, 5.5f, 199.9f, 0.2f};
  emit(encode_sensor_beams_b(bb, &f), f,
       {{"alive_counter", "9"},
        {"beam_4", num(bb.beam_4_m)},
        {"beam_5", num(bb.beam_5_m)},
        {"beam_6", num(bb.beam_6_m)},
        {"beam_7", num(bb.beam_7_m)},
        {"beam_8", num(bb.beam_8_m)}});

  sensor_encoder_imu s{9, 51234, 0.321f, -7.5f, 3.3f};
  emit(encode_sensor_encoder_imu(s, &f), f,
       {{"alive_counter", "9"},
        {"encoder_count", "51234"},
        {"yaw_rate", num(s.yaw_rate_radps)},
        {"accel_long", num(s.accel_long_mps2)},
        {"accel_lat", num(s.accel_lat_mps2)}});
  sensor_encoder_imu s2{1, 0, -4.0f, -25.0f, 25.0f};
  emit(encode_sensor_encoder_imu(s2, &f), f,
       {{"alive_counter", "1"},
        {"encoder_count", "0"},
        {"yaw_rate", num(s2.yaw_rate_radps)},
        {"accel_long", num(s2.accel_long_mps2)},
        {"accel_lat", num(s2.accel_lat_mps2)}});

  emit(encode_ecu_heartbeat(ecu_heartbeat{4294967295u}, &f), f, {{"uptime", "4294967295"}});
  emit(encode_host_heartbeat(host_heartbeat{123456789u}, &f), f, {{"uptime", "123456789"}});

  ecu_status st{ecu_state::safety_override, to_status_signal(e2e_status::ok_some_lost), 12, 840, 65535};
  emit(encode_ecu_status(st, &f), f,
       {{"ecu_state", "3"},
        {"sensor_e2e_status", "3"},
        {"deadline_misses", "12"},
        {"inference_time", "840"},
        {"override_count", "65535"}});
  return failures == 0 ? 0 : 1;
}
