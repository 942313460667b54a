// cpsdrive::host::can replay of a candump -L log onto a bus (as can-utils' canplayer does), keeping
// the frames' relative timing scaled by 1/speed (speed 0: as fast as the bus takes them), and the
// recorder that writes what a bus receives as such a log. Part of host/. See docs/can-bus.md.
#pragma once

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "cpsdrive/host/can/bus.hpp"
#include "cpsdrive/host/can/candump_log.hpp"

namespace cpsdrive::host::can {

struct replay_options {
  double speed = 1.0;          // >= 0; 2 = twice as fast, 0 = no waiting between frames
  std::string only_interface;  // non-empty: replay only the entries logged on this interface
};

class log_replayer {
 public:
  // Throws std::invalid_argument for a negative or non-finite speed.
  log_replayer(boost::asio::io_context& io, bus& target, std::vector<log_entry> entries,
               replay_options options = {});
  // Starts sending; done(error, frames sent) runs after the last frame or the first send error.
  void start(std::function<void(const boost::system::error_code&, std::size_t)> done);

 private:
  void next();

  bus& target_;
  std::vector<log_entry> entries_;
  replay_options options_;
  boost::asio::steady_timer timer_;
  std::size_t index_ = 0;
  std::size_t sent_ = 0;
  boost::asio::steady_timer::time_point start_{};
  std::function<void(const boost::system::error_code&, std::size_t)> done_;
};

// Receives from a bus and writes every frame as a candump -L line (flushed per line), with the
// frame's own timestamp and the given interface name, until stop() or a receive error.
class bus_recorder {
 public:
  bus_recorder(bus& source, log_writer& out, std::string interface_name);
  void start();
  void stop() { stopped_ = true; }
  std::size_t recorded() const { return out_.written(); }
  boost::system::error_code last_error() const { return error_; }

 private:
  bus& source_;
  log_writer& out_;
  std::string interface_;
  bool stopped_ = false;
  boost::system::error_code error_;
};

}  // namespace cpsdrive::host::can
