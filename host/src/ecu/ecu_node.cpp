// cpsdrive::host::ecu the ECU node: board, firmware, vehicle signals (ecu_node.hpp).
#include "cpsdrive/host/ecu/ecu_node.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "cpsdrive/fw/app/ecu_app.h"
#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/fw/can_messages.h"
#include "cpsdrive/hls/ddqn_status.hpp"
#include "cpsdrive/hls/ddqn_top.hpp"

#if CPSDRIVE_WITH_RTL
#include "cpsdrive/board/cosim/gpio_rtl.hpp"
#include "cpsdrive/board/cosim/qei_rtl.hpp"
#include "cpsdrive/board/cosim/uart16550_rtl.hpp"
#endif

namespace cpsdrive::host::ecu {
namespace {

constexpr board::cycles cycles_per_ms = fw::board::cpu_hz / 1000;
constexpr double control_period_s = 0.020;         // the host's step: one SENSOR_ENCODER_IMU per period
constexpr std::uint8_t sr_receive_buffer = 0x01;   // RBS: the RX FIFO holds a message
constexpr std::uint8_t sr_transmit_buffer = 0x04;  // TBS: the TX buffer is released

}  // namespace

std::vector<std::uint8_t> read_checked_weights(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("weight image '" + path.string() + "': cannot be opened");
  std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), {}};
  if (bytes.size() % 4 != 0) {
    throw std::runtime_error("weight image '" + path.string() + "': " + std::to_string(bytes.size()) +
                             " bytes is not a whole number of 32-bit words (a truncated file?)");
  }
  std::vector<std::int32_t> words(bytes.size() / 4);
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::uint32_t w = static_cast<std::uint32_t>(bytes[4 * i]) |
                            (std::uint32_t{bytes[4 * i + 1]} << 8) | (std::uint32_t{bytes[4 * i + 2]} << 16) |
                            (std::uint32_t{bytes[4 * i + 3]} << 24);
    words[i] = static_cast<std::int32_t>(w);
  }
  const std::uint32_t status =
      hls::check_weight_image<hls::top_config>(words.data(), static_cast<std::uint32_t>(words.size()));
  if (status != hls::DDQN_ST_OK) {
    std::string why = hls::ddqn_status_name(status);
    if (status == hls::DDQN_ST_BAD_LAYOUT || status == hls::DDQN_ST_BAD_LENGTH) {
      why += " (not the network the board's accelerator is built for: " + std::to_string(hls::top_n_in) +
             " inputs, " + std::to_string(hls::top_n_actions) +
             " actions; --network paper12 images do not fit)";
    }
    throw std::runtime_error("weight image '" + path.string() + "' refused: " + why);
  }
  return bytes;
}

bool rtl_available() noexcept {
  return CPSDRIVE_WITH_RTL != 0;
}

ecu_devices parse_rtl_devices(const std::string& list) {
  ecu_devices d;
  std::size_t at = 0;
  while (at <= list.size()) {
    const std::size_t comma = list.find(',', at);
    const std::string name = list.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
    if (name == "uart") {
      d.rtl_uart = true;
    } else if (name == "qei") {
      d.rtl_encoder = true;
    } else if (name == "gpio") {
      d.rtl_gpio = true;
    } else if (name == "all") {
      d = {true, true, true};
    } else if (name != "none") {
      throw std::invalid_argument("RTL block '" + name + "' is not one of uart, qei, gpio, all, none");
    }
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  return d;
}

namespace {

void choose_devices(board::ecu_board_options& options, const ecu_devices& devices) {
  if (!devices.any_rtl()) return;
#if CPSDRIVE_WITH_RTL
  if (devices.rtl_uart) options.make_uart = [] { return std::make_unique<board::cosim::uart16550_rtl>(); };
  if (devices.rtl_encoder) options.make_encoder = [] { return std::make_unique<board::cosim::qei_rtl>(256); };
  if (devices.rtl_gpio) options.make_gpio = [] { return std::make_unique<board::cosim::gpio_rtl>(); };
#else
  (void)options;
  throw std::runtime_error("this build has no RTL co-simulation (configured with CPSDRIVE_RTL=OFF)");
#endif
}

}  // namespace

ecu_node::ecu_node(std::vector<std::uint8_t> weights, board::can_wire* wire, const ecu_devices& devices) {
  board::ecu_board_options options;
  options.weights = std::move(weights);
  choose_devices(options, devices);
  board_ = std::make_unique<board::ecu_board>(options);
  board_->can().attach_wire(wire);
  runner_ = std::make_unique<board::hosted_ecu>(*board_);
  fw::message_rx_init(&wheel_rx_, 14);
}

ecu_node::~ecu_node() {
  board_->can().attach_wire(nullptr);
}

void ecu_node::run_until(board::cycles t) {
  runner_->run_until(t);
}

void ecu_node::deliver(const fw::can_frame& f) {
  drive_vehicle_signals(f);
  board_->can().deliver(f);
  board_->bus().refresh();
  ++stats_.delivered;
}

bool ecu_node::can_busy() {
  const std::uint32_t offset = std::uint32_t{board::sja1000_model::reg_sr} << fw::board::can_reg_shift;
  const auto sr = static_cast<std::uint8_t>(board_->can().read(offset, 4));
  return (sr & sr_receive_buffer) != 0 || (sr & sr_transmit_buffer) == 0;
}

void ecu_node::press_reset_switch() {
  board_->set_reset_switch(true);
  run_for(5 * cycles_per_ms);
  board_->set_reset_switch(false);
  run_for(1 * cycles_per_ms);
  ++stats_.reset_presses;
}

std::size_t ecu_node::take_uart(std::vector<std::uint8_t>& out) {
  const std::vector<std::uint8_t> bytes = board_->uart().transmitted_bytes();
  board_->uart().clear_transmitted();
  out.insert(out.end(), bytes.begin(), bytes.end());
  return bytes.size();
}

void ecu_node::drive_vehicle_signals(const fw::can_frame& f) {
  if (f.id != fw::msg_id_sensor_encoder_imu) return;
  fw::sensor_encoder_imu m{};
  if (fw::receive(&wheel_rx_, f, &m).verdict != fw::rx_verdict::accepted) return;
  const std::uint16_t count = m.encoder_count;
  const auto delta = static_cast<std::int16_t>(static_cast<std::uint16_t>(count - last_count_));
  if (!wheel_known_) {
    wheel_counts_ = count;
    wheel_known_ = true;
  } else {
    wheel_counts_ += delta;
  }
  last_count_ = count;
  // The board's encoder is the vehicle's (256 lines, 1024 edges per revolution). The wheel turns on at
  // the last step's rate (so the encoder's velocity capture, every 10 ms, sees a steady speed and not
  // a 20-odd-edge jump every 20 ms), and is put right at each frame: moved forward to the frame's count
  // when it lags, held while it leads (a slowing wheel never turns backwards).
  board::encoder_device& qei = board_->qei();
  if (qei.position() < wheel_counts_) qei.move_to(wheel_counts_);
  qei.set_velocity(delta > 0 ? static_cast<double>(delta) / control_period_s : 0.0);
  board_->imu().set_sample(m.accel_long_mps2, m.accel_lat_mps2, m.yaw_rate_radps);
  board_->bus().refresh();
  ++stats_.wheel_updates;
}

}  // namespace cpsdrive::host::ecu
