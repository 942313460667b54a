// Replay: the ring's wrap, n-step returns at terminated and truncated ends, prioritized sampling
// proportions and weights, the sum tree.
#include <array>
#include <catch2/catch.hpp>
#include <vector>

#include "cpsdrive/host/rl/n_step.hpp"
#include "cpsdrive/host/rl/replay_buffer.hpp"
#include "cpsdrive/host/rl/sum_tree.hpp"

namespace rl = cpsdrive::host::rl;

namespace {
std::array<float, 2> obs(float v) {
  return {v, -v};
}
}  // namespace

TEST_CASE("replay buffer wraps at capacity overwriting the oldest", "[rl]") {
  rl::replay_buffer buf(rl::replay_config{3, 2, false, 0.6, 1e-6, 1});
  for (int k = 0; k < 5; ++k) {
    const auto s = obs(static_cast<float>(k)), s2 = obs(static_cast<float>(k + 1));
    buf.add(s.data(), static_cast<std::uint32_t>(k % 2), static_cast<float>(k), s2.data(), k == 4, 0.99f);
  }
  CHECK(buf.size() == 3);
  CHECK(buf.write_position() == 2);
  CHECK(buf.reward(0) == 3.0f);  // slot 0 was rewritten by the 4th transition
  CHECK(buf.reward(1) == 4.0f);
  CHECK(buf.reward(2) == 2.0f);
  CHECK(buf.state(0)[0] == 3.0f);
  CHECK(buf.next_state(1)[1] == -5.0f);
  CHECK(buf.done(1));
  CHECK_FALSE(buf.done(0));
  rl::transition_batch b;
  std::vector<std::size_t> idx;
  buf.sample(64, 0.4, b, idx);
  for (std::size_t i = 0; i < idx.size(); ++i) {
    CHECK(idx[i] < 3);
    CHECK(b.rewards[static_cast<Eigen::Index>(i)] == buf.reward(idx[i]));
    CHECK(b.states(0, static_cast<Eigen::Index>(i)) == buf.state(idx[i])[0]);
  }
  CHECK(b.weights.size() == 0);
}

namespace {
// Four steps with rewards 1, 2, 4, 8 in env 1 of 2, the last ending the episode.
rl::replay_buffer four_steps(bool terminated) {
  rl::replay_buffer buf(rl::replay_config{16, 2, false, 0.6, 1e-6, 1});
  rl::n_step_assembler nstep(2, 2, 3, 0.5);
  const float rewards[4] = {1, 2, 4, 8};
  for (int k = 0; k < 4; ++k) {
    const auto s = obs(static_cast<float>(k)), s2 = obs(static_cast<float>(k + 1));
    nstep.push(1, s.data(), 1, rewards[k], s2.data(), k == 3 && terminated, k == 3 && !terminated, buf);
    if (k == 1) CHECK(buf.size() == 0);  // fewer than n steps queued: nothing yet
  }
  CHECK(nstep.pending(1) == 0);
  CHECK(nstep.pending(0) == 0);
  return buf;
}
}  // namespace

TEST_CASE("n-step returns at a terminated end do not bootstrap", "[rl]") {
  const rl::replay_buffer buf = four_steps(true);
  REQUIRE(buf.size() == 4);
  // s0: 1 + 0.5*2 + 0.25*4 = 3 to s3, discount 0.125, not done (the episode went on).
  CHECK(buf.state(0)[0] == 0.0f);
  CHECK(buf.reward(0) == 3.0f);
  CHECK(buf.discount(0) == 0.125f);
  CHECK(buf.next_state(0)[0] == 3.0f);
  CHECK_FALSE(buf.done(0));
  // The tail to the final observation s4, all done: 2 + 2 + 2 = 6, 4 + 4 = 8, 8.
  CHECK(buf.reward(1) == 6.0f);
  CHECK(buf.reward(2) == 8.0f);
  CHECK(buf.reward(3) == 8.0f);
  for (std::size_t k = 1; k < 4; ++k) {
    CHECK(buf.done(k));
    CHECK(buf.next_state(k)[0] == 4.0f);
    CHECK(buf.state(k)[0] == static_cast<float>(k));
  }
}

