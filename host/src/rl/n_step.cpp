#include "cpsdrive/host/rl/n_step.hpp"

#include <algorithm>

#include "cpsdrive/base/require.hpp"
#include "cpsdrive/host/rl/byte_io.hpp"

namespace cpsdrive::host::rl {

namespace {
constexpr base::arg_check require{"cpsdrive::host::rl n_step_assembler"};
constexpr const char* state_tag = "nstep";
constexpr std::uint32_t state_version = 1;
}  // namespace

n_step_assembler::n_step_assembler(std::size_t n_envs, unsigned n_inputs, unsigned n, double gamma)
    : n_inputs_(n_inputs), n_(n), gamma_(gamma) {
  require(n_envs > 0, "n_envs must be > 0");
  require(n >= 1, "n must be >= 1");
  require(gamma >= 0.0 && gamma <= 1.0, "gamma must be in [0, 1]");
  queues_.resize(n_envs);
  for (queue& q : queues_) {
    q.states.assign(std::size_t{n} * n_inputs, 0.0f);
    q.actions.assign(n, 0);
    q.rewards.assign(n, 0.0f);
  }
}

void n_step_assembler::emit_oldest(queue& q, const float* next_state, bool done, replay_buffer& out) {
  // R = sum_k gamma^k r_k over the queued steps, oldest first; discount = gamma^count. Summed in double
  // so n-step returns do not depend on float rounding order.
  double ret = 0.0, g = 1.0;
  for (std::size_t k = 0; k < q.count; ++k) {
    ret += g * q.rewards[(q.head + k) % n_];
    g *= gamma_;
  }
  out.add(q.states.data() + q.head * n_inputs_, q.actions[q.head], static_cast<float>(ret), next_state, done,
          static_cast<float>(g));
  q.head = (q.head + 1) % n_;
  --q.count;
}

void n_step_assembler::push(std::size_t env, const float* state, std::uint32_t action, float reward,
                            const float* next_state, bool terminated, bool truncated, replay_buffer& out) {
  require(env < queues_.size(), "env index out of range");
  queue& q = queues_[env];
  const std::size_t slot = (q.head + q.count) % n_;
  std::copy(state, state + n_inputs_, q.states.begin() + static_cast<std::ptrdiff_t>(slot * n_inputs_));
  q.actions[slot] = action;
  q.rewards[slot] = reward;
  ++q.count;
  if (terminated || truncated) {
    // Terminated: done = 1 for every step of the episode's tail. Truncated: bootstrap (done = 0).
    while (q.count > 0) emit_oldest(q, next_state, terminated, out);
    q.head = 0;
  } else if (q.count == n_) {
    emit_oldest(q, next_state, false, out);
  }
}

std::string n_step_assembler::save_state() const {
  byte_writer w(state_tag, state_version);
  w.put(static_cast<std::uint64_t>(queues_.size()));
  w.put(n_inputs_);
  w.put(n_);
  for (const queue& q : queues_) {
    w.put(static_cast<std::uint64_t>(q.head));
    w.put(static_cast<std::uint64_t>(q.count));
    w.put_array(q.states.data(), q.states.size());
    w.put_array(q.actions.data(), q.actions.size());
    w.put_array(q.rewards.data(), q.rewards.size());
  }
  return w.finish();
}

void n_step_assembler::restore_state(const std::string& bytes) {
  byte_reader r(bytes, state_tag, state_version, "n-step state");
  const auto envs = r.get<std::uint64_t>("env count");
  const auto inputs = r.get<unsigned>("inputs");
  const auto n = r.get<unsigned>("n");
  r.expect(envs == queues_.size() && inputs == n_inputs_ && n == n_,
           "a state of " + std::to_string(envs) + " envs, " + std::to_string(inputs) +
               " inputs, n = " + std::to_string(n) + "; this run has " + std::to_string(queues_.size()) +
               ", " + std::to_string(n_inputs_) + ", " + std::to_string(n_));
  std::vector<queue> queues = queues_;
  for (queue& q : queues) {
    q.head = static_cast<std::size_t>(r.get<std::uint64_t>("queue head"));
    q.count = static_cast<std::size_t>(r.get<std::uint64_t>("queue length"));
    r.expect(q.head < n_ && q.count < n_, "a queue position outside 0..n-1");
    r.get_array(q.states.data(), q.states.size(), "queued states");
    r.get_array(q.actions.data(), q.actions.size(), "queued actions");
    r.get_array(q.rewards.data(), q.rewards.size(), "queued rewards");
  }
  r.finish();
  queues_ = std::move(queues);
}

}  // namespace cpsdrive::host::rl
