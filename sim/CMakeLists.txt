# sim/: the TORCS-like driving world. Knows nothing of CAN, firmware or the network (the SCR protocol
# that TORCS clients speak lives in host/scr). Each part is its own library cpsdrive_sim_<part> on the
# shared include folder (cpsdrive_sim_headers); cpsdrive_sim links them all for users of the whole
# simulator. The docs of each part are named in sim/README.md.
add_library(cpsdrive_sim_headers INTERFACE)
target_include_directories(cpsdrive_sim_headers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cpsdrive_sim_headers INTERFACE cpsdrive_base)
add_library(cpsdrive_sim INTERFACE)

# cpsdrive_sim_part(<part> SOURCES <files...> [PUBLIC <targets...>] [PRIVATE <targets...>])
function(cpsdrive_sim_part part)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(cpsdrive_sim_${part} STATIC ${ARG_SOURCES})
  target_link_libraries(cpsdrive_sim_${part} PUBLIC cpsdrive_sim_headers ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  cpsdrive_warnings(cpsdrive_sim_${part})
  target_link_libraries(cpsdrive_sim INTERFACE cpsdrive_sim_${part})
endfunction()

# Track geometry (track.hpp): circuits of straights and arcs, lanes, projection, ray casts against
# the road edges, the text track format and the built-in tracks. docs/sim-track.md.
cpsdrive_sim_part(track SOURCES src/track.cpp src/track_text.cpp)

# Vehicle dynamics (vehicle.hpp): a dynamic bicycle model with a friction circle per axle, engine,
# six-speed gearbox, brakes, drag and rolling resistance. docs/sim-vehicle.md.
cpsdrive_sim_part(vehicle SOURCES src/vehicle.cpp)

# Sensors (sensors.hpp): lidar-like range beams against the road edges and other cars, their noise
# model, the wheel encoder and the IMU. docs/sim-sensors.md.
cpsdrive_sim_part(sensors SOURCES src/sensors.cpp PUBLIC cpsdrive_sim_track cpsdrive_sim_vehicle)

# Reward terms (the paper's Table 1 and Eq. 20, reward.hpp) and evaluation metrics (metrics.hpp): pure
# functions.
# docs/sim-reward-metrics.md.
cpsdrive_sim_part(reward SOURCES src/reward.cpp src/metrics.cpp)

# Traffic and reference-driver models, pure functions of plain numbers: IDM (idm.hpp), MOBIL lane
# changes (mobil.hpp), pure pursuit and Stanley steering (lateral_control.hpp), the platoon leader's
# speed profile (leader_profile.hpp). docs/sim-traffic.md.
cpsdrive_sim_part(traffic SOURCES src/idm.cpp src/mobil.cpp src/lateral_control.cpp src/leader_profile.cpp)

# Indeterminate conditions (conditions.hpp: weather, sensor noise, actuation delay, sudden lane
# changes, resolved per episode from the seed) and the curve speed advisory (curve_speed.hpp).
# docs/sim-conditions.md.
cpsdrive_sim_part(conditions SOURCES src/conditions.cpp src/curve_speed.cpp
  PUBLIC cpsdrive_sim_track cpsdrive_sim_vehicle cpsdrive_sim_sensors)

# Platoon world (world.hpp: ego, leader, IDM traffic, collisions) and the Gym-style environment
# (platoon_env.hpp: discrete actions, the 16-float observation or the paper's 12 inputs, reward, batch
# on worker threads: worker_pool). docs/sim-env.md.
cpsdrive_sim_part(env SOURCES src/world.cpp src/platoon_env.cpp src/worker_pool.cpp
  PUBLIC cpsdrive_sim_track cpsdrive_sim_vehicle cpsdrive_sim_sensors cpsdrive_sim_traffic cpsdrive_sim_reward
         cpsdrive_sim_conditions
  PRIVATE Threads::Threads)

# The reference "conventional driver" (reference_driver.hpp: IDM + Stanley + MOBIL, the human proxy
# of behaviour similarity), its demonstration logs (demonstration_log.hpp) and policy evaluation by
# the paper's metrics (evaluation.hpp). docs/sim-reference-driver.md.
cpsdrive_sim_part(driver SOURCES src/reference_driver.cpp src/demonstration_log.cpp src/evaluation.cpp
  PUBLIC cpsdrive_sim_env)

# Top-down rendering (raster.hpp, png_writer.hpp, topdown_render.hpp, render_episode.hpp): an RGB8
# raster with a built-in font, PNG files through libpng, the world drawn from above, and the episode
# loop behind `cpsdrive render`. docs/sim-render.md.
cpsdrive_sim_part(render SOURCES src/raster.cpp src/png_writer.cpp src/topdown_render.cpp src/render_episode.cpp
  PUBLIC cpsdrive_sim_env PRIVATE cpsdrive_sim_driver PNG::PNG)

# Google Benchmark program (control steps per second). Figures and the command: docs/sim-benchmark.md.
if(CPSDRIVE_BUILD_BENCHMARKS)
  add_executable(cpsdrive-sim-bench bench/bench_env.cpp)
  target_link_libraries(cpsdrive-sim-bench PRIVATE cpsdrive_sim_driver benchmark::benchmark)
  cpsdrive_warnings(cpsdrive-sim-bench)
endif()
