// The driving task as a vector_env (host/include/cpsdrive/host/rl/platoon_vector_env.hpp): shapes of
// both observation layouts, auto-reset with the episode's final observation, seeded episodes, and a
// saved state that rebuilds the envs mid-episode so the run continues bit for bit.
#include <catch2/catch.hpp>

#include "cpsdrive/host/rl/platoon_vector_env.hpp"

using namespace cpsdrive;
using namespace cpsdrive::host::rl;

namespace {

sim::env_config short_episodes(sim::observation_layout layout = sim::observation_layout::default_16) {
  sim::env_config c;
  c.world.max_episode_steps = 40;
  c.layout = layout;
  return c;
}

// A fixed action sequence that changes lanes now and then.
std::vector<std::uint32_t> actions_at(int t, std::size_t n) {
  std::vector<std::uint32_t> a(n);
  for (std::size_t i = 0; i < n; ++i)
    a[i] = static_cast<std::uint32_t>((t * 7 + static_cast<int>(i) * 3) % 9);
  return a;
}

}  // namespace

TEST_CASE("platoon vector env reports both layouts and nine actions", "[rl][platoon]") {
  platoon_vector_env full(short_episodes(), 2);
  platoon_vector_env paper(short_episodes(sim::observation_layout::paper_12), 2);
  CHECK(full.n_obs() == 16);
  CHECK(paper.n_obs() == 12);
  CHECK(full.n_actions() == 9);
  matrix_f a, b;
  full.reset({5, 6}, a);
  paper.reset({5, 6}, b);
  REQUIRE(a.rows() == 16);
  REQUIRE(b.rows() == 12);
  CHECK(b == a.topRows(12));  // the paper's inputs are the first twelve of the sixteen
}

TEST_CASE("platoon vector env resets an ended episode and keeps its final observation", "[rl][platoon]") {
  platoon_vector_env env(short_episodes(), 3);
  matrix_f obs;
  env.reset({1, 2, 3}, obs);
  vector_step s;
  int ended = 0;
  for (int t = 0; t < 40; ++t) {
    env.step(std::vector<std::uint32_t>(3, 4), s);  // straight, hold: nobody crashes in 0.8 s
    for (std::size_t i = 0; i < 3; ++i) {
      CHECK(s.terminated[i] == 0);
      if (s.truncated[i]) {
        ++ended;
        CHECK(s.final_obs.col(static_cast<Eigen::Index>(i)) != s.obs.col(static_cast<Eigen::Index>(i)));
      }
    }
  }
  CHECK(ended == 3);  // all truncated at 40 steps, then restarted
  const auto records = env.take_finished();
  REQUIRE(records.size() == 3);
  CHECK(records[0].steps == 40);
  CHECK(records[0].truncated);
  CHECK(records[0].seed == 1);
  CHECK(records[0].total_reward > 0.0);
  CHECK(env.take_finished().empty());
}

TEST_CASE("platoon vector env is fixed by its seeds and its saved state continues the run exactly",
          "[rl][platoon]") {
  platoon_vector_env a(short_episodes(), 2, 2);
  platoon_vector_env b(short_episodes(), 2, 1);
  matrix_f oa, ob;
  a.reset({10, 20}, oa);
  b.reset({10, 20}, ob);
  vector_step sa, sb;
  for (int t = 0; t < 95; ++t) {  // past two auto-resets
    a.step(actions_at(t, 2), sa);
    b.step(actions_at(t, 2), sb);
    REQUIRE(sa.obs == sb.obs);  // 1 or 2 threads: the same bits
    REQUIRE(sa.reward == sb.reward);
  }
  const std::string saved = a.save_state();
  platoon_vector_env c(short_episodes(), 2);
  c.restore_state(saved);
  for (int t = 95; t < 200; ++t) {
    a.step(actions_at(t, 2), sa);
    c.step(actions_at(t, 2), sb);
    REQUIRE(sa.obs == sb.obs);
    REQUIRE(sa.reward == sb.reward);
    REQUIRE(sa.terminated == sb.terminated);
    REQUIRE(sa.truncated == sb.truncated);
  }
  platoon_vector_env three(short_episodes(), 3);
  CHECK_THROWS_WITH(three.restore_state(saved), Catch::Contains("a state of 2 envs"));
  std::string corrupt = saved;
  corrupt[20] ^= 1;
  CHECK_THROWS_WITH(c.restore_state(corrupt), Catch::Contains("checksum"));
  CHECK_THROWS_AS(a.step({9, 0}, sa), std::invalid_argument);
}
