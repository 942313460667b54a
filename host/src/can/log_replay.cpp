// cpsdrive::host::can log replay and recording (host/include/cpsdrive/host/can/log_replay.hpp).
#include "cpsdrive/host/can/log_replay.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cpsdrive::host::can {

log_replayer::log_replayer(boost::asio::io_context& io, bus& target, std::vector<log_entry> entries,
                           replay_options options)
    : target_(target), options_(std::move(options)), timer_(io) {
  if (!std::isfinite(options_.speed) || options_.speed < 0.0) {
    throw std::invalid_argument("log_replayer: speed must be finite and >= 0");
  }
  for (log_entry& e : entries) {
    if (options_.only_interface.empty() || e.interface == options_.only_interface)
      entries_.push_back(std::move(e));
  }
}

void log_replayer::start(std::function<void(const boost::system::error_code&, std::size_t)> done) {
  done_ = std::move(done);
  index_ = 0;
  sent_ = 0;
  start_ = boost::asio::steady_timer::clock_type::now();
  next();
}

void log_replayer::next() {
  if (index_ >= entries_.size()) {
    if (done_) done_({}, sent_);
    return;
  }
  const log_entry& e = entries_[index_];
  const auto send = [this] {
    target_.async_send(entries_[index_].f, [this](const boost::system::error_code& ec) {
      if (ec) {
        if (done_) done_(ec, sent_);
        return;
      }
      ++sent_;
      ++index_;
      next();
    });
  };
  if (options_.speed == 0.0 || index_ == 0) {
    send();
    return;
  }
  // Due time of this entry: its offset from the first entry, scaled, from the replay's start.
  const auto offset = e.time - entries_.front().time;
  const auto scaled = std::chrono::nanoseconds(static_cast<std::int64_t>(
      static_cast<double>(std::max(offset.count(), std::int64_t{0})) / options_.speed));
  timer_.expires_at(start_ + std::chrono::duration_cast<boost::asio::steady_timer::duration>(scaled));
  timer_.async_wait([this, send](const boost::system::error_code& ec) {
    if (ec) {
      if (done_) done_(ec, sent_);
      return;
    }
    send();
  });
}

bus_recorder::bus_recorder(bus& source, log_writer& out, std::string interface_name)
    : source_(source), out_(out), interface_(std::move(interface_name)) {}

void bus_recorder::start() {
  receive_each(
      source_,
      [this](const frame& f) {
        out_.write(log_entry{f.timestamp, interface_, f});
        return !stopped_;
      },
      [this](const boost::system::error_code& ec) { error_ = ec; });
}

}  // namespace cpsdrive::host::can
