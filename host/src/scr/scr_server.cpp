// The scr_server session over Boost.Asio UDP. Waits are bounded (the answer timeout, the init poll)
// and sliced, so stop() takes effect within one slice and no client behaviour can block the server
// for ever; nothing a client sends is fatal.
#include "cpsdrive/host/scr/scr_server.hpp"

#include <algorithm>
#include <array>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <thread>
#include <vector>

namespace cpsdrive::host {
namespace asio = boost::asio;
using udp = asio::ip::udp;
using clock_type = std::chrono::steady_clock;

namespace {
// Control and init messages are well under 1000 bytes (the SCR clients' own buffer size); a larger
// datagram is not one of them. 64 KiB receives anything UDP can carry, so nothing is truncated.
constexpr std::size_t max_client_message_bytes = 4096;
constexpr std::size_t receive_buffer_bytes = 65536;
// Longest single wait, so that stop() is noticed promptly even with a long --timeout-ms.
constexpr std::chrono::milliseconds wait_slice{50};

sim::world_config make_world_config(const scr_server_options& o) {
  sim::world_config c;
  c.track_name = o.track;
  c.seed = o.seed;
  c.conditions = o.conditions;
  return c;
}
}  // namespace

struct scr_server::impl {
  asio::io_context io;
  udp::socket socket{io};
  udp::endpoint client;
  bool has_client = false;
  udp::endpoint sender;
  std::vector<char> buf = std::vector<char>(receive_buffer_bytes);

  // One datagram before `deadline` (its size), or nothing. Socket errors (an ICMP port unreachable
  // reported for an earlier send, say) are not datagrams: the wait goes on.
  std::optional<std::size_t> receive_until(clock_type::time_point deadline, const std::atomic<bool>& stop) {
    while (!stop.load()) {
      const auto now = clock_type::now();
      if (now >= deadline) return std::nullopt;
      const auto slice_end = std::min(deadline, now + wait_slice);
      std::optional<std::size_t> got;
      bool done = false;
      boost::system::error_code error;
      socket.async_receive_from(asio::buffer(buf), sender,
                                [&](const boost::system::error_code& ec, std::size_t n) {
                                  done = true;
                                  error = ec;
                                  if (!ec) got = n;
                                });
      io.restart();
      io.run_until(slice_end);
      if (!done) {  // cancel and let the handler run (operation_aborted, or a last-moment datagram)
        socket.cancel();
        io.restart();
        io.run();
      }
      if (got) return got;
    }
    return std::nullopt;
  }

