// `cpsdrive can-dump`: record a SocketCAN interface as a candump -L log (the same lines can-utils'
// candump -L writes and canplayer replays), flushed per frame, until --count frames, --seconds, or
// SIGINT/SIGTERM.
#include <atomic>
#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "cli/args.hpp"
#include "cli/command.hpp"
#include "cpsdrive/host/can/candump_log.hpp"
#include "cpsdrive/host/can/log_replay.hpp"
#include "cpsdrive/host/can/socketcan_bus.hpp"

namespace cpsdrive::cli {
namespace {

int run_can_dump(std::span<const std::string_view> args) {
  arg_parser p("cpsdrive can-dump", "Record a CAN interface as a candump -L log. See docs/can-bus.md.");
  p.add_option("interface", "IFACE", "SocketCAN interface", "vcan0");
  p.add_option("out", "FILE", "log file; - = stdout", "-");
  p.add_option("count", "N", "stop after N frames; 0 = no limit", "0");
  p.add_option("seconds", "S", "stop after S seconds; 0 = no limit", "0");
  p.add_flag("fd", "also receive CAN FD frames (the interface's MTU must be 72)");
  p.add_flag("errors", "record error frames too");
  p.parse(args);
  if (p.help_requested()) {
    std::cout << p.help_text();
    return exit_ok;
  }
  host::can::socketcan_options o;
  o.interface = p.value("interface");
  o.fd = p.flag("fd");
  o.deliver_error_frames = p.flag("errors");
  const auto count = static_cast<std::size_t>(p.unsigned_integer("count"));
  const double seconds = p.real("seconds", 0.0, 1e6);
  const std::string out_path = p.value("out");

  std::ofstream file;
  if (out_path != "-") {
    file.open(out_path);
    if (!file) throw std::runtime_error("cannot open '" + out_path + "' for writing");
  }
  std::ostream& out = out_path == "-" ? std::cout : file;

  boost::asio::io_context io;
  host::can::socketcan_bus bus(io, o);
  host::can::log_writer writer(out);
  boost::asio::signal_set signals(io, SIGINT, SIGTERM);
  signals.async_wait([&](const boost::system::error_code&, int) { io.stop(); });
  boost::asio::steady_timer deadline(io);
  if (seconds > 0.0) {
    deadline.expires_after(std::chrono::microseconds(static_cast<std::int64_t>(seconds * 1e6)));
    deadline.async_wait([&](const boost::system::error_code& ec) {
      if (!ec) io.stop();
    });
  }
  boost::system::error_code failure;
  host::can::receive_each(
      bus,
      [&](const host::can::frame& f) {
        writer.write(host::can::log_entry{f.timestamp, o.interface, f});
        return count == 0 || writer.written() < count;
      },
      [&](const boost::system::error_code& ec) {
        failure = ec;
        io.stop();
      });
  // The socket is bound: from now on nothing sent on the interface is missed (scripts wait for this).
  std::cerr << "can-dump: recording " << o.interface << std::endl;
  io.run();
  if (failure) throw std::runtime_error("receive on " + o.interface + " failed: " + failure.message());
  std::cerr << "can-dump: " << writer.written() << " frames from " << o.interface << ", "
            << bus.stats().rx_dropped << " dropped by the kernel" << std::endl;
  return exit_ok;
}

int run_can_replay(std::span<const std::string_view> args) {
  arg_parser p("cpsdrive can-replay",
               "Replay a candump -L log onto a CAN interface, keeping its timing. See docs/can-bus.md.");
  p.add_option("interface", "IFACE", "SocketCAN interface to send on", "vcan0");
  p.add_option("log", "FILE", "the candump -L log", "");
  p.add_option("speed", "X", "2 = twice as fast; 0 = no waiting between frames", "1");
  p.add_option("only", "IFACE", "replay only the frames logged on this interface", "");
  p.add_flag("fd", "the interface carries CAN FD (MTU 72)");
  p.parse(args);
  if (p.help_requested()) {
    std::cout << p.help_text();
    return exit_ok;
  }
  const std::string path = p.value("log");
  if (path.empty()) throw usage_error("option '--log' is required");
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open the log '" + path + "'");
  const host::can::parsed_log log = host::can::read_log(in);
  if (log.error) {
    throw std::runtime_error(path + ":" + std::to_string(log.error->line) + ": " + log.error->message);
  }
  host::can::socketcan_options o;
  o.interface = p.value("interface");
  o.fd = p.flag("fd");
  boost::asio::io_context io;
  host::can::socketcan_bus bus(io, o);
  host::can::log_replayer replay(io, bus, log.entries,
                                 host::can::replay_options{p.real("speed", 0.0, 1e6), p.value("only")});
  boost::system::error_code failure;
  std::size_t sent = 0;
  replay.start([&](const boost::system::error_code& ec, std::size_t n) {
    failure = ec;
    sent = n;
  });
  io.run();
  if (failure)
    throw std::runtime_error("send on " + o.interface + " failed after " + std::to_string(sent) +
                             " frames: " + failure.message());
  std::cerr << "can-replay: " << sent << " frames onto " << o.interface << std::endl;
  return exit_ok;
}

const command_registration dump_registration{
    {"can-dump", "record a CAN interface as a candump -L log", run_can_dump}};
const command_registration replay_registration{
    {"can-replay", "replay a candump -L log onto a CAN interface", run_can_replay}};

}  // namespace
}  // namespace cpsdrive::cli
