# Reward terms and evaluation metrics of the DDQN driving agent (sim/include/cpsdrive/sim/reward.hpp,
# metrics.hpp; docs/sim-reward-metrics.md). Pure functions; no dependency on the rest of the project.
add_library(cpsdrive_sim_reward STATIC src/reward.cpp src/metrics.cpp)
target_link_libraries(cpsdrive_sim_reward PUBLIC cpsdrive_sim_headers)
cpsdrive_warnings(cpsdrive_sim_reward)
target_link_libraries(cpsdrive_sim INTERFACE cpsdrive_sim_reward)
