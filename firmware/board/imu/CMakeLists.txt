# firmware/board/imu: the IMU block model (host-only C++20): the host's physical values sampled at
# the output data rate into signed 16-bit outputs. Register names from the driver's imu_regs.h.
add_library(cpsdrive_board_imu STATIC src/imu_model.cpp)
target_include_directories(cpsdrive_board_imu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                     ${PROJECT_SOURCE_DIR}/firmware/drivers/imu/include)
target_link_libraries(cpsdrive_board_imu PUBLIC cpsdrive_board_core)
cpsdrive_warnings(cpsdrive_board_imu)
