// cpsdrive::board the accelerator model: ap_ctrl_hs control block, BRAM windows, AXI master, and the
// hls kernel behind them (ddqn_accel_model.hpp).
#include "cpsdrive/board/ddqn_accel_model.hpp"

#include <algorithm>

#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/fw/drivers/xddqn_top_hw.h"
#include "cpsdrive/hls/ddqn_execute.hpp"
#include "cpsdrive/hls/ddqn_top.hpp"
#include "cpsdrive/hls_tools/fpga_estimate.hpp"

namespace cpsdrive::board {
namespace {
using C = hls::top_config;
constexpr unsigned n_in = hls::top_n_in;
constexpr unsigned n_actions = hls::top_n_actions;
constexpr unsigned max_batch = hls::top_max_batch;
constexpr unsigned image_words = hls::top_image_words;
static_assert(n_actions == fw::xddqn_q_out_words, "q_out memory size differs from the kernel's action count");
static_assert(C::in_t::width == 16 && C::in_t::width - C::in_t::iwidth == int(fw::xddqn_in_frac_bits),
              "the state BRAM layout assumes in_t = fixed<16,6>");

std::uint32_t le_read(const std::uint8_t* p, unsigned bytes) {
  std::uint32_t v = 0;
  for (unsigned i = 0; i < bytes; ++i) v |= std::uint32_t{p[i]} << (8 * i);
  return v;
}
}  // namespace

// ---------------------------------------------------------------- BRAM window
std::uint32_t bram_window::read(std::uint32_t offset, unsigned bytes) {
  return le_read(data_.data() + offset, bytes);
}
void bram_window::write(std::uint32_t offset, std::uint32_t value, unsigned bytes) {
  for (unsigned i = 0; i < bytes; ++i) data_[offset + i] = static_cast<std::uint8_t>(value >> (8 * i));
}

// ---------------------------------------------------------------- the kernel's state and buffers
struct ddqn_accel_model::kernel {
  hls::ddqn_core<C> core{};
  C::in_t state[max_batch][n_in]{};
  C::in_t next_state[max_batch][n_in]{};
  std::uint32_t action[max_batch]{};
  C::reward_t reward[max_batch]{};
  std::uint8_t done[max_batch]{};
  std::uint8_t expert[max_batch]{};
  std::int32_t image[image_words]{};
  C::q_t q[n_actions]{};
  std::uint32_t action_out = 0, used = 0, status = 0;
  C::loss_t loss{}, margin_loss{};
};

ddqn_accel_model::ddqn_accel_model(board_bus& master) : master_(master), k_(std::make_unique<kernel>()) {
  brams_[state] = std::make_unique<bram_window>("ddqn_accel.state", max_batch * n_in * 2);
  brams_[next_state] = std::make_unique<bram_window>("ddqn_accel.next_state", max_batch * n_in * 2);
  brams_[action] = std::make_unique<bram_window>("ddqn_accel.action", max_batch * 4);
  brams_[reward] = std::make_unique<bram_window>("ddqn_accel.reward", max_batch * 4);
  brams_[done] = std::make_unique<bram_window>("ddqn_accel.done", max_batch);
  brams_[expert] = std::make_unique<bram_window>("ddqn_accel.expert", max_batch);
}

ddqn_accel_model::~ddqn_accel_model() = default;

void ddqn_accel_model::map_on(board_bus& bus) {
  bus.map(fw::board::accel_ctrl_base, fw::board::accel_ctrl_window, *this);
  for (unsigned p = 0; p < n_ports; ++p) {
    bus.map(fw::board::accel_bram_base + p * fw::board::accel_bram_stride, brams_[p]->size(), *brams_[p]);
  }
}

cycles ddqn_accel_model::latency(std::uint32_t op, std::uint32_t batch_size, std::uint32_t image_words_arg) {
  using est = hls::fpga_estimate<C>;
  std::uint64_t accel_cycles = 0;
  switch (op) {
    case hls::DDQN_OP_INFER:
      accel_cycles = est::inference_cycles();
      break;
    case hls::DDQN_OP_TRAIN:
      accel_cycles = est::train_step_cycles(std::clamp<std::uint32_t>(batch_size, 1, max_batch));
      break;
    case hls::DDQN_OP_SOFT_UPDATE:
    case hls::DDQN_OP_SYNC_TARGET:
      accel_cycles = est::soft_update_cycles();
      break;
    case hls::DDQN_OP_LOAD_WEIGHTS:
    case hls::DDQN_OP_STORE_WEIGHTS:
      // One AXI beat per image word (a burst), then a pass over the parameters.
      accel_cycles = hls::fpga_target::call_overhead + std::min(image_words_arg, image_words) +
                     est::parameter_pass_cycles();
      break;
    default:
      accel_cycles = hls::fpga_target::call_overhead;  // the core rejects the op code at once
  }
  return (accel_cycles * fw::board::cpu_hz + fw::board::accel_hz - 1) / fw::board::accel_hz;
}

void ddqn_accel_model::reset() {
  k_ = std::make_unique<kernel>();  // the BRAM holding the network is cleared by the board's reset
  words_.fill(0);
  running_ = done_ = ready_ = auto_restart_ = start_pending_ = false;
  gie_ = ier_ = isr_ = 0;
  action_out_ = status_out_ = used_out_ = 0;
  loss_out_ = margin_loss_out_ = 0;
  action_vld_ = status_vld_ = loss_vld_ = margin_vld_ = used_vld_ = false;
  q_out_.fill(0);
  done_at_ = never;
  update_irq();
}

std::uint32_t ddqn_accel_model::read(std::uint32_t offset, unsigned bytes) {
  (void)bytes;  // AXI-lite: 32-bit registers; narrower reads see the low bits of the word
  using namespace fw;
  if (offset >= xddqn_q_out_base && offset <= xddqn_q_out_high) {
    const std::uint32_t i = (offset - xddqn_q_out_base) / 4;
    return i < q_out_.size() ? q_out_[i] : 0;
  }
  auto take = [](bool& flag) {
    const bool was = flag;
    flag = false;  // clear on read
    return was ? 1u : 0u;
  };
  switch (offset) {
    case xddqn_ctrl: {
      std::uint32_t v = 0;
      if (running_ || start_pending_) v |= xddqn_ctrl_ap_start;
      if (done_) v |= xddqn_ctrl_ap_done;
      if (!running_) v |= xddqn_ctrl_ap_idle;
      if (ready_) v |= xddqn_ctrl_ap_ready;
      if (auto_restart_) v |= xddqn_ctrl_auto_restart;
      if (irq_.level()) v |= xddqn_ctrl_interrupt;
      done_ = ready_ = false;
      return v;
    }
    case xddqn_gie:
      return gie_;
    case xddqn_ier:
      return ier_;
    case xddqn_isr:
      return isr_;
    case xddqn_action_out:
      return action_out_;
    case xddqn_action_out_ctrl:
      return take(action_vld_);
    case xddqn_status_out:
      return status_out_;
    case xddqn_status_out_ctrl:
      return take(status_vld_);
    case xddqn_loss_out_lo:
      return static_cast<std::uint32_t>(loss_out_);
    case xddqn_loss_out_hi:
      return static_cast<std::uint32_t>(loss_out_ >> 32) & 0xFFu;
    case xddqn_loss_out_ctrl:
      return take(loss_vld_);
    case xddqn_margin_loss_out_lo:
      return static_cast<std::uint32_t>(margin_loss_out_);
    case xddqn_margin_loss_out_hi:
      return static_cast<std::uint32_t>(margin_loss_out_ >> 32) & 0xFFu;
    case xddqn_margin_loss_out_ctrl:
      return take(margin_vld_);
    case xddqn_used_out:
      return used_out_;
    case xddqn_used_out_ctrl:
      return take(used_vld_);
    default:
      if (offset >= xddqn_op && offset < xddqn_action_out && offset % 8 == 0) return words_[offset / 4];
      return 0;  // reserved
  }
}

void ddqn_accel_model::write(std::uint32_t offset, std::uint32_t value, unsigned bytes) {
  (void)bytes;
  using namespace fw;
  switch (offset) {
    case xddqn_ctrl:
      auto_restart_ = (value & xddqn_ctrl_auto_restart) != 0;
      if ((value & xddqn_ctrl_ap_start) && !running_) start();
      break;
    case xddqn_gie:
      gie_ = value & 1u;
      break;
    case xddqn_ier:
      ier_ = value & 3u;
      break;
    case xddqn_isr:
      isr_ ^= value & 3u;  // toggle on write
      break;
    default:
      if (offset >= xddqn_op && offset < xddqn_action_out && offset % 8 == 0) words_[offset / 4] = value;
      break;  // outputs and reserved words ignore writes
  }
  update_irq();
}

void ddqn_accel_model::start() {
  using namespace fw;
  const std::uint32_t op = words_[xddqn_op / 4];
  const std::uint32_t batch = words_[xddqn_batch_size / 4];
  const std::uint32_t addr = words_[xddqn_weight_image / 4];
  const std::uint32_t words = words_[xddqn_weight_words / 4];
  kernel& k = *k_;
  // The kernel reads its BRAM ports and scalar registers when it starts.
  const std::uint8_t* s = brams_[state]->data();
  const std::uint8_t* ns = brams_[next_state]->data();
  for (unsigned b = 0; b < max_batch; ++b) {
    for (unsigned i = 0; i < n_in; ++i) {
      const unsigned at = 2 * (b * n_in + i);
      k.state[b][i] = hls::from_raw_bits<C::in_t>(static_cast<std::int16_t>(le_read(s + at, 2)));
      k.next_state[b][i] = hls::from_raw_bits<C::in_t>(static_cast<std::int16_t>(le_read(ns + at, 2)));
    }
    k.action[b] = le_read(brams_[action]->data() + 4 * b, 4);
    k.reward[b] = hls::from_raw_bits<C::reward_t>(
        static_cast<std::int32_t>(le_read(brams_[reward]->data() + 4 * b, 4)));
    k.done[b] = brams_[done]->data()[b];
    k.expert[b] = brams_[expert]->data()[b];
  }
  if (op == hls::DDQN_OP_LOAD_WEIGHTS) {
    // The AXI master reads the image from the bus (flash or RAM); the kernel checks its length.
    const std::uint32_t n = std::min(words, image_words);
    for (std::uint32_t w = 0; w < n; ++w) {
      std::uint32_t v = 0;
      if (!master_.read(addr + 4 * w, 4, &v)) ++master_errors_;
      k.image[w] = static_cast<std::int32_t>(v);
    }
  }
  const hls::ddqn_call<C> call{
      op,
      batch,
      hls::from_raw_bits<C::hyper_t>(static_cast<std::int32_t>(words_[xddqn_lr / 4])),
      hls::from_raw_bits<C::hyper_t>(static_cast<std::int32_t>(words_[xddqn_momentum / 4])),
      hls::from_raw_bits<C::hyper_t>(static_cast<std::int32_t>(words_[xddqn_gamma / 4])),
      hls::from_raw_bits<C::hyper_t>(static_cast<std::int32_t>(words_[xddqn_phi / 4])),
      hls::from_raw_bits<C::hyper_t>(static_cast<std::int32_t>(words_[xddqn_margin / 4])),
      hls::from_raw_bits<C::hyper_t>(static_cast<std::int32_t>(words_[xddqn_margin_weight / 4]))};
  k.status = hls::ddqn_execute<C>(k.core, call, k.state, k.next_state, k.action, k.reward, k.done, k.expert,
                                  k.image, words, k.q, &k.action_out, &k.loss, &k.margin_loss, &k.used);
  if (op == hls::DDQN_OP_STORE_WEIGHTS && k.status == hls::DDQN_ST_OK) {
    for (std::uint32_t w = 0; w < image_words; ++w) {
      if (!master_.write(addr + 4 * w, static_cast<std::uint32_t>(k.image[w]), 4)) ++master_errors_;
    }
  }
  run_op_ = op;
  running_ = true;
  ++runs_started_;
  done_at_ = stalled_ ? never : now_ + latency(op, batch, words);
}

void ddqn_accel_model::complete() {
  const kernel& k = *k_;
  running_ = false;
  done_at_ = never;
  ++runs_completed_;
  // Outputs appear at ap_done; an operation that does not produce an output leaves it as it was.
  status_out_ = k.status;
  status_vld_ = true;
  if (run_op_ == hls::DDQN_OP_INFER) {
    action_out_ = k.action_out;
    action_vld_ = true;
    for (unsigned a = 0; a < n_actions; ++a) {
      q_out_[a] = static_cast<std::uint32_t>(hls::to_raw_bits(k.q[a]));
    }
  }
  if (run_op_ == hls::DDQN_OP_TRAIN) {
    loss_out_ = static_cast<std::uint64_t>(hls::to_raw_bits(k.loss)) & 0xFFFFFFFFFFull;
    margin_loss_out_ = static_cast<std::uint64_t>(hls::to_raw_bits(k.margin_loss)) & 0xFFFFFFFFFFull;
    used_out_ = k.used;
    loss_vld_ = margin_vld_ = used_vld_ = true;
  }
  done_ = ready_ = true;
  isr_ |= ier_ & (fw::xddqn_irq_ap_done | fw::xddqn_irq_ap_ready);
  update_irq();
  if (auto_restart_) start();
}

void ddqn_accel_model::advance_to(cycles now) {
  now_ = now;
  while (running_ && done_at_ <= now_) {
    const cycles t = done_at_;
    const cycles saved = now_;
    now_ = t;  // a restarted run counts its latency from the completion, not from this access
    complete();
    now_ = saved;
  }
}

cycles ddqn_accel_model::next_event() const {
  return running_ ? done_at_ : never;
}

void ddqn_accel_model::update_irq() {
  irq_.set(gie_ != 0 && (isr_ & ier_) != 0);
}

}  // namespace cpsdrive::board
