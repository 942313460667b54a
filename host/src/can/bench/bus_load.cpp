// cpsdrive::host::can::bench bus load of a control step (host/include/cpsdrive/host/can/bench/bus_load.hpp).
#include "cpsdrive/host/can/bench/bus_load.hpp"

#include <boost/asio/io_context.hpp>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "cpsdrive/fw/can_bits.h"
#include "cpsdrive/fw/can_messages.h"
#include "cpsdrive/host/can/fw_frame.hpp"
#include "cpsdrive/host/can/inproc_bus.hpp"

namespace cpsdrive::host::can::bench {

namespace {

void require(fw::codec_status s, const char* what) {
  if (s != fw::codec_status::ok)
    throw std::logic_error(std::string("bus load: ") + what + ": " + fw::codec_status_name(s));
}

struct named_frame {
  const char* name;
  fw::can_frame f;
  bool from_host;
};

// One step mid-lap: 23 m/s in 4th gear, a car 42 m ahead, slightly left of centre. Counter 7 in
// every frame (step 7 of the alive cycle), ACTUATION answering it.
std::vector<named_frame> control_step_frames() {
  constexpr std::uint8_t counter = 7;
  std::vector<named_frame> out;
  fw::can_frame f{};

  const fw::sensor_ego ego{counter, fw::sensor_ego_gear::gear_4, 23.41f, 0.0f, 0.118f, -0.034f};
  require(fw::encode_sensor_ego(ego, &f), "SENSOR_EGO");
  out.push_back({"SENSOR_EGO", f, true});

  const fw::sensor_gap gap{counter, false, 42.35f, -1.27f};  // a vehicle ahead
  require(fw::encode_sensor_gap(gap, &f), "SENSOR_GAP");
  out.push_back({"SENSOR_GAP", f, true});

  const fw::sensor_beams_a beams_a{counter, 6.2f, 7.8f, 14.6f, 61.4f};
  require(fw::encode_sensor_beams_a(beams_a, &f), "SENSOR_BEAMS_A");
  out.push_back({"SENSOR_BEAMS_A", f, true});

  const fw::sensor_beams_b beams_b{counter, 44.2f, 118.6f, 22.0f, 9.4f, 5.8f};
  require(fw::encode_sensor_beams_b(beams_b, &f), "SENSOR_BEAMS_B");
  out.push_back({"SENSOR_BEAMS_B", f, true});

  const fw::sensor_encoder_imu imu{counter, 41'873, 0.046f, 0.65f, -0.35f};
  require(fw::encode_sensor_encoder_imu(imu, &f), "SENSOR_ENCODER_IMU");
  out.push_back({"SENSOR_ENCODER_IMU", f, true});

  const fw::actuation act{counter,
                          fw::actuation_action::straight_hold,
                          -0.071f,
                          0.352f,
                          0.0f,
                          fw::gear_request_auto,
                          fw::actuation_source::policy};
  require(fw::encode_actuation(act, &f), "ACTUATION");
  out.push_back({"ACTUATION", f, false});
  return out;
}

}  // namespace

bus_load_result measure_control_step_load(double bitrate_bps, double step_ms) {
  bus_load_result r;
  r.bitrate_bps = bitrate_bps;
  r.step_ms = step_ms;
  r.step_bits = bitrate_bps * step_ms / 1000.0;
  const std::vector<named_frame> frames = control_step_frames();
  for (const named_frame& nf : frames) {
    const fw::can_frame_bit_count exact = fw::can_frame_bits_exact(nf.f);
    frame_bits b;
    b.name = nf.name;
    b.id = nf.f.id;
    b.nominal = fw::can_frame_bits_nominal(nf.f.dlc);
    b.exact = exact.total_bits;
    b.stuff = exact.stuff_bits;
    b.worst = fw::can_frame_bits_worst(nf.f.dlc);
    r.nominal_bits += b.nominal;
    r.exact_bits += b.exact;
    r.worst_bits += b.worst;
    r.frames.push_back(b);
  }
  r.nominal_pct = 100.0 * r.nominal_bits / r.step_bits;
  r.exact_pct = 100.0 * r.exact_bits / r.step_bits;
  r.worst_pct = 100.0 * r.worst_bits / r.step_bits;

  // The same step on the in-process wire: host and ECU nodes, one step's frames, then idle to 20 ms.
  boost::asio::io_context io;
  inproc_config cfg;
  cfg.bitrate_bps = bitrate_bps;
  inproc_medium medium(io, cfg);
  const auto host = medium.attach("HOST");
  const auto ecu = medium.attach("ECU");
  medium.reset_load();
  for (const named_frame& nf : frames) {
    (nf.from_host ? *host : *ecu).async_send(from_fw_frame(nf.f), [](const boost::system::error_code& ec) {
      if (ec) throw std::logic_error("bus load: inproc send failed: " + ec.message());
    });
  }
  io.run();
  medium.advance_to(std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double, std::milli>(step_ms)));
  const medium_stats st = medium.stats();
  r.inproc_bits = st.bits;
  r.inproc_pct = 100.0 * st.load;
  r.inproc_agrees = st.bits == r.worst_bits && std::abs(r.inproc_pct - r.worst_pct) < 1e-6;
  return r;
}

}  // namespace cpsdrive::host::can::bench
