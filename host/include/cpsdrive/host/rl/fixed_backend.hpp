// cpsdrive::host::rl the fixed-point back end of q_backend: the hls kernel in C-simulation, trained
// through the accelerator's own operations (hls::ddqn_execute: the body of ddqn_top, with this back
// end's network state in place of the FPGA's BRAM), so a network trained here is what the FPGA would
// have computed, bit for bit, from the same batches.
//
// What the kernel fixes (so train() refuses other options with std::invalid_argument, naming them):
// Double DQN only, the loss chosen at synthesis (C::huber_loss), SGD with momentum (the momentum is this
// back end's configuration, the learning rate comes per step), no gradient clipping, no importance
// weights, one discount per batch (the kernel's scalar gamma), at most C::max_batch transitions, the
// large-margin loss's margin and margin_weight in the kernel's hyper_t range [0, 2) (DQfD's J_E on the
// batch's expert transitions runs in the kernel's TRAIN operation; report.margin_loss is the kernel's).
// Inputs, rewards and hyperparameters are quantized to the kernel's types on the way in (states: NaN
// 0, +-inf saturated, as golden::quantize_state defines).
//
// The report's loss is the kernel's; per-transition TD errors and the mean Q of the taken actions,
// which the kernel does not return, come from the same kernel functions run on the state before the
// step (diagnostics, on by default; off saves three forward passes per transition), and so does each
// transition's large-margin term J_E (margin_terms()).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "cpsdrive/golden/fixed_bridge.hpp"
#include "cpsdrive/hls/ddqn_execute.hpp"
#include "cpsdrive/hls/qnet_config.hpp"
#include "cpsdrive/host/rl/byte_io.hpp"
#include "cpsdrive/host/rl/q_backend.hpp"
#include "cpsdrive/host/rl/weight_image_io.hpp"

namespace cpsdrive::host::rl {

struct fixed_backend_config {
  float momentum = 0.9f;    // SGD momentum mu of the kernel's optimizer
  std::uint64_t seed = 0;   // initial weights: the float MLP's initialisation, converted (see below)
  bool diagnostics = true;  // per-transition TD errors and mean Q(s, a) in the report
};

template <class C = hls::qnet_default_config>
class fixed_backend final : public q_backend {
 public:
  using in_t = typename C::in_t;
  using q_t = typename C::q_t;
  using hyper_t = typename C::hyper_t;
  static constexpr unsigned n_in = C::dims[0];
  static constexpr unsigned n_out = C::dims[C::n_layers];

  // Starts from the float back end's initialisation for the same seed (PyTorch-like uniform), converted
  // to the kernel's weights through a weight image and loaded by the kernel's LOAD_WEIGHTS operation, so
  // float and fixed runs of one seed start from the same network (up to the conversion error).
  explicit fixed_backend(const fixed_backend_config& c = {}) : config_(c) {
    mlp<float> init(kernel_dims<C>());
    init.init(c.seed);
    load_weight_image(weight_image_from<C>(init, &conversion_));
  }

  std::size_t n_inputs() const override { return n_in; }
  std::size_t n_actions() const override { return n_out; }

  // The conversion error of the initial weights (or of the last load_float_network()).
  const weight_conversion_report& conversion() const { return conversion_; }

  // Loads a weight image through the kernel (target = online, momentum cleared); throws
  // std::runtime_error with the kernel's reason for an image it refuses.
  void load_weight_image(const std::vector<std::int32_t>& words) {
    check_weight_image_words<C>(words, "fixed back end");
    image_.assign(words.begin(), words.end());
    run(hls::DDQN_OP_LOAD_WEIGHTS, 0, 0.0f, 0.0f);
  }
  void load_float_network(const mlp<float>& net) {
    load_weight_image(weight_image_from<C>(net, &conversion_));
  }
  // The online network as the accelerator's weight image (the kernel's STORE_WEIGHTS operation).
  std::vector<std::int32_t> weight_image() {
    image_.assign(hls::weight_image_words<C>(), 0);
    run(hls::DDQN_OP_STORE_WEIGHTS, 0, 0.0f, 0.0f);
    return std::vector<std::int32_t>(image_.begin(), image_.end());
  }

  // Q-values through the kernel's INFER operation, one state per call (as the firmware runs it).
  void q_values(const matrix_f& states, matrix_f& q) override {
    require_inputs(states.rows());
    q.resize(n_out, states.cols());
    for (Eigen::Index j = 0; j < states.cols(); ++j) {
      golden::quantize_state<C>(states.col(j).data(), buf_.state[0]);
      run(hls::DDQN_OP_INFER, 1, 0.0f, 0.0f);
      for (unsigned k = 0; k < n_out; ++k) q(k, j) = static_cast<float>(q_out_[k].to_double());
    }
  }