  void send_to(const udp::endpoint& to, std::string_view text) {
    // Every scr_server datagram is a C string: the text plus its NUL.
    std::array<char, scr::max_message_bytes + 64> out{};
    const std::size_t n = std::min(text.size(), out.size() - 1);
    std::copy_n(text.data(), n, out.data());
    out[n] = '\0';
    boost::system::error_code ignored;  // a client that went away is not the server's failure
    socket.send_to(asio::buffer(out.data(), n + 1), to, 0, ignored);
  }
};

scr_server::scr_server(scr_server_options options)
    : options_(std::move(options)),
      world_(make_world_config(options_)),
      impl_(std::make_unique<impl>()),
      beams_(scr::make_track_beams(scr::scr_init::default_angles())),
      seed_(options_.seed) {
  world_.reset(seed_);
  const std::string where = options_.bind_address + ":" + std::to_string(options_.port);
  boost::system::error_code ec;
  const auto address = asio::ip::make_address(options_.bind_address, ec);
  if (ec) throw std::runtime_error("invalid bind address '" + options_.bind_address + "': " + ec.message());
  const udp::endpoint local(address, options_.port);
  impl_->socket.open(local.protocol(), ec);
  if (!ec) impl_->socket.bind(local, ec);
  if (ec) throw std::runtime_error("cannot bind UDP " + where + ": " + ec.message());
  // A larger receive buffer than the default lets a burst of junk (64 KiB datagrams) queue up
  // without crowding out the client's next control message. The kernel caps it; errors are harmless.
  impl_->socket.set_option(asio::socket_base::receive_buffer_size(1 << 20), ec);
}

scr_server::~scr_server() = default;

std::uint16_t scr_server::port() const {
  return impl_->socket.local_endpoint().port();
}

std::string scr_server::bound_address() const {
  return impl_->socket.local_endpoint().address().to_string();
}

scr_server_stats scr_server::stats() const {
  scr_server_stats s;
  s.steps = steps_.load();
  s.episode_steps = episode_steps_.load();
  s.timeouts = timeouts_.load();
  s.garbage = garbage_.load();
  s.identifications = identifications_.load();
  s.restarts = restarts_.load();
  s.controls_received = controls_received_.load();
  s.takeovers = takeovers_.load();
  return s;
}

void scr_server::send_text(std::string_view text) {
  if (impl_->has_client) impl_->send_to(impl_->client, text);
}

step_outcome scr_server::step() {
  if (finished_.load()) return step_outcome::finished;
  if (stop_requested_.load()) return finish();
  return identified_.load() ? tick() : wait_for_init();
}

void scr_server::run() {
  while (step() != step_outcome::finished) {
  }
}

step_outcome scr_server::finish() {
  if (!finished_.exchange(true)) send_text(scr::shutdown_msg);
  identified_.store(false);
  return step_outcome::finished;
}

void scr_server::identify_sender(const scr::scr_init& init) {
  impl_->client = impl_->sender;
  impl_->has_client = true;
  beams_ = scr::make_track_beams(init.angles_deg);
  clock_ = {};
  last_controls_ = {};
  silent_ticks_ = 0;
  episode_steps_.store(0);
  next_tick_ = clock_type::now();
  send_text(scr::identified_reply);
  count(identifications_);
  identified_.store(true);
}

void scr_server::reset_race() {
  if (options_.on_restart == restart_seed::next) ++seed_;
  world_.reset(seed_);
  clock_ = {};
  last_controls_ = {};
}

bool scr_server::client_lost() const {
  return options_.lost_after_ticks > 0 && silent_ticks_ >= options_.lost_after_ticks;
}

step_outcome scr_server::wait_for_init() {
  const auto deadline = clock_type::now() + options_.init_poll;
  while (const auto n = impl_->receive_until(deadline, stop_requested_)) {
    const std::string_view datagram(impl_->buf.data(), *n);
    const scr::scr_init init = *n > max_client_message_bytes ? scr::scr_init{} : scr::parse_init(datagram);
    if (!init.accepted) {  // scr_server ignores anything that does not start with "SCR" here
      count(garbage_);
      continue;
    }
    identify_sender(init);
    return step_outcome::identified;
  }
  if (stop_requested_.load()) return finish();
  return step_outcome::waiting;
}

step_outcome scr_server::tick() {
  // 1. The state, as scr_server's drive() builds it at the start of the tick.
  scr::advance_race_clock(clock_, world_);
  scr::fill_sensors(world_, clock_, beams_, sensors_);
  std::array<char, scr::max_message_bytes> text{};
  const std::size_t len = scr::encode_sensors(sensors_, text.data(), text.size());
  send_text(std::string_view(text.data(), len));

  // 2. The answer, within the timeout. Only a parseable control message from the identified client
  // counts; anything else is ignored (and counted) and the wait goes on until the same deadline.
  const auto deadline = clock_type::now() + options_.answer_timeout;
  bool answered = false;
  while (!answered) {
    const auto n = impl_->receive_until(deadline, stop_requested_);
    if (!n) break;
    if (*n > max_client_message_bytes) {
      count(garbage_);
      continue;
    }
    const std::string_view datagram(impl_->buf.data(), *n);
    if (impl_->sender != impl_->client) {
      // A stranger's init takes over only once the client is lost: a new race for the new client.
      const scr::scr_init init = client_lost() ? scr::parse_init(datagram) : scr::scr_init{};
      if (!init.accepted) {
        count(garbage_);
        continue;
      }
      count(takeovers_);
      reset_race();
      identify_sender(init);
      return step_outcome::identified;
    }
    const scr::scr_init init = scr::parse_init(datagram);
    if (init.accepted) {
      // The client missed ***identified*** and resends its init (snakeoil does, every second):
      // identify it again rather than apply the init as all-default controls.
      beams_ = scr::make_track_beams(init.angles_deg);
      silent_ticks_ = 0;
      send_text(scr::identified_reply);
      count(identifications_);
      continue;
    }
    const scr::scr_controls c = scr::parse_controls(datagram);
    if (!c.valid) {
      count(garbage_);
      continue;
    }
    last_controls_ = c;
    answered = true;
    count(controls_received_);
  }
  if (stop_requested_.load()) return finish();
  if (answered) {
    silent_ticks_ = 0;
  } else {
    count(timeouts_);  // the last controls are reused, as scr_server does
    ++silent_ticks_;
  }

  // (meta 1): scr_server marks the race for restart; the next race waits for a new identification.
  if (answered && last_controls_.meta == 1) {
    send_text(scr::restart_msg);
    count(restarts_);
    reset_race();
    identified_.store(false);
    return step_outcome::restarted;
  }

  // 3. Apply and step.
  world_.step(scr::to_vehicle_controls(last_controls_, options_.gearbox));
  count(steps_);
  count(episode_steps_);

  if (options_.max_steps > 0 && steps_.load() >= options_.max_steps) return finish();
  if (options_.end_on_crash && (world_.state().collision || world_.state().off_road)) return finish();

  if (options_.realtime) {
    // A fixed schedule (not 20 ms after each tick's start), so the average rate is 50 ticks/s; a late
    // tick is caught up, but never more than one period of backlog at once.
    next_tick_ = std::max(next_tick_ + scr::control_period, clock_type::now() - scr::control_period);
    std::this_thread::sleep_until(next_tick_);
  }
  return step_outcome::ticked;
}

}  // namespace cpsdrive::host
