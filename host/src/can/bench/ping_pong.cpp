// cpsdrive::host::can::bench round-trip latency (host/include/cpsdrive/host/can/bench/ping_pong.hpp).
#include "cpsdrive/host/can/bench/ping_pong.hpp"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <algorithm>
#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <functional>
#include <latch>
#include <mutex>
#include <numeric>
#include <system_error>
#include <thread>

#include "cpsdrive/base/nearest_rank.hpp"
#include "cpsdrive/fw/can_messages.h"
#include "cpsdrive/fw/can_rx.h"
#include "cpsdrive/fw/e2e.h"
#include "cpsdrive/host/can/socketcan_bus.hpp"

namespace cpsdrive::host::can::bench {

namespace {

using clock = std::chrono::steady_clock;

double micros(clock::duration d) {
  return std::chrono::duration<double, std::micro>(d).count();
}

// The first error of either thread wins; the other thread then usually times out, which says less.
class first_error {
 public:
  void set(std::string what) {
    const std::lock_guard lock(mutex_);
    if (text_.empty()) text_ = std::move(what);
  }
  std::string get() const {
    const std::lock_guard lock(mutex_);
    return text_;
  }

 private:
  mutable std::mutex mutex_;
  std::string text_;
};

// ---------------------------------------------------------------- raw CAN_RAW sockets

struct raw_socket {
  int fd = -1;
  raw_socket(const std::string& iface, canid_t accept_id, std::chrono::milliseconds timeout) {
    fd = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
    if (fd < 0) throw std::system_error(errno, std::generic_category(), "raw ping-pong: socket(PF_CAN)");
    try {
      // Only the partner's frames: the kernel filters, so a stray frame on the bus costs no wake-up.
      const can_filter accept{accept_id, CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG};
      check(::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, &accept, sizeof accept), "CAN_RAW_FILTER");
      // Blocking reads with a timeout: a lost frame fails the run instead of hanging it.
      timeval tv{};
      tv.tv_sec = static_cast<time_t>(timeout.count() / 1000);
      tv.tv_usec = static_cast<suseconds_t>((timeout.count() % 1000) * 1000);
      check(::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv), "SO_RCVTIMEO");
      const unsigned index = ::if_nametoindex(iface.c_str());
      if (index == 0) {
        throw std::system_error(errno == 0 ? ENODEV : errno, std::generic_category(),
                                "raw ping-pong: CAN interface '" + iface + "'");
      }
      sockaddr_can addr{};
      addr.can_family = AF_CAN;
      addr.can_ifindex = static_cast<int>(index);
      check(::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr), "bind");
    } catch (...) {
      ::close(fd);
      throw;
    }
  }
  raw_socket(const raw_socket&) = delete;
  raw_socket& operator=(const raw_socket&) = delete;
  ~raw_socket() { ::close(fd); }

  static void check(int rc, const char* what) {
    if (rc != 0)
      throw std::system_error(errno, std::generic_category(), std::string("raw ping-pong: ") + what);
  }
  // Empty string = ok, else what went wrong.
  std::string send(const ::can_frame& k) const {
    const ssize_t n = ::write(fd, &k, sizeof k);
    if (n == static_cast<ssize_t>(sizeof k)) return {};
    return std::string("write: ") + (n < 0 ? std::strerror(errno) : "short write");
  }
  std::string receive(::can_frame& k) const {
    const ssize_t n = ::read(fd, &k, sizeof k);
    if (n == static_cast<ssize_t>(sizeof k)) return {};
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return "no frame within the timeout (lost?)";
    return std::string("read: ") + (n < 0 ? std::strerror(errno) : "short read");
  }
};

void put_u64(std::uint8_t* data, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) data[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
std::uint64_t get_u64(const std::uint8_t* data) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(data[i]) << (8 * i);
  return v;
}

// ---------------------------------------------------------------- project stack

bool accepted(fw::e2e_status s) {
  return s == fw::e2e_status::initial || s == fw::e2e_status::ok;
}

