# Unit tests of the reward terms and evaluation metrics (docs/sim-reward-metrics.md).
cpsdrive_add_catch_test(sim_reward_tests LABEL sim
  SOURCES test_reward.cpp test_metrics.cpp
  LIBS cpsdrive_sim_reward)
