# Unit tests of the platoon world and environment (world.hpp, platoon_env.hpp).
cpsdrive_add_catch_test(sim_env_tests LABEL sim
  SOURCES test_env.cpp
  LIBS cpsdrive_sim_env)
