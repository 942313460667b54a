# cmake -DQEMU=<qemu-system-riscv32> -DRUNNER=<rv32core_run> -DELF=<image> -DWORK=<dir>
#       -DCALIBRATION=<n> -P qemu_diff.cmake
# The differential check of the rv32 core: runs one image on QEMU's virt board with -icount
# shift=0 (one instruction = one virtual ns, so minstret counts instructions) and on rv32_core;
# the two console outputs must be identical byte for byte (the minstret delta they print included),
# both runs must pass the finisher, and the image's calibration loop must count exactly
# CALIBRATION instructions (so QEMU's count is a count of instructions, not of time).
cmake_minimum_required(VERSION 3.25)
if(NOT QEMU OR NOT EXISTS "${QEMU}")
  message(FATAL_ERROR "qemu-system-riscv32 not found: the differential check of the rv32 core needs it "
                      "(Debian package qemu-system-misc; scripts/install-deps.sh)")
endif()
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${QEMU} -M virt -bios none -kernel ${ELF} -nographic -serial stdio -monitor none
                        -icount shift=0
                OUTPUT_VARIABLE qemu_out ERROR_VARIABLE qemu_err RESULT_VARIABLE qemu_rc TIMEOUT 120)
execute_process(COMMAND ${RUNNER} ${ELF} OUTPUT_VARIABLE core_out ERROR_VARIABLE core_err RESULT_VARIABLE core_rc
                TIMEOUT 120)
file(WRITE ${WORK}/qemu.out "${qemu_out}")
file(WRITE ${WORK}/rv32_core.out "${core_out}")
message(STATUS "QEMU (exit ${qemu_rc}):\n${qemu_out}")
if(NOT qemu_rc EQUAL 0)
  message(FATAL_ERROR "QEMU did not pass the image (exit ${qemu_rc}): ${qemu_err}")
endif()
if(NOT core_rc EQUAL 0)
  message(FATAL_ERROR "rv32_core did not pass the image (exit ${core_rc}): ${core_err}\n${core_out}")
endif()
if(NOT qemu_out STREQUAL core_out)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/qemu.out ${WORK}/rv32_core.out)
  message(FATAL_ERROR "QEMU and rv32_core printed different output (${WORK}/qemu.out, rv32_core.out):\n"
                      "--- QEMU\n${qemu_out}--- rv32_core\n${core_out}")
endif()
if(NOT qemu_out MATCHES "\ncalib ${CALIBRATION}\n")
  message(FATAL_ERROR "the calibration loop did not count ${CALIBRATION} instructions on QEMU:\n${qemu_out}")
endif()
if(NOT qemu_out MATCHES "\nminstret [1-9][0-9]*\n")
  message(FATAL_ERROR "no minstret delta in the output:\n${qemu_out}")
endif()
message(STATUS "QEMU and rv32_core agree byte for byte (${WORK})")
