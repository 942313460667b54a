// The small CartPole trainer configuration whose checkpoints fuzz_rl_states parses and
// fuzz_make_seeds writes as seeds: prioritized replay and 3-step returns, so every part of a
// checkpoint is exercised.
#pragma once

#include "cpsdrive/host/rl/trainer.hpp"

inline cpsdrive::host::rl::trainer_config fuzz_trainer_config() {
  cpsdrive::host::rl::trainer_config c;
  c.total_timesteps = 600;
  c.learning_starts = 100;
  c.train_frequency = 16;
  c.gradient_steps = 1;
  c.batch_size = 8;
  c.buffer_size = 64;
  c.prioritized = true;
  c.n_step = 3;
  c.progress_interval = 0;
  return c;
}
