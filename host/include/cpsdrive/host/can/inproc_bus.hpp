// cpsdrive::host::can in-process bus: the same interface as SocketCAN (bus.hpp), inside one process
// and deterministic. Nodes attach to an inproc_medium (the wire). The medium keeps bus time: frames
// are serialised one after another at the configured bit rate (frame length from frame_bits(), bit
// stuffing included), frames queued at the same moment arbitrate by identifier (the lowest wins, as on
// a real bus), every other node whose filters pass a frame receives it stamped with the bus time its
// last bit left the wire. Bus time only moves by transmissions and by advance_to() (idle time, e.g. the
// rest of a 20 ms control step), so the bus load of a frame set is exact and repeatable.
// Part of host/. See docs/can-bus.md.
#pragma once

#include <boost/asio/io_context.hpp>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cpsdrive/host/can/bus.hpp"

namespace cpsdrive::host::can {

struct inproc_config {
  double bitrate_bps = 500'000.0;            // nominal (arbitration) bit rate, > 0
  double fd_data_bitrate_bps = 2'000'000.0;  // CAN FD data phase when the frame sets BRS, > 0
  std::size_t rx_queue_frames = 256;         // per node; beyond it frames are dropped and counted
  bool receive_own = false;                  // a node also receives its own frames (CAN_RAW_RECV_OWN_MSGS)
};

struct medium_stats {
  std::uint64_t frames = 0;
  std::uint64_t bits = 0;           // on the wire, stuffing and interframe space included
  std::chrono::nanoseconds busy{};  // time the wire carried frames
  std::chrono::nanoseconds now{};   // bus time
  // busy / (now - since), since = the last reset_load(): the bus load over that window.
  double load = 0.0;
};

class inproc_node;

class inproc_medium {
 public:
  inproc_medium(boost::asio::io_context& io, inproc_config config = {});
  inproc_medium(const inproc_medium&) = delete;
  inproc_medium& operator=(const inproc_medium&) = delete;
  ~inproc_medium();

  // A new node on this wire (the medium must outlive it).
  std::unique_ptr<inproc_node> attach(std::string name);

  std::chrono::nanoseconds now() const { return now_; }
  // Lets idle time pass up to t (never backwards; a transmission still in progress finishes first).
  void advance_to(std::chrono::nanoseconds t);
  // Starts a new load window at the current bus time.
  void reset_load();
  medium_stats stats() const;
  const inproc_config& config() const { return config_; }
  // Wire time of one frame at this medium's bit rates.
  std::chrono::nanoseconds frame_time(const frame& f) const;

 private:
  friend class inproc_node;
  struct pending {
    inproc_node* sender;
    frame f;
    send_handler done;
    std::uint64_t order;  // ties (same id) keep their queueing order
  };
  void enqueue(inproc_node* sender, const frame& f, send_handler done);
  void arbitrate();  // runs on the io_context: sends everything queued, lowest id first
  void detach(inproc_node* node);

  boost::asio::io_context& io_;
  inproc_config config_;
  std::vector<inproc_node*> nodes_;
  std::vector<pending> queue_;
  bool arbitration_posted_ = false;
  std::uint64_t next_order_ = 0;
  std::chrono::nanoseconds now_{};
  std::chrono::nanoseconds load_since_{};
  std::chrono::nanoseconds busy_since_reset_{};
  medium_stats totals_{};
};

class inproc_node final : public bus {
 public:
  ~inproc_node() override;
  std::string_view name() const override { return name_; }
  void async_send(const frame& f, send_handler h) override;
  void async_receive(receive_handler h) override;
  void set_filters(std::span<const filter> filters) override;
  void cancel() override;
  bus_stats stats() const override { return stats_; }
  std::size_t queued() const { return rx_.size(); }

 private:
  friend class inproc_medium;
  inproc_node(inproc_medium& medium, std::string name) : medium_(&medium), name_(std::move(name)) {}
  void deliver(const frame& f);
  void complete_receive();

  inproc_medium* medium_;
  std::string name_;
  std::vector<filter> filters_;
  std::deque<frame> rx_;
  receive_handler waiting_;
  bus_stats stats_{};
};

// Bits on the wire of a frame, interframe space (3 bits) included, with the worst-case bit stuffing of
// its kind: classic standard 8n + 47 + floor((34 + 8n - 1) / 4), classic extended 8n + 67 +
// floor((54 + 8n - 1) / 4) (Davis et al. 2007; can-utils' canbusload uses the same); CAN FD: the
// arbitration phase at the nominal rate and the data phase (data, CRC-17/21 with its fixed stuff bits)
// at the data rate when BRS is set. Returns {nominal-rate bits, data-rate bits}.
struct frame_bit_counts {
  std::uint32_t nominal_bits = 0;
  std::uint32_t data_bits = 0;
};
frame_bit_counts worst_case_frame_bits(const frame& f) noexcept;

}  // namespace cpsdrive::host::can
