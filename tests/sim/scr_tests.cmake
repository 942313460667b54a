# Unit tests of the SCR message codec (sim/include/cpsdrive/sim/scr_codec.hpp).
cpsdrive_add_catch_test(sim_scr_tests LABEL sim
  SOURCES test_scr_codec.cpp
  LIBS cpsdrive_sim_scr)
