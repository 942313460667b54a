# host RL trainer core (headers: host/include/cpsdrive/host/rl/, sources here; docs/rl-trainer.md): the
# q_backend interface and its Eigen float back end, replay (uniform, prioritized, n-step), schedules,
# the DQN trainer over a vector_env, and CartPole-v1, the environment that checks the trainer.
set(cpsdrive_host_include ${PROJECT_SOURCE_DIR}/host/include)

add_library(cpsdrive_host_rl STATIC float_backend.cpp sum_tree.cpp replay_buffer.cpp n_step.cpp cartpole.cpp
  trainer.cpp)
target_include_directories(cpsdrive_host_rl PUBLIC ${cpsdrive_host_include})
target_link_libraries(cpsdrive_host_rl PUBLIC Eigen3::Eigen cpsdrive_base)
# Eigen must never spread work over threads: the weights must not depend on a thread schedule.
# Its matrix products put their blocking buffers on the stack up to 1 MiB instead of the default 128 KiB
# (256-wide layers need about 320 KiB), so a training step allocates no heap memory after warm-up
# (tests/host/rl/test_no_alloc.cpp); the main thread's 8 MiB stack holds that easily.
target_compile_definitions(cpsdrive_host_rl PUBLIC EIGEN_DONT_PARALLELIZE EIGEN_STACK_ALLOCATION_LIMIT=1048576)
cpsdrive_warnings(cpsdrive_host_rl)
# The float back end is bound by its matrix products; without -march they use SSE2 only. Setting this
# (e.g. x86-64-v3: AVX2 + FMA, 2.5x the CartPole rate on an AMD EPYC) builds the RL library and what
# links it for that CPU. FMA rounds differently, so the learned weights differ from a default build's
# (each build stays deterministic).
set(CPSDRIVE_RL_MARCH "" CACHE STRING "-march for the RL trainer core and its users (empty: the compiler's default)")
if(CPSDRIVE_RL_MARCH)
  target_compile_options(cpsdrive_host_rl PUBLIC -march=${CPSDRIVE_RL_MARCH})
endif()

# `cpsdrive-rl-cartpole`: the CartPole-v1 check of the trainer over several seeds (docs/rl-trainer.md).
add_executable(cpsdrive-rl-cartpole tools/rl_cartpole.cpp)
target_link_libraries(cpsdrive-rl-cartpole PRIVATE cpsdrive_host_rl cpsdrive_base)
cpsdrive_warnings(cpsdrive-rl-cartpole)

# The fixed-point back end (header-only: fixed_backend.hpp, weight_image_io.hpp): the hls kernel in
# C-simulation behind q_backend, trained through hls::ddqn_execute, the operations ddqn_top runs.
# kernel_networks.cpp: the accelerator's two networks (16 or 12 inputs) as either back end, by name.
add_library(cpsdrive_host_rl_fixed STATIC kernel_networks.cpp)
target_link_libraries(cpsdrive_host_rl_fixed PUBLIC cpsdrive_host_rl cpsdrive_golden cpsdrive_hls)
cpsdrive_warnings(cpsdrive_host_rl_fixed)

# `cpsdrive-rl-bench`: the trainer's whole update for both back ends (Google Benchmark), for the
# side-by-side comparison with PyTorch (hls/bench/torch_ratios.py, docs/rl-trainer.md).
if(CPSDRIVE_BUILD_BENCHMARKS)
  add_executable(cpsdrive-rl-bench bench/bench_trainer_update.cpp)
  target_link_libraries(cpsdrive-rl-bench PRIVATE cpsdrive_host_rl_fixed benchmark::benchmark)
  cpsdrive_warnings(cpsdrive-rl-bench)
endif()

# The driving task as the trainer's vector_env (platoon_vector_env.hpp), the demonstrations and the
# evaluation over weathers (driving_evaluation.hpp): joins sim/ and the trainer.
add_library(cpsdrive_host_rl_platoon STATIC platoon_vector_env.cpp demonstrations.cpp driving_evaluation.cpp)
target_link_libraries(cpsdrive_host_rl_platoon PUBLIC cpsdrive_host_rl cpsdrive_host_rl_fixed cpsdrive_sim_env
  cpsdrive_sim_driver)
cpsdrive_warnings(cpsdrive_host_rl_platoon)
