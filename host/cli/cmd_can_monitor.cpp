// `cpsdrive can-monitor`: every frame on a SocketCAN interface through the message set's receive path
// (fw::message_rx_check: id, length, E2E CRC and alive counter per message, value ranges), one line
// per frame: "<id> <message> <verdict> [e2e=<status>] [signal=value ...]". And `cpsdrive can-encode`:
// a message of the set from physical values, printed in cansend's syntax (E2E CRC included).
#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <charconv>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/command.hpp"
#include "cli/json_output.hpp"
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

struct frame_report {
  std::string line;     // "SENSOR_EGO accepted e2e=ok gear=4 speed=30.5 ..."
  std::string verdict;  // fw::rx_verdict_name, or "ignored" for frames the message set cannot hold
};

// One frame through the checked receive.
frame_report describe_frame(fw::message_rx& rx, const fw::can_frame& frame) {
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
  return {line, fw::rx_verdict_name(r.verdict)};
}

struct monitor_options {
  host::can::socketcan_options bus;
  std::uint64_t count = 0;
  int max_delta = 2;
  bool json = false;
};

int run_can_monitor(const monitor_options& m) {
  const host::can::socketcan_options& o = m.bus;
  const std::uint64_t count = m.count;
  fw::message_rx rx{};
  fw::message_rx_init(&rx, static_cast<std::uint8_t>(m.max_delta));

  boost::asio::io_context io;
  host::can::socketcan_bus bus(io, o);
  boost::asio::signal_set signals(io, SIGINT, SIGTERM);
  signals.async_wait([&](const boost::system::error_code&, int) { io.stop(); });
  std::uint64_t seen = 0;
  std::map<std::string, std::uint64_t> verdicts;  // sorted: a stable order in the text and the JSON
  boost::system::error_code failure;
  // The bus hands out the message set's frames directly; anything else is shown as ignored.
  host::can::receive_each_message(
      bus,
      [&](const fw::can_frame& frame, std::chrono::nanoseconds) {
        const frame_report report = describe_frame(rx, frame);
        ++verdicts[report.verdict];
        if (!m.json) std::cout << report.line << std::endl;
        return count == 0 || ++seen < count;
      },
      [&](const host::can::frame& f, const std::string& why) {
        ++verdicts["ignored"];
        if (!m.json) std::cout << host::can::format_frame(f) << " - ignored (" << why << ")" << std::endl;
        return count == 0 || ++seen < count;
      },
      [&](const boost::system::error_code& ec) {
        failure = ec;
        io.stop();
      });
  std::cerr << "can-monitor: listening on " << o.interface << std::endl;
  io.run();
  if (failure) throw std::runtime_error("receive on " + o.interface + " failed: " + failure.message());
  std::uint64_t frames = 0;
  for (const auto& [verdict, n] : verdicts) frames += n;
  if (m.json) {
    print_json(
        {{"command", "can-monitor"}, {"interface", o.interface}, {"frames", frames}, {"verdicts", verdicts}});
  } else {
    std::cerr << "can-monitor: " << frames << " frames";
    for (const auto& [verdict, n] : verdicts) std::cerr << ", " << verdict << " " << n;
    std::cerr << std::endl;
  }
  return exit_ok;
}

struct encode_options {
  std::string message;
  std::vector<std::string> assignments;  // "signal=value"
};

std::vector<std::string> message_names() {
  std::vector<std::string> names;
  for (const fw::message_desc& d : fw::message_table) names.emplace_back(d.name);
  return names;
}

