# Tests of the RL trainer core (host/include/cpsdrive/host/rl, host/src/rl; label rl): CartPole-v1's
# dynamics and rules, replay (ring, n-step, prioritized, sum tree), the float back end (targets,
# gradients, optimizers, target updates, determinism, checkpoints) and a short learning run.
cpsdrive_add_catch_test(rl_tests LABEL rl
  SOURCES test_cartpole.cpp test_replay.cpp test_float_backend.cpp test_learning.cpp test_schedule.cpp
  LIBS cpsdrive_host_rl)

# The fixed-point back end (the hls kernel in C-simulation behind q_backend) and weight image files.
cpsdrive_add_catch_test(rl_fixed_tests LABEL rl
  SOURCES test_fixed_backend.cpp
  LIBS cpsdrive_host_rl_fixed)

# Its own program: this test arms Eigen's runtime malloc check, which must not change the other tests'
# Eigen code.
cpsdrive_add_catch_test(rl_no_alloc_tests LABEL rl SOURCES test_no_alloc.cpp LIBS cpsdrive_host_rl)

# The driving task as the trainer's vector_env.
cpsdrive_add_catch_test(rl_platoon_tests LABEL rl SOURCES test_platoon_vector_env.cpp LIBS cpsdrive_host_rl_platoon)

# cpsdrive-rl-cartpole's usage errors: exit 2 with the option named (the 3-seed run itself is not a
# test: docs/rl-trainer.md).
cpsdrive_add_expected_failure(rl_cartpole_unknown_option LABEL rl
  REGEX "unknown option '--frobnicate'"
  COMMAND $<TARGET_FILE:cpsdrive-rl-cartpole> --frobnicate)
cpsdrive_add_expected_failure(rl_cartpole_bad_seeds LABEL rl
  REGEX "--seeds: value '1,x' is not a comma-separated list of integers"
  COMMAND $<TARGET_FILE:cpsdrive-rl-cartpole> --seeds 1,x)
cpsdrive_add_expected_failure(rl_cartpole_bad_total LABEL rl
  REGEX "--total-timesteps: value '0' is not a positive integer"
  COMMAND $<TARGET_FILE:cpsdrive-rl-cartpole> --total-timesteps 0)

# Demonstrations: recording, the file, the buffer, training with them.
cpsdrive_add_catch_test(rl_demo_tests LABEL rl SOURCES test_demonstrations.cpp LIBS cpsdrive_host_rl_platoon)

# Trainer checkpoints and resume, on both back ends (the fixed one and the platoon envs: all the
# libraries).
cpsdrive_add_catch_test(rl_checkpoint_tests LABEL rl SOURCES test_checkpoint.cpp
  LIBS cpsdrive_host_rl_platoon cpsdrive_host_rl_fixed)
