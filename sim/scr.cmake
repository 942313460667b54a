# The SCR (TORCS scr_server) message codec (sim/include/cpsdrive/sim/scr_codec.hpp): state
# messages out, control and init messages in. No sockets; depends on nothing else in the project.
add_library(cpsdrive_sim_scr STATIC src/scr_codec.cpp)
target_link_libraries(cpsdrive_sim_scr PUBLIC cpsdrive_sim_headers)
cpsdrive_warnings(cpsdrive_sim_scr)
target_link_libraries(cpsdrive_sim INTERFACE cpsdrive_sim_scr)
