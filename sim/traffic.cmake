# Traffic and reference-driver models of the simulator, pure functions of plain numbers:
# IDM (idm.hpp), MOBIL lane changes (mobil.hpp), pure pursuit and Stanley steering
# (lateral_control.hpp), the platoon leader's speed profile (leader_profile.hpp) and the seeded
# SplitMix64 stream (rng.hpp, header-only).
add_library(cpsdrive_sim_traffic STATIC src/idm.cpp src/mobil.cpp src/lateral_control.cpp src/leader_profile.cpp)
target_link_libraries(cpsdrive_sim_traffic PUBLIC cpsdrive_sim_headers)
cpsdrive_warnings(cpsdrive_sim_traffic)
target_link_libraries(cpsdrive_sim INTERFACE cpsdrive_sim_traffic)
