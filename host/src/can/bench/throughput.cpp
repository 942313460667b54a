// cpsdrive::host::can::bench sustained throughput (host/include/cpsdrive/host/can/bench/throughput.hpp).
#include "cpsdrive/host/can/bench/throughput.hpp"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <sys/socket.h>

#include <atomic>
#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <functional>
#include <latch>
#include <mutex>
#include <thread>
#include <vector>

#include "cpsdrive/host/can/socketcan_bus.hpp"

namespace cpsdrive::host::can::bench {

namespace {

using clock = std::chrono::steady_clock;

int receive_buffer_of(int fd) {
  int value = 0;
  socklen_t size = sizeof value;
  if (::getsockopt(fd, SOL_SOCKET, SO_RCVBUF, &value, &size) != 0) return -1;
  return value;
}

long read_rmem_max() {
  std::ifstream in("/proc/sys/net/core/rmem_max");
  long v = -1;
  if (!(in >> v)) return -1;
  return v;
}

}  // namespace

throughput_result run_throughput(const throughput_options& o) {
  namespace asio = boost::asio;
  throughput_result r;
  r.rcvbuf_requested = o.receive_buffer_bytes;
  r.rmem_max = read_rmem_max();
  std::mutex error_mutex;
  auto set_error = [&](std::string what) {
    const std::lock_guard lock(error_mutex);
    if (r.error.empty()) r.error = std::move(what);
  };
  std::latch receiver_ready(1);
  std::atomic<bool> sender_done{false};
  std::atomic<clock::rep> start_ticks{0};
  std::vector<std::uint8_t> seen(o.frames, 0);

  std::thread receiver([&] {
    bool released = false;
    try {
      asio::io_context io;
      socketcan_options so;
      so.interface = o.interface;
      so.receive_buffer_bytes = o.receive_buffer_bytes;
      socketcan_bus bus(io, so);
      const filter only_bench{throughput_id, max_standard_id};
      bus.set_filters({&only_bench, 1});
      // Linux stores twice the value set (half is bookkeeping); less than that means the plain
      // SO_RCVBUF was capped at net.core.rmem_max. Root (the UML guest runs as root) may lift the cap
      // with SO_RCVBUFFORCE: the point of the measurement is the bus, not a sysctl default.
      r.rcvbuf_effective = receive_buffer_of(bus.native_handle());
      if (o.receive_buffer_bytes > 0 && r.rcvbuf_effective < 2 * o.receive_buffer_bytes) {
        r.rcvbuf_capped = true;
        if (::setsockopt(bus.native_handle(), SOL_SOCKET, SO_RCVBUFFORCE, &o.receive_buffer_bytes,
                         sizeof o.receive_buffer_bytes) == 0) {
          r.rcvbuf_forced = true;
        }
      }
      r.rcvbuf_final = receive_buffer_of(bus.native_handle());
      receiver_ready.count_down();
      released = true;

      std::uint64_t expected = 0;
      clock::time_point last_rx{};
      std::size_t received_at_last_tick = 0;
      asio::steady_timer watchdog(io);
      // Periodic, not per frame: the sender may be done while frames are lost, and then nothing else
      // would end the receive.
      std::function<void()> arm = [&] {
        watchdog.expires_after(o.idle_timeout);
        watchdog.async_wait([&](const boost::system::error_code& ec) {
          if (ec) return;
          if (sender_done.load() && r.received == received_at_last_tick) {
            bus.cancel();
            return;
          }
          received_at_last_tick = r.received;
          arm();
        });
      };
      arm();
      std::function<void()> receive = [&] {
        bus.async_receive([&](const boost::system::error_code& ec, const frame& f) {
          if (ec) {
            if (ec != asio::error::operation_aborted) set_error("receiver: " + ec.message());
            watchdog.cancel();
            return;
          }
          last_rx = clock::now();
          ++r.received;
          std::uint32_t seq = 0;
          std::memcpy(&seq, f.data.data(), sizeof seq);  // little-endian on every host we run on
          if (seq != expected) ++r.out_of_order;
          expected = static_cast<std::uint64_t>(seq) + 1;
          if (seq < seen.size()) {
            if (seen[seq] != 0) ++r.duplicates;
            seen[seq] = 1;
          }
          if (r.received >= o.frames) {
            watchdog.cancel();
            return;
          }
          receive();
        });
      };
      receive();
      io.run();
      const bus_stats st = bus.stats();
      r.rx_dropped = st.rx_dropped;
      const clock::time_point start{clock::duration(start_ticks.load())};
      r.seconds = std::chrono::duration<double>(last_rx - start).count();
    } catch (const std::exception& e) {
      set_error(std::string("receiver: ") + e.what());
      if (!released) receiver_ready.count_down();
    }
  });

  try {
    receiver_ready.wait();
    asio::io_context io;
    socketcan_options so;
    so.interface = o.interface;
    socketcan_bus bus(io, so);
    // This socket only sends: an empty kernel filter list accepts nothing (socketcan_bus's empty list
    // means everything), so no frame queues up unread on it.
    if (::setsockopt(bus.native_handle(), SOL_CAN_RAW, CAN_RAW_FILTER, nullptr, 0) != 0)
      set_error(std::string("sender: CAN_RAW_FILTER: ") + std::strerror(errno));
    std::uint32_t next = 0;
    std::function<void()> send_next = [&] {
      frame f{};
      f.id = throughput_id;
      f.len = 8;
      std::memcpy(f.data.data(), &next, sizeof next);
      const std::uint32_t check = ~next;
      std::memcpy(f.data.data() + 4, &check, sizeof check);
      bus.async_send(f, [&](const boost::system::error_code& ec) {
        if (ec) {
          set_error("sender: frame " + std::to_string(next) + ": " + ec.message());
          return;
        }
        ++r.sent;
        if (++next < o.frames) send_next();
      });
    };
    start_ticks.store(clock::now().time_since_epoch().count());
    if (o.frames > 0) send_next();
    io.run();
    r.send_seconds =
        std::chrono::duration<double>(clock::now() - clock::time_point(clock::duration(start_ticks.load())))
            .count();
    const bus_stats st = bus.stats();
    r.tx_retries = st.tx_retries;
    r.tx_failed = st.tx_failed;
  } catch (const std::exception& e) {
    set_error(std::string("sender: ") + e.what());
  }
  sender_done.store(true);
  receiver.join();
  for (std::uint8_t s : seen) r.missing += s == 0 ? 1u : 0u;
  r.frames_per_s = r.seconds > 0.0 ? static_cast<double>(r.received) / r.seconds : 0.0;
  r.send_frames_per_s = r.send_seconds > 0.0 ? static_cast<double>(r.sent) / r.send_seconds : 0.0;
  return r;
}

}  // namespace cpsdrive::host::can::bench
