# Sensors of the simulator (sim/include/cpsdrive/sim/sensors.hpp): lidar-like range beams against the
# road edges and other cars, their noise model, the wheel encoder and the IMU.
add_library(cpsdrive_sim_sensors STATIC src/sensors.cpp)
target_link_libraries(cpsdrive_sim_sensors PUBLIC cpsdrive_sim_headers cpsdrive_sim_track cpsdrive_sim_vehicle)
cpsdrive_warnings(cpsdrive_sim_sensors)
target_link_libraries(cpsdrive_sim INTERFACE cpsdrive_sim_sensors)
