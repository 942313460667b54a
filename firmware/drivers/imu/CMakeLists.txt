# firmware/drivers/imu: the IMU driver (portable part imu; the rv32 images compile the same source).
# imu_regs.h also names the registers for the board's model.
cpsdrive_fw_part(imu SOURCES imu.cpp)
