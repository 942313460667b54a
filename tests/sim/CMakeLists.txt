# Tests of the sim/ component (label: sim), one block per part of sim/CMakeLists.txt.

# Unit tests of the track geometry (sim/include/cpsdrive/sim/track.hpp).
cpsdrive_add_catch_test(sim_track_tests LABEL sim
  SOURCES test_track.cpp test_track_text.cpp
  LIBS cpsdrive_sim_track)

# Unit tests of the vehicle dynamics (sim/include/cpsdrive/sim/vehicle.hpp).
cpsdrive_add_catch_test(sim_vehicle_tests LABEL sim
  SOURCES test_vehicle.cpp
  LIBS cpsdrive_sim_vehicle)

# Unit tests of the reward terms and evaluation metrics (docs/sim-reward-metrics.md).
cpsdrive_add_catch_test(sim_reward_tests LABEL sim
  SOURCES test_reward.cpp test_reward_paper.cpp test_metrics.cpp
  LIBS cpsdrive_sim_reward)

# Unit tests of the traffic and reference-driver models (docs/sim-traffic.md).
cpsdrive_add_catch_test(sim_traffic_tests LABEL sim
  SOURCES test_idm.cpp test_mobil.cpp test_lateral_control.cpp test_leader_profile.cpp
  LIBS cpsdrive_sim_traffic)

# Unit tests of the sensors (sim/include/cpsdrive/sim/sensors.hpp).
cpsdrive_add_catch_test(sim_sensors_tests LABEL sim
  SOURCES test_sensors.cpp
  LIBS cpsdrive_sim_sensors)

# Unit tests of the platoon world and environment (world.hpp, platoon_env.hpp), the batch on worker
# threads, and the simulator's own trigonometry (sim/src/fast_trig.hpp, a private header: hence the
# include directory).
cpsdrive_add_catch_test(sim_env_tests LABEL sim
  SOURCES test_env.cpp test_env_batch_threads.cpp test_env_reward.cpp test_fast_trig.cpp test_vehicle_pair.cpp
  LIBS cpsdrive_sim_env)
target_include_directories(sim_env_tests PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)

# Tests of the reference driver and demonstration logs (sim/include/cpsdrive/sim/reference_driver.hpp,
# demonstration_log.hpp).
cpsdrive_add_catch_test(sim_driver_tests LABEL sim
  SOURCES test_reference_driver.cpp test_evaluation.cpp
  LIBS cpsdrive_sim_driver)
cpsdrive_add_catch_test(sim_conditions_tests LABEL sim
  SOURCES test_conditions.cpp test_world_conditions.cpp
  LIBS cpsdrive_sim_driver)

# Tests of the top-down renderer (raster, PNG files, world rendering, the episode loop); the
# `cpsdrive render` command line is tested in tests/host.
cpsdrive_add_catch_test(sim_render_tests LABEL sim
  SOURCES test_raster.cpp test_png_writer.cpp test_topdown_render.cpp
  LIBS cpsdrive_sim_render cpsdrive_sim_driver)

# The simulator's speed goal is checked by a benchmark command whose figures go in
# docs/sim-benchmark.md, never by a test: a rate floor fails on a slower or busier machine. The tests
# here only check the checker, on hand-written samples.
# A sample with one figure below the goal must fail and name it.
cpsdrive_add_expected_failure(steps_per_second_goal_fails_when_unmet LABEL sim
  REGEX "BM_env_batch_step/64/1 +190,000  BELOW GOAL"
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/sim/bench/bench_goal.py
          ${CMAKE_CURRENT_SOURCE_DIR}/data/bench_goal_sample.json)
# The same sample against a lower goal passes (the checker can say yes as well as no).
cpsdrive_add_program_test(steps_per_second_goal_passes_when_met LABEL sim
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/sim/bench/bench_goal.py --goal=150000
          ${CMAKE_CURRENT_SOURCE_DIR}/data/bench_goal_sample.json)
set_tests_properties(sim/steps_per_second_goal_passes_when_met PROPERTIES
  PASS_REGULAR_EXPRESSION "BM_env_batch_step/64/1 +190,000  ok")