TEST_CASE("n-step returns at a truncated end bootstrap with gamma to the steps left", "[rl]") {
  const rl::replay_buffer buf = four_steps(false);
  REQUIRE(buf.size() == 4);
  CHECK(buf.reward(1) == 6.0f);
  CHECK(buf.discount(1) == 0.125f);
  CHECK(buf.reward(2) == 8.0f);
  CHECK(buf.discount(2) == 0.25f);
  CHECK(buf.reward(3) == 8.0f);
  CHECK(buf.discount(3) == 0.5f);
  for (std::size_t k = 0; k < 4; ++k) CHECK_FALSE(buf.done(k));
}

TEST_CASE("one-step assembly stores each transition as it comes", "[rl]") {
  rl::replay_buffer buf(rl::replay_config{4, 2, false, 0.6, 1e-6, 1});
  rl::n_step_assembler one(1, 2, 1, 0.9);
  const auto s = obs(1), s2 = obs(2);
  one.push(0, s.data(), 0, 2.0f, s2.data(), false, false, buf);
  REQUIRE(buf.size() == 1);
  CHECK(buf.reward(0) == 2.0f);
  CHECK(buf.discount(0) == 0.9f);
  CHECK_FALSE(buf.done(0));
}

TEST_CASE("sum tree keeps totals through updates and finds the leaf of a prefix", "[rl]") {
  rl::sum_tree t(5);
  const double p[5] = {1, 0, 3, 2, 4};
  for (std::size_t i = 0; i < 5; ++i) t.set(i, p[i]);
  CHECK(t.total() == 10.0);
  CHECK(t.find(0.0) == 0);
  CHECK(t.find(0.999) == 0);
  CHECK(t.find(1.0) == 2);  // leaf 1 has priority 0: skipped
  CHECK(t.find(3.999) == 2);
  CHECK(t.find(4.0) == 3);
  CHECK(t.find(6.0) == 4);
  CHECK(t.find(10.0) == 4);  // the end of the range stays on a non-zero leaf
  t.set(4, 0.0);
  CHECK(t.total() == 6.0);
  CHECK(t.find(6.0) == 3);
  t.set(1, 5.0);
  CHECK(t.total() == 11.0);
  CHECK(t.find(1.0) == 1);
  CHECK(t.get(1) == 5.0);
}

TEST_CASE("prioritized replay samples in proportion to priority and weighs by inverse probability", "[rl]") {
  rl::replay_buffer buf(rl::replay_config{4, 2, true, 1.0, 1e-6, 42});
  for (int k = 0; k < 4; ++k) {
    const auto s = obs(static_cast<float>(k));
    buf.add(s.data(), 0, static_cast<float>(k), s.data(), false, 0.9f);
    CHECK(buf.priority(static_cast<std::size_t>(k)) == 1.0);  // new transitions: the largest so far
  }
  // alpha 1: priorities |TD| + eps = 1, 2, 3, 4, so P = 0.1, 0.2, 0.3, 0.4.
  buf.update_priorities({0, 1, 2, 3}, {1.0f, -2.0f, 3.0f, -4.0f});
  rl::transition_batch b;
  std::vector<std::size_t> idx;
  std::array<double, 4> count{};
  constexpr int rounds = 2000, batch = 50;
  for (int r = 0; r < rounds; ++r) {
    buf.sample(batch, 1.0, b, idx);
    for (const std::size_t i : idx) count[i] += 1;
    // beta 1: w_i = (N P_i)^-1 / max_j w_j = P_min(batch) / P_i.
    double p_min = 1.0;
    for (const std::size_t i : idx) p_min = std::min(p_min, (static_cast<double>(i) + 1) / 10.0);
    for (std::size_t j = 0; j < idx.size(); ++j) {
      CHECK(b.weights[static_cast<Eigen::Index>(j)] ==
            Approx(p_min / ((static_cast<double>(idx[j]) + 1) / 10.0)).epsilon(1e-5));
    }
  }
  const double n = rounds * batch;
  // 100,000 draws (stratified, so tighter than independent ones): each within 0.005 of its share.
  for (std::size_t i = 0; i < 4; ++i)
    CHECK(count[i] / n == Approx((static_cast<double>(i) + 1) / 10.0).margin(0.005));
  // A new transition gets the largest priority seen (4), overwriting slot 0.
  const auto s = obs(9);
  buf.add(s.data(), 0, 9.0f, s.data(), false, 0.9f);
  CHECK(buf.priority(0) == Approx(4.0));
}
