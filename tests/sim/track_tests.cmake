# Unit tests of the track geometry (sim/include/cpsdrive/sim/track.hpp).
cpsdrive_add_catch_test(sim_track_tests LABEL sim
  SOURCES test_track.cpp test_track_text.cpp
  LIBS cpsdrive_sim_track)