// "E2E status WRONG_CRC" / "codec RAW_OUT_OF_RANGE": why the checked receive refused a frame.
std::string refusal(const fw::rx_result& r) {
  if (r.verdict == fw::rx_verdict::e2e_rejected)
    return std::string("E2E status ") + fw::e2e_status_name(r.e2e);
  if (r.verdict == fw::rx_verdict::bad_value) return std::string("codec ") + fw::codec_status_name(r.codec);
  return fw::rx_verdict_name(r.verdict);
}

// Plausible, varying sensor values (so the codec does real work and the CRC changes every step).
fw::sensor_ego ego_of_step(std::size_t step, std::uint8_t counter) {
  fw::sensor_ego e{};
  e.alive_counter = counter;
  e.gear = static_cast<fw::sensor_ego_gear>(1 + step % 6);
  e.speed_mps = 10.0f + static_cast<float>(step % 200) * 0.1f;
  e.brake = 0.0f;
  e.lateral_offset = static_cast<float>(static_cast<int>(step % 201) - 100) * 0.002f;
  e.heading_error_rad = static_cast<float>(static_cast<int>(step % 101) - 50) * 0.002f;
  return e;
}

// A stand-in policy: a proportional steering law, enough to make the answer depend on the request.
fw::actuation answer_to(const fw::sensor_ego& e) {
  fw::actuation a{};
  a.alive_counter = e.alive_counter;
  a.action = fw::actuation_action::straight_hold;
  a.steer = std::clamp(-0.8f * e.lateral_offset - 0.5f * e.heading_error_rad, -1.0f, 1.0f);
  a.throttle = e.speed_mps < 25.0f ? 0.4f : 0.0f;
  a.brake = 0.0f;
  a.gear_request = fw::gear_request_auto;
  a.source = fw::actuation_source::policy;
  return a;
}

}  // namespace

// ---------------------------------------------------------------- raw

ping_pong_result run_raw_ping_pong(const ping_pong_options& o) {
  const std::size_t total = o.warmup + o.round_trips;
  ping_pong_result r;
  r.rtt_us.reserve(o.round_trips);
  first_error err;
  // Opened here, before either thread runs, so that neither can send to a partner not yet bound.
  raw_socket a(o.interface, raw_pong_id, o.timeout);
  raw_socket b(o.interface, raw_ping_id, o.timeout);

  std::thread responder([&] {
    ::can_frame k{};
    for (std::size_t i = 0; i < total; ++i) {
      if (std::string e = b.receive(k); !e.empty()) return err.set("raw responder: " + e);
      k.can_id = raw_pong_id;  // the data goes back unchanged: the sequence number is the check
      if (std::string e = b.send(k); !e.empty()) return err.set("raw responder: " + e);
    }
  });

  clock::time_point measured_start{};
  for (std::size_t i = 0; i < total; ++i) {
    if (i == o.warmup) measured_start = clock::now();
    ::can_frame ping{};
    ping.can_id = raw_ping_id;
    ping.len = 8;
    const clock::time_point t0 = clock::now();
    put_u64(ping.data, i);
    if (std::string e = a.send(ping); !e.empty()) {
      err.set("raw requester: " + e);
      break;
    }
    ::can_frame pong{};
    if (std::string e = a.receive(pong); !e.empty()) {
      err.set("raw requester: " + e);
      break;
    }
    const bool matches = (pong.can_id & CAN_SFF_MASK) == raw_pong_id && get_u64(pong.data) == i;
    const clock::time_point t1 = clock::now();
    if (!matches) {
      ++r.mismatches;
      err.set("raw requester: the answer to round trip " + std::to_string(i) + " carries another number");
    }
    if (i >= o.warmup) r.rtt_us.push_back(micros(t1 - t0));
  }
  if (total > o.warmup) r.wall_seconds = std::chrono::duration<double>(clock::now() - measured_start).count();
  responder.join();
  r.error = err.get();
  return r;
}

// ---------------------------------------------------------------- project