  using q_backend::train;
  void train(const transition_batch& b, const train_options& o, train_report& report) override {
    const std::size_t n = b.size();
    check_options(b, o);
    require_inputs(b.states.rows());
    const float gamma = b.discounts[0];
    for (std::size_t k = 0; k < n; ++k) {
      const auto j = static_cast<Eigen::Index>(k);
      golden::quantize_state<C>(b.states.col(j).data(), buf_.state[k]);
      golden::quantize_state<C>(b.next_states.col(j).data(), buf_.next_state[k]);
      buf_.action[k] = b.actions[k];
      buf_.reward[k] = static_cast<double>(b.rewards[j]);
      buf_.done[k] = b.dones[j] != 0.0f ? 1 : 0;
      buf_.expert[k] = !b.expert.empty() && b.expert[k] != 0 ? 1 : 0;
    }
    margin_ = hyper_t(static_cast<double>(o.margin));
    margin_weight_ = hyper_t(static_cast<double>(o.margin_weight));
    report.td_errors.clear();
    report.mean_abs_td = 0;
    report.mean_q_taken = 0;
    margin_terms_.clear();
    if (config_.diagnostics) diagnose(n, hyper_t(static_cast<double>(gamma)), report);
    const std::uint32_t status =
        run(hls::DDQN_OP_TRAIN, static_cast<std::uint32_t>(n), o.learning_rate, gamma);
    report.loss = static_cast<float>(loss_out_.to_double());
    report.margin_loss = static_cast<float>(margin_loss_out_.to_double());
    (void)status;
  }

  // J_E = max_a [Q(s, a) + l(a_E, a)] - Q(s, a_E) of each transition of the last train() before the
  // step, unweighted (0 for transitions that are no demonstration or have an out-of-range action);
  // empty when diagnostics are off. The kernel's own function on the kernel's Q-values.
  const std::vector<float>& margin_terms() const { return margin_terms_; }

  // tau = 1: the kernel's SYNC_TARGET; otherwise SOFT_UPDATE with the kernel's phi = 1 - tau (its phi
  // weighs the target).
  void update_target(float tau) override {
    if (!(tau > 0.0f && tau <= 1.0f))
      throw std::invalid_argument("fixed back end: update_target: tau must be in (0, 1]");
    if (tau == 1.0f) {
      run(hls::DDQN_OP_SYNC_TARGET, 0, 0.0f, 0.0f);
    } else {
      phi_ = hyper_t(1.0 - static_cast<double>(tau));
      run(hls::DDQN_OP_SOFT_UPDATE, 0, 0.0f, 0.0f);
    }
  }

  // The whole accelerator state: online and target master weights and the momentum, raw bits (the
  // 16-bit forward copies are always the masters rounded, so they are rebuilt on load).
  std::string serialize() const override {
    byte_writer w(state_tag, state_version);
    w.put(static_cast<std::uint32_t>(hls::qnet_dims<C>::layout_signature()));
    w.put(static_cast<std::uint32_t>(hls::qnet_dims<C>::n_params()));
    auto put = [&w](const auto& x) { w.put(static_cast<std::int64_t>(hls::to_raw_bits(x))); };
    hls::for_each_param(core_.online_master, put);
    hls::for_each_param(core_.target_master, put);
    hls::for_each_param(core_.velocity, put);
    return w.finish();
  }
  // Refuses (std::runtime_error naming the problem) anything but a state of this network; the back
  // end is unchanged then.
  void deserialize(const std::string& bytes) override {
    byte_reader r(bytes, state_tag, state_version, "fixed back end state");
    r.expect(r.get<std::uint32_t>("layout") == hls::qnet_dims<C>::layout_signature(),
             "a state of another network layout");
    r.expect(r.get<std::uint32_t>("parameter count") == hls::qnet_dims<C>::n_params(),
             "a state of another parameter count");
    hls::ddqn_core<C> next = core_;
    auto get = [&r](auto& x) {
      using T = std::remove_reference_t<decltype(x)>;
      const auto raw = r.get<std::int64_t>("weights");
      x = hls::from_raw_bits<T>(raw);
      r.expect(hls::to_raw_bits(x) == raw, "a word does not fit its fixed-point type");
    };
    hls::for_each_param(next.online_master, get);
    hls::for_each_param(next.target_master, get);
    hls::for_each_param(next.velocity, get);
    r.finish();
    hls::ddqn_round_masters(next);
    core_ = next;
  }

 private:
  static constexpr const char* state_tag = "fixedbe";
  static constexpr std::uint32_t state_version = 1;

  void require_inputs(Eigen::Index rows) const {
    if (rows != static_cast<Eigen::Index>(n_in))
      throw std::invalid_argument("fixed back end: states have " + std::to_string(rows) +
                                  " features, the kernel takes " + std::to_string(n_in));
  }

