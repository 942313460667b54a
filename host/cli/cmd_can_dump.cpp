// `cpsdrive can-dump`: record a SocketCAN interface as a candump -L log (the same lines can-utils'
// candump -L writes and canplayer replays), flushed per frame, until --count frames, --seconds, or
// SIGINT/SIGTERM.
#include <atomic>
#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cstdint>
#include <filesystem>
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

struct dump_options {
  host::can::socketcan_options bus;
  std::uint64_t count = 0;
  double seconds = 0.0;
  std::string out_path = "-";
};

int run_can_dump(const dump_options& d) {
  const host::can::socketcan_options& o = d.bus;
  const auto count = static_cast<std::size_t>(d.count);
  const double seconds = d.seconds;
  const std::string& out_path = d.out_path;

  // The interface first: a command that cannot record must not have truncated an existing log.
  boost::asio::io_context io;
  host::can::socketcan_bus bus(io, o);
  std::ofstream file;
  if (out_path != "-") {
    file.open(out_path);
    if (!file) throw std::runtime_error("cannot open '" + out_path + "' for writing");
  }
  std::ostream& out = out_path == "-" ? std::cout : file;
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
  out.flush();
  if (!out) throw std::runtime_error("cannot write the log '" + out_path + "' (disk full?)");
  std::cerr << "can-dump: " << writer.written() << " frames from " << o.interface << ", "
            << bus.stats().rx_dropped << " dropped by the kernel" << std::endl;
  return exit_ok;
}

struct replay_options {
  host::can::socketcan_options bus;
  std::string log;
  double speed = 1.0;
  std::string only;
};

int run_can_replay(const replay_options& r) {
  const std::string& path = r.log;
  // A directory opens as a stream that reads nothing: it would replay as an empty log.
  if (std::filesystem::is_directory(path)) throw std::runtime_error("the log '" + path + "' is a directory");
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open the log '" + path + "'");
  const host::can::parsed_log log = host::can::read_log(in);
  if (in.bad()) throw std::runtime_error("cannot read the log '" + path + "'");
  if (log.error) {
    throw std::runtime_error(path + ":" + std::to_string(log.error->line) + ": " + log.error->message);
  }
  const host::can::socketcan_options& o = r.bus;
  boost::asio::io_context io;
  host::can::socketcan_bus bus(io, o);
  host::can::log_replayer replay(io, bus, log.entries, host::can::replay_options{r.speed, r.only});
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

command_runner setup_can_dump(CLI::App& app) {
  auto d = std::make_shared<dump_options>();
  option_set opts(app);
  opts.footer("Records a CAN interface as a candump -L log. See docs/can-bus.md.");
  opts.text("--interface", d->bus.interface, "IFACE", "SocketCAN interface");
  opts.text("--out", d->out_path, "FILE", "log file; - = stdout");
  opts.whole_number("--count", d->count, "N", "stop after N frames; 0 = no limit");
  opts.real("--seconds", d->seconds, 0.0, 1e6, "S", "stop after S seconds; 0 = no limit");
  opts.flag("--fd", d->bus.fd, "also receive CAN FD frames (the interface's MTU must be 72)");
  opts.flag("--errors", d->bus.deliver_error_frames, "record error frames too");
  return [d] { return run_can_dump(*d); };
}

command_runner setup_can_replay(CLI::App& app) {
  auto r = std::make_shared<replay_options>();
  option_set opts(app);
  opts.footer("Replays a candump -L log onto a CAN interface, keeping its timing. See docs/can-bus.md.");
  opts.text("--interface", r->bus.interface, "IFACE", "SocketCAN interface to send on");
  opts.text("--log", r->log, "FILE", "the candump -L log", true);
  opts.real("--speed", r->speed, 0.0, 1e6, "X", "2 = twice as fast; 0 = no waiting between frames");
  opts.text("--only", r->only, "IFACE", "replay only the frames logged on this interface");
  opts.flag("--fd", r->bus.fd, "the interface carries CAN FD (MTU 72)");
  return [r] { return run_can_replay(*r); };
}

const command_registration dump_registration{
    {"can-dump", "record a CAN interface as a candump -L log", setup_can_dump}};
const command_registration replay_registration{
    {"can-replay", "replay a candump -L log onto a CAN interface", setup_can_replay}};

}  // namespace
}  // namespace cpsdrive::cli
