# Platoon world (world.hpp: ego, leader, IDM traffic, collisions) and the Gym-style environment
# (platoon_env.hpp: discrete actions, 16-float observation, reward, batch on worker threads:
# worker_pool). See docs/sim-env.md.
add_library(cpsdrive_sim_env STATIC src/world.cpp src/platoon_env.cpp src/worker_pool.cpp)
target_link_libraries(cpsdrive_sim_env PUBLIC cpsdrive_sim_headers cpsdrive_sim_track cpsdrive_sim_vehicle
  cpsdrive_sim_sensors cpsdrive_sim_traffic cpsdrive_sim_reward cpsdrive_sim_conditions PRIVATE Threads::Threads)
cpsdrive_warnings(cpsdrive_sim_env)
target_link_libraries(cpsdrive_sim INTERFACE cpsdrive_sim_env)
