# Unit tests of the platoon world and environment (world.hpp, platoon_env.hpp), the batch on worker
# threads, and the simulator's own trigonometry (sim/src/fast_trig.hpp, a private header: hence the
# include directory).
cpsdrive_add_catch_test(sim_env_tests LABEL sim
  SOURCES test_env.cpp test_env_batch_threads.cpp test_fast_trig.cpp test_vehicle_pair.cpp
  LIBS cpsdrive_sim_env)
target_include_directories(sim_env_tests PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)