ping_pong_result run_project_ping_pong(const ping_pong_options& o) {
  namespace asio = boost::asio;
  const std::size_t total = o.warmup + o.round_trips;
  ping_pong_result r;
  r.rtt_us.reserve(o.round_trips);
  first_error err;
  std::uint64_t ecu_e2e_errors = 0;
  std::uint64_t ecu_decode_errors = 0;
  std::latch ecu_ready(1);

  socketcan_options so;
  so.interface = o.interface;
  const auto timeout = std::chrono::duration_cast<std::chrono::microseconds>(o.timeout);

  // The "ECU": receive SENSOR_EGO, check its E2E, decode, answer ACTUATION with the same counter,
  // through the bus's lockstep calls (receive_for / send_now: one system call per frame, as the
  // raw loop; the event-loop path costs an epoll_wait more per receive, see docs/can-bench.md).
  std::thread ecu([&] {
    bool released = false;  // count_down exactly once, also when opening the bus throws
    try {
      asio::io_context io;
      socketcan_bus bus(io, so);
      const filter only_ego{fw::msg_id_sensor_ego, max_standard_id};
      bus.set_filters({&only_ego, 1});
      ecu_ready.count_down();  // bound and filtered: the host's first frame cannot be missed
      released = true;
      // The checked receive: id, length, E2E (max delta 1: a lost frame is an error here) and ranges.
      fw::message_rx rx{};
      fw::message_rx_init(&rx, 1);
      for (std::size_t handled = 0; handled < total; ++handled) {
        boost::system::error_code ec;
        const std::optional<fw::can_frame> request = bus.receive_message_for(timeout, ec);
        if (!request) {
          err.set("ECU: no SENSOR_EGO after " + std::to_string(handled) + " frames: " + ec.message());
          return;
        }
        fw::sensor_ego ego{};
        const fw::rx_result checked = fw::receive(&rx, *request, &ego);
        if (checked.verdict != fw::rx_verdict::accepted || !accepted(checked.e2e)) {
          (checked.verdict == fw::rx_verdict::bad_value ? ecu_decode_errors : ecu_e2e_errors)++;
          err.set("ECU: SENSOR_EGO " + refusal(checked) + " (" + fw::e2e_status_name(checked.e2e) +
                  ") at frame " + std::to_string(handled));
        }
        const std::uint8_t counter = fw::e2e_counter_of(*request);
        fw::actuation act = answer_to(ego);
        act.alive_counter = counter;  // ACTUATION answers step k with its counter
        fw::can_frame reply{};
        if (const fw::codec_status cs = fw::encode_actuation(act, &reply); cs != fw::codec_status::ok) {
          ++ecu_decode_errors;
          err.set(std::string("ECU: encode_actuation: ") + fw::codec_status_name(cs));
        }
        if (const boost::system::error_code sec = bus.send_now(reply)) {
          err.set("ECU: send failed: " + sec.message());
          return;
        }
      }
    } catch (const std::exception& e) {
      err.set(std::string("ECU: ") + e.what());
      if (!released) ecu_ready.count_down();
    }
  });

  try {
    ecu_ready.wait();
    asio::io_context io;
    socketcan_bus bus(io, so);
    const filter only_actuation{fw::msg_id_actuation, max_standard_id};
    bus.set_filters({&only_actuation, 1});
    fw::message_rx rx{};
    fw::message_rx_init(&rx, 1);
    clock::time_point measured_start = clock::now();
    for (std::size_t step = 0; step < total; ++step) {
      if (step == o.warmup) measured_start = clock::now();
      const clock::time_point t0 = clock::now();
      const auto counter = static_cast<std::uint8_t>(step % (fw::e2e_counter_max + 1u));  // step k mod 15
      fw::can_frame request{};
      if (const fw::codec_status cs = fw::encode_sensor_ego(ego_of_step(step, counter), &request);
          cs != fw::codec_status::ok) {
        ++r.decode_errors;
        err.set(std::string("host: encode_sensor_ego: ") + fw::codec_status_name(cs));
      }
      if (const boost::system::error_code ec = bus.send_now(request)) {
        err.set("host: send failed: " + ec.message());
        break;
      }
      boost::system::error_code ec;
      const std::optional<fw::can_frame> reply = bus.receive_message_for(timeout, ec);
      if (!reply) {
        err.set("host: no ACTUATION after " + std::to_string(step) + " round trips: " + ec.message());
        break;
      }
      fw::actuation act{};
      const fw::rx_result checked = fw::receive(&rx, *reply, &act);
      const clock::time_point t1 = clock::now();
      if (checked.verdict == fw::rx_verdict::bad_value) {
        ++r.decode_errors;
        err.set("host: ACTUATION " + refusal(checked));
      } else if (checked.verdict != fw::rx_verdict::accepted || !accepted(checked.e2e)) {
        ++r.e2e_errors;
        err.set("host: ACTUATION " + refusal(checked) + " (" + fw::e2e_status_name(checked.e2e) +
                ") at round trip " + std::to_string(step));
      } else if (act.alive_counter != counter) {
        ++r.mismatches;
        err.set("host: ACTUATION answers counter " + std::to_string(act.alive_counter) + ", expected " +
                std::to_string(counter));
      }
      if (step >= o.warmup) r.rtt_us.push_back(micros(t1 - t0));
    }
    if (total > o.warmup)
      r.wall_seconds = std::chrono::duration<double>(clock::now() - measured_start).count();
  } catch (const std::exception& e) {
    err.set(std::string("host: ") + e.what());
  }
  ecu.join();
  r.e2e_errors += ecu_e2e_errors;
  r.decode_errors += ecu_decode_errors;
  r.error = err.get();
  return r;
}

