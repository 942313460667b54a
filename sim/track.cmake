# Track geometry of the simulator (sim/include/cpsdrive/sim/track.hpp): circuits of straights and arcs,
# lanes, projection, ray casts against the road edges, the text track format and the built-in tracks.
add_library(cpsdrive_sim_track STATIC src/track.cpp src/track_text.cpp)
target_link_libraries(cpsdrive_sim_track PUBLIC cpsdrive_sim_headers)
cpsdrive_warnings(cpsdrive_sim_track)
target_link_libraries(cpsdrive_sim INTERFACE cpsdrive_sim_track)
