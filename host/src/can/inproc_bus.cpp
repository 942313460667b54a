// cpsdrive::host::can in-process bus (host/include/cpsdrive/host/can/inproc_bus.hpp).
#include "cpsdrive/host/can/inproc_bus.hpp"

#include <algorithm>
#include <boost/asio/error.hpp>
#include <boost/asio/post.hpp>
#include <cmath>
#include <stdexcept>
#include <tuple>

namespace cpsdrive::host::can {

namespace asio = boost::asio;

frame_bit_counts worst_case_frame_bits(const frame& f) noexcept {
  const std::uint32_t n = f.remote ? 0U : f.len;
  frame_bit_counts c{};
  if (!f.fd) {
    // Bits subject to stuffing: SOF .. CRC (34 standard / 54 extended plus the data); 13 more follow
    // (CRC delimiter, ACK slot and delimiter, EOF 7, interframe space 3).
    const std::uint32_t g = f.extended ? 54U : 34U;
    c.nominal_bits = g + 8 * n + 13 + (g + 8 * n - 1) / 4;
    return c;
  }
  // CAN FD. Arbitration phase: SOF, id (11, or 11 + SRR + IDE + 18), RRS, IDE, FDF, res, BRS.
  const std::uint32_t arbitration = f.extended ? 36U : 17U;
  const std::uint32_t crc_len = n <= 16 ? 17U : 21U;
  // Data phase: ESI, DLC, data with dynamic stuffing; then the stuff count (4) and the CRC with a
  // fixed stuff bit before every 4 bits.
  const std::uint32_t dynamic = 1 + 4 + 8 * n;
  const std::uint32_t data_phase =
      dynamic + (arbitration + dynamic - 1) / 4 - (arbitration - 1) / 4 + 4 + crc_len + (4 + crc_len + 3) / 4;
  const std::uint32_t arbitration_phase = arbitration + (arbitration - 1) / 4 + 13;  // + trailing fields
  if (f.brs) {
    c.nominal_bits = arbitration_phase;
    c.data_bits = data_phase;
  } else {
    c.nominal_bits = arbitration_phase + data_phase;
  }
  return c;
}

inproc_medium::inproc_medium(asio::io_context& io, inproc_config config) : io_(io), config_(config) {
  if (!(config_.bitrate_bps > 0.0) || !(config_.fd_data_bitrate_bps > 0.0) ||
      !std::isfinite(config_.bitrate_bps) || !std::isfinite(config_.fd_data_bitrate_bps)) {
    throw std::invalid_argument("inproc_medium: bit rates must be finite and > 0");
  }
  if (config_.rx_queue_frames == 0) throw std::invalid_argument("inproc_medium: rx_queue_frames must be > 0");
}

inproc_medium::~inproc_medium() {
  for (inproc_node* n : nodes_) n->medium_ = nullptr;
}

std::unique_ptr<inproc_node> inproc_medium::attach(std::string name) {
  std::unique_ptr<inproc_node> node(new inproc_node(*this, std::move(name)));
  nodes_.push_back(node.get());
  return node;
}

void inproc_medium::detach(inproc_node* node) {
  nodes_.erase(std::remove(nodes_.begin(), nodes_.end(), node), nodes_.end());
  for (pending& p : queue_) {
    if (p.sender == node) p.sender = nullptr;
  }
}

std::chrono::nanoseconds inproc_medium::frame_time(const frame& f) const {
  const frame_bit_counts b = worst_case_frame_bits(f);
  const double seconds = b.nominal_bits / config_.bitrate_bps + b.data_bits / config_.fd_data_bitrate_bps;
  return std::chrono::nanoseconds(static_cast<std::int64_t>(std::llround(seconds * 1e9)));
}

void inproc_medium::advance_to(std::chrono::nanoseconds t) {
  now_ = std::max(now_, t);
}

void inproc_medium::reset_load() {
  load_since_ = now_;
  busy_since_reset_ = std::chrono::nanoseconds{};
}

medium_stats inproc_medium::stats() const {
  medium_stats s = totals_;
  s.now = now_;
  const auto window = now_ - load_since_;
  s.load = window.count() > 0
               ? static_cast<double>(busy_since_reset_.count()) / static_cast<double>(window.count())
               : 0.0;
  return s;
}

void inproc_medium::enqueue(inproc_node* sender, const frame& f, send_handler done) {
  queue_.push_back(pending{sender, f, std::move(done), next_order_++});
  if (!arbitration_posted_) {
    arbitration_posted_ = true;
    asio::post(io_, [this] { arbitrate(); });
  }
}

// Everything queued before this handler ran was ready at the same bus time, so it arbitrates: the
// lowest identifier first (standard before extended at the same base id, as the IDE bit decides).
void inproc_medium::arbitrate() {
  arbitration_posted_ = false;
  std::vector<pending> batch;
  batch.swap(queue_);
  const auto key = [](const frame& f) {
    const std::uint32_t base = f.extended ? (f.id >> 18) : f.id;
    return std::tuple(base, f.extended ? 1 : 0, f.extended ? (f.id & 0x3FFFF) : 0U);
  };
  std::stable_sort(batch.begin(), batch.end(),
                   [&](const pending& a, const pending& b) { return key(a.f) < key(b.f); });
  for (pending& p : batch) {
    const frame_bit_counts bits = worst_case_frame_bits(p.f);
    const auto duration = frame_time(p.f);
    now_ += duration;
    totals_.frames += 1;
    totals_.bits += bits.nominal_bits + bits.data_bits;
    totals_.busy += duration;
    busy_since_reset_ += duration;
    frame on_wire = p.f;
    on_wire.timestamp = now_;
    for (inproc_node* n : nodes_) {
      if (n != p.sender || config_.receive_own) n->deliver(on_wire);
    }
    if (p.sender != nullptr) ++p.sender->stats_.sent;
    if (p.done) asio::post(io_, [done = std::move(p.done)] { done({}); });
  }
}

inproc_node::~inproc_node() {
  if (medium_ != nullptr) medium_->detach(this);
}

void inproc_node::async_send(const frame& f, send_handler h) {
  if (medium_ == nullptr) {
    ++stats_.tx_failed;
    if (h) h(make_error_code(bus_errc::closed));
    return;
  }
  if (frame_problem(f)) {
    ++stats_.malformed;
    ++stats_.tx_failed;
    asio::post(medium_->io_, [h = std::move(h)] {
      if (h) h(make_error_code(bus_errc::malformed_frame));
    });
    return;
  }
  medium_->enqueue(this, f, std::move(h));
}

void inproc_node::async_receive(receive_handler h) {
  if (medium_ == nullptr) {
    if (h) h(make_error_code(bus_errc::closed), frame{});
    return;
  }
  waiting_ = std::move(h);
  complete_receive();
}

void inproc_node::set_filters(std::span<const filter> filters) {
  filters_.assign(filters.begin(), filters.end());
}

void inproc_node::cancel() {
  if (!waiting_ || medium_ == nullptr) return;
  asio::post(medium_->io_, [h = std::move(waiting_)] { h(boost::asio::error::operation_aborted, frame{}); });
  waiting_ = nullptr;
}

void inproc_node::deliver(const frame& f) {
  if (!passes_any(filters_, f)) return;
  if (rx_.size() >= medium_->config_.rx_queue_frames) {
    ++stats_.rx_dropped;
    return;
  }
  rx_.push_back(f);
  complete_receive();
}

void inproc_node::complete_receive() {
  if (!waiting_ || rx_.empty()) return;
  frame f = rx_.front();
  rx_.pop_front();
  ++stats_.received;
  asio::post(medium_->io_, [h = std::move(waiting_), f] { h({}, f); });
  waiting_ = nullptr;
}

}  // namespace cpsdrive::host::can