  void check_options(const transition_batch& b, const train_options& o) const {
    const std::string who = "fixed back end: ";
    if (b.size() == 0 || b.size() > C::max_batch)
      throw std::invalid_argument(who + "batch of " + std::to_string(b.size()) + ", the kernel takes 1.." +
                                  std::to_string(C::max_batch));
    if (o.target != td_target::double_dqn)
      throw std::invalid_argument(who + "the kernel computes Double DQN targets only");
    if ((o.loss == td_loss::huber) != C::huber_loss)
      throw std::invalid_argument(who + "the kernel's loss is fixed at synthesis (" +
                                  (C::huber_loss ? "Huber" : "squared error") + ")");
    if (o.max_grad_norm != 0.0f) throw std::invalid_argument(who + "the kernel does not clip gradients");
    if (b.weights.size() != 0) throw std::invalid_argument(who + "the kernel takes no importance weights");
    for (Eigen::Index j = 1; j < b.discounts.size(); ++j) {
      if (b.discounts[j] != b.discounts[0])
        throw std::invalid_argument(who + "the kernel takes one discount per batch; this batch mixes them");
    }
    // The kernel's registers are hyper_t, [-2, 2); a negative margin or weight would turn the loss
    // around, and a value of 2 or more would saturate silently.
    const auto in_hyper_range = [](float v) { return v >= 0.0f && v < 2.0f; };
    if (!in_hyper_range(o.margin))
      throw std::invalid_argument(who + "margin " + std::to_string(o.margin) +
                                  " is outside the kernel's hyper_t range [0, 2)");
    if (!in_hyper_range(o.margin_weight))
      throw std::invalid_argument(who + "margin_weight " + std::to_string(o.margin_weight) +
                                  " is outside the kernel's hyper_t range [0, 2)");
    if (!b.expert.empty() && b.expert.size() != b.size())
      throw std::invalid_argument(who + "expert flags for " + std::to_string(b.expert.size()) +
                                  " transitions in a batch of " + std::to_string(b.size()));
  }

  // Q(s, a) - y per transition, the mean Q(s, a) and each J_E, from the network before the step.
  void diagnose(std::size_t n, const hyper_t& gamma, train_report& report) {
    double sum_abs = 0, sum_q = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (buf_.action[k] >= n_out) {
        report.td_errors.push_back(0.0f);
        margin_terms_.push_back(0.0f);
        continue;
      }
      q_t q[n_out];
      (void)hls::qnet_infer<C>(core_.online, buf_.state[k], q);
      typename C::loss_t j_e = typename C::loss_t(0);
      if (buf_.expert[k] != 0) (void)hls::large_margin_argmax<C>(q, buf_.action[k], q_t(margin_), j_e);
      margin_terms_.push_back(static_cast<float>(j_e.to_double()));
      const q_t y = hls::ddqn_target<C>(core_.online, core_.target, buf_.next_state[k], buf_.reward[k],
                                        buf_.done[k] != 0, gamma);
      const double e = q[buf_.action[k]].to_double() - y.to_double();
      report.td_errors.push_back(static_cast<float>(e));
      sum_abs += std::fabs(e);
      sum_q += q[buf_.action[k]].to_double();
    }
    report.mean_abs_td = static_cast<float>(sum_abs / static_cast<double>(n));
    report.mean_q_taken = static_cast<float>(sum_q / static_cast<double>(n));
  }

  // One accelerator operation; throws std::runtime_error with the kernel's status unless it is OK (or,
  // for a training step, "some transitions skipped", which the kernel reports but still trains).
  std::uint32_t run(std::uint32_t op, std::uint32_t batch, float lr, float gamma) {
    const hls::ddqn_call<C> call{op,
                                 batch,
                                 hyper_t(static_cast<double>(lr)),
                                 hyper_t(static_cast<double>(config_.momentum)),
                                 hyper_t(static_cast<double>(gamma)),
                                 phi_,
                                 margin_,
                                 margin_weight_};
    std::uint32_t action = 0, used = 0;
    const std::uint32_t status =
        hls::ddqn_execute<C>(core_, call, buf_.state, buf_.next_state, buf_.action, buf_.reward, buf_.done,
                             buf_.expert, image_.data(), static_cast<std::uint32_t>(image_.size()), q_out_,
                             &action, &loss_out_, &margin_loss_out_, &used);
    if (status != hls::DDQN_ST_OK && !(op == hls::DDQN_OP_TRAIN && status == hls::DDQN_ST_ACTION_SKIPPED))
      throw std::runtime_error(std::string("fixed back end: the kernel refused the operation: ") +
                               hls::ddqn_status_name(status));
    return status;
  }

  fixed_backend_config config_;
  hls::ddqn_core<C> core_{};
  hls::ddqn_batch<C> buf_{};
  std::vector<std::int32_t> image_ = std::vector<std::int32_t>(hls::weight_image_words<C>(), 0);
  q_t q_out_[n_out]{};
  typename C::loss_t loss_out_{};
  typename C::loss_t margin_loss_out_{};
  hyper_t phi_{};
  hyper_t margin_{};  // the large-margin registers of the last train()
  hyper_t margin_weight_{};
  std::vector<float> margin_terms_;
  weight_conversion_report conversion_{};
};

}  // namespace cpsdrive::host::rl