int run_can_encode(const encode_options& e) {
  const std::string& name = e.message;
  const fw::message_desc* m = nullptr;
  for (const fw::message_desc& d : fw::message_table) {
    if (name == d.name) m = &d;
  }
  if (m == nullptr) throw usage_error("--message: unknown message '" + name + "'");  // one_of() checked it
  // Every assignment is checked on its own, so an error names the signal, and the value's range and
  // the E2E fields are the command line's problem (exit 2), never a late encoder failure.
  double values[fw::max_signals_per_message] = {};
  bool given[fw::max_signals_per_message] = {};
  for (const std::string& assignment : e.assignments) {
    const std::string_view a = assignment;
    const auto eq = a.find('=');
    if (eq == std::string_view::npos)
      throw usage_error("expected signal=value, got '" + std::string(a) + "'");
    const std::string signal(a.substr(0, eq));
    const std::string_view text = a.substr(eq + 1);
    int index = -1;
    for (std::uint8_t i = 0; i < m->signal_count; ++i) {
      if (signal == fw::signal_table[m->first_signal + i].name) index = i;
    }
    if (index < 0) throw usage_error(name + " has no signal '" + signal + "'");
    if (m->e2e && index == 0) {
      throw usage_error(name + "." + signal +
                        " is the E2E CRC, computed from the other signals: leave it out");
    }
    if (given[index]) throw usage_error(name + "." + signal + " is given twice");
    double v = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc{} || end != text.data() + text.size()) {
      throw usage_error(name + "." + signal + ": '" + std::string(text) + "' is not a number");
    }
    const fw::signal_desc& desc = fw::signal_table[m->first_signal + index];
    std::int64_t raw = 0;
    const fw::codec_status st = fw::signal_phys_to_raw(desc, v, true, &raw);
    if (st != fw::codec_status::ok) {
      char range[96];
      std::snprintf(range, sizeof range, "[%g, %g]", desc.min, desc.max);
      throw usage_error(name + "." + signal + ": " + std::string(text) + " is outside its range " + range +
                        " (" + fw::codec_status_name(st) + ")");
    }
    values[index] = v;
    given[index] = true;
  }
  fw::can_frame frame{};
  const fw::codec_status s = fw::encode_message(m->id, values, m->signal_count, &frame);
  if (s != fw::codec_status::ok) {
    throw std::runtime_error(name + ": cannot encode: " + fw::codec_status_name(s));
  }
  std::cout << host::can::format_frame(host::can::from_fw_frame(frame)) << std::endl;
  return exit_ok;
}

command_runner setup_can_monitor(CLI::App& app) {
  auto m = std::make_shared<monitor_options>();
  option_set opts(app);
  opts.footer(
      "Checks every frame on a CAN interface against the message set (id, length, E2E CRC and alive\n"
      "counter, value ranges) and prints one verdict line per frame on stdout, then the counts per\n"
      "verdict on stderr (with --json: only the counts, as JSON on stdout). See docs/can-messages.md.");
  opts.text("--interface", m->bus.interface, "IFACE", "SocketCAN interface");
  opts.whole_number("--count", m->count, "N", "stop after N frames; 0 = until SIGINT/SIGTERM");
  opts.integer("--max-delta", m->max_delta, 1, 14, "N",
               "largest alive-counter jump accepted as ok_some_lost");
  opts.flag("--json", m->json, "print the counts per verdict as one JSON document on stdout, no frame lines");
  return [m] { return run_can_monitor(*m); };
}

command_runner setup_can_encode(CLI::App& app) {
  auto e = std::make_shared<encode_options>();
  option_set opts(app);
  opts.footer(
      "Encodes one message of the set from physical values and prints it in cansend's syntax:\n"
      "  cpsdrive can-encode --message SENSOR_EGO alive_counter=3 gear=4 speed=30 ...\n"
      "Signals not given are 0 (crc is computed for protected messages).");
  opts.choice("--message", e->message, message_names(), "NAME", "message name, e.g. SENSOR_EGO", true);
  opts.positionals("assignments", e->assignments, "SIGNAL=VALUE", "physical signal values");
  return [e] { return run_can_encode(*e); };
}

const command_registration monitor_registration{
    {"can-monitor", "check frames on a CAN interface against the message set (E2E, ranges)",
     setup_can_monitor}};
const command_registration encode_registration{
    {"can-encode", "encode a message of the set, printed for cansend", setup_can_encode}};

}  // namespace
}  // namespace cpsdrive::cli
