# Vehicle dynamics of the simulator (sim/include/cpsdrive/sim/vehicle.hpp): a dynamic bicycle model with
# a friction circle per axle, engine, six-speed gearbox, brakes, drag and rolling resistance.
add_library(cpsdrive_sim_vehicle STATIC src/vehicle.cpp)
target_link_libraries(cpsdrive_sim_vehicle PUBLIC cpsdrive_sim_headers)
cpsdrive_warnings(cpsdrive_sim_vehicle)
target_link_libraries(cpsdrive_sim INTERFACE cpsdrive_sim_vehicle)