double codec_cost_us(std::size_t iterations) {
  fw::message_rx ecu_rx{};
  fw::message_rx host_rx{};
  fw::message_rx_init(&ecu_rx, 1);
  fw::message_rx_init(&host_rx, 1);
  unsigned sink = 0;  // consumed below so the optimiser cannot drop the work
  const clock::time_point t0 = clock::now();
  for (std::size_t step = 0; step < iterations; ++step) {
    const auto counter = static_cast<std::uint8_t>(step % (fw::e2e_counter_max + 1u));
    fw::can_frame request{};
    fw::encode_sensor_ego(ego_of_step(step, counter), &request);
    fw::sensor_ego ego{};
    sink += static_cast<unsigned>(fw::receive(&ecu_rx, request, &ego).verdict);
    fw::can_frame reply{};
    fw::encode_actuation(answer_to(ego), &reply);
    fw::actuation act{};
    sink += static_cast<unsigned>(fw::receive(&host_rx, reply, &act).verdict);
    sink += act.alive_counter;
  }
  const double us = micros(clock::now() - t0);
  volatile unsigned keep = sink;
  (void)keep;
  return iterations > 0 ? us / static_cast<double>(iterations) : 0.0;
}

// ---------------------------------------------------------------- statistics

void accumulate(ping_pong_result& total, const ping_pong_result& block) {
  total.rtt_us.insert(total.rtt_us.end(), block.rtt_us.begin(), block.rtt_us.end());
  total.wall_seconds += block.wall_seconds;
  total.e2e_errors += block.e2e_errors;
  total.decode_errors += block.decode_errors;
  total.mismatches += block.mismatches;
  if (total.error.empty()) total.error = block.error;
}

latency_summary summarize(std::vector<double> rtt_us, double wall_seconds) {
  latency_summary s;
  s.count = rtt_us.size();
  if (rtt_us.empty()) return s;
  std::sort(rtt_us.begin(), rtt_us.end());
  s.p50_us = base::nearest_rank(rtt_us, 0.50);
  s.p90_us = base::nearest_rank(rtt_us, 0.90);
  s.p99_us = base::nearest_rank(rtt_us, 0.99);
  s.min_us = rtt_us.front();
  s.max_us = rtt_us.back();
  s.mean_us = std::accumulate(rtt_us.begin(), rtt_us.end(), 0.0) / static_cast<double>(rtt_us.size());
  s.round_trips_per_s = wall_seconds > 0.0 ? static_cast<double>(rtt_us.size()) / wall_seconds : 0.0;
  return s;
}

}  // namespace cpsdrive::host::can::bench
