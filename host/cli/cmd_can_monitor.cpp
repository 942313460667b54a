// `cpsdrive can-monitor`: every frame on a SocketCAN interface through the message set's receive path
// (fw::message_rx_check: id, length, E2E CRC and alive counter per message, value ranges), one line
// per frame: "<id> <message> <verdict> [e2e=<status>] [signal=value ...]". And `cpsdrive can-encode`:
// a message of the set from physical values, printed in cansend's syntax (E2E CRC included).
#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <charconv>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/command.hpp"
#include "cpsdrive/fw/can_messages.h"
#include "cpsdrive/fw/can_rx.h"
#include "cpsdrive/host/can/candump_log.hpp"
#include "cpsdrive/host/can/fw_frame.hpp"
#include "cpsdrive/host/can/socketcan_bus.hpp"

namespace cpsdrive::cli {
namespace {

std::string hex_id(std::uint32_t id) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%03X", static_cast<unsigned>(id));
  return buf;
}

// "SENSOR_EGO accepted e2e=ok gear=4 speed=30.5 ..." for one frame, through the checked receive.
std::string describe_frame(fw::message_rx& rx, const fw::can_frame& frame) {
  double values[fw::max_signals_per_message] = {};
  const fw::rx_result r = fw::message_rx_check(&rx, frame, values, fw::max_signals_per_message);
  std::string line = hex_id(frame.id) + " " + (r.message != nullptr ? r.message->name : "-") + " " +
                     fw::rx_verdict_name(r.verdict);
  // The E2E status exists only once the frame got as far as the E2E check.
  const bool e2e_checked = r.verdict == fw::rx_verdict::accepted ||
                           r.verdict == fw::rx_verdict::e2e_rejected ||
                           r.verdict == fw::rx_verdict::bad_value;
  if (r.message != nullptr && r.message->e2e && e2e_checked) {
    line += std::string(" e2e=") + fw::e2e_status_name(r.e2e);
  }
  if (r.verdict == fw::rx_verdict::wrong_dlc) {
    line += " dlc=" + std::to_string(frame.dlc) + " expected=" + std::to_string(r.message->dlc);
  }
  if (r.verdict == fw::rx_verdict::bad_value) line += std::string(" codec=") + fw::codec_status_name(r.codec);
  if (r.verdict == fw::rx_verdict::accepted) {
    for (std::uint8_t i = 0; i < r.message->signal_count; ++i) {
      const fw::signal_desc& s = fw::signal_table[r.message->first_signal + i];
      char value[32];
      std::snprintf(value, sizeof value, "%.6g", values[i]);
      line += std::string(" ") + s.name + "=" + value;
    }
  }
  return line;
}

int run_can_monitor(std::span<const std::string_view> args) {
  arg_parser p(
      "cpsdrive can-monitor",
      "Check every frame on a CAN interface against the message set (id, length, E2E CRC and\n"
      "alive counter, value ranges) and print one verdict line per frame. See docs/can-messages.md.");
  p.add_option("interface", "IFACE", "SocketCAN interface", "vcan0");
  p.add_option("count", "N", "stop after N frames; 0 = until SIGINT/SIGTERM", "0");
  p.add_option("max-delta", "N", "largest alive-counter jump accepted as ok_some_lost, 1..14", "2");
  p.parse(args);
  if (p.help_requested()) {
    std::cout << p.help_text();
    return exit_ok;
  }
  host::can::socketcan_options o;
  o.interface = p.value("interface");
  const auto count = p.unsigned_integer("count");
  fw::message_rx rx{};
  fw::message_rx_init(&rx, static_cast<std::uint8_t>(p.integer("max-delta", 1, 14)));

  boost::asio::io_context io;
  host::can::socketcan_bus bus(io, o);
  boost::asio::signal_set signals(io, SIGINT, SIGTERM);
  signals.async_wait([&](const boost::system::error_code&, int) { io.stop(); });
  std::uint64_t seen = 0;
  boost::system::error_code failure;
  // The bus hands out the message set's frames directly; anything else is shown as ignored.
  host::can::receive_each_message(
      bus,
      [&](const fw::can_frame& frame, std::chrono::nanoseconds) {
        std::cout << describe_frame(rx, frame) << std::endl;
        return count == 0 || ++seen < count;
      },
      [&](const host::can::frame& f, const std::string& why) {
        std::cout << host::can::format_frame(f) << " - ignored (" << why << ")" << std::endl;
        return count == 0 || ++seen < count;
      },
      [&](const boost::system::error_code& ec) {
        failure = ec;
        io.stop();
      });
  std::cerr << "can-monitor: listening on " << o.interface << std::endl;
  io.run();
  if (failure) throw std::runtime_error("receive on " + o.interface + " failed: " + failure.message());
  return exit_ok;
}

int run_can_encode(std::span<const std::string_view> args) {
  // Positional "name=value" pairs do not fit the option parser: split them off first.
  std::vector<std::string_view> options;
  std::vector<std::string_view> assignments;
  for (std::string_view a : args) {
    const bool assignment = !a.starts_with("--") && a.find('=') != std::string_view::npos;
    (assignment ? assignments : options).push_back(a);
  }
  arg_parser p("cpsdrive can-encode",
               "Encode one message of the set from physical values and print it in cansend's syntax:\n"
               "  cpsdrive can-encode --message SENSOR_EGO alive_counter=3 gear=4 speed=30 ...\n"
               "Signals not given are 0 (crc is computed for protected messages).");
  p.add_option("message", "NAME", "message name, e.g. SENSOR_EGO", "");
  p.parse(options);
  if (p.help_requested()) {
    std::cout << p.help_text();
    return exit_ok;
  }
  const std::string name = p.value("message");
  const fw::message_desc* m = nullptr;
  for (const fw::message_desc& d : fw::message_table) {
    if (name == d.name) m = &d;
  }
  if (m == nullptr) throw usage_error("option '--message': unknown message '" + name + "'");
  double values[fw::max_signals_per_message] = {};
  for (std::string_view a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string_view::npos)
      throw usage_error("expected signal=value, got '" + std::string(a) + "'");
    const std::string_view signal = a.substr(0, eq);
    const std::string_view text = a.substr(eq + 1);
    int index = -1;
    for (std::uint8_t i = 0; i < m->signal_count; ++i) {
      if (signal == fw::signal_table[m->first_signal + i].name) index = i;
    }
    if (index < 0) throw usage_error(name + " has no signal '" + std::string(signal) + "'");
    double v = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc{} || end != text.data() + text.size()) {
      throw usage_error("signal '" + std::string(signal) + "': '" + std::string(text) + "' is not a number");
    }
    values[index] = v;
  }
  fw::can_frame frame{};
  const fw::codec_status s = fw::encode_message(m->id, values, m->signal_count, &frame);
  if (s != fw::codec_status::ok) {
    throw std::runtime_error(name + ": cannot encode: " + fw::codec_status_name(s));
  }
  std::cout << host::can::format_frame(host::can::from_fw_frame(frame)) << std::endl;
  return exit_ok;
}

const command_registration monitor_registration{
    {"can-monitor", "check frames on a CAN interface against the message set (E2E, ranges)",
     run_can_monitor}};
const command_registration encode_registration{
    {"can-encode", "encode a message of the set, printed for cansend", run_can_encode}};

}  // namespace
}  // namespace cpsdrive::cli
