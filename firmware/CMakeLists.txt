# firmware/: the soft microcontroller's code (portable core: freestanding C-style C++, C headers only)
# and, beside it, the emulated FPGA board it runs on (host-only C++20). Layout (docs/firmware.md):
#   can/, include/, src/   the vehicle CAN message set (the host <-> ECU contract) and E2E protection
#   hal/                   register access, processor controls, the board's memory map
#   drivers/<part>/        one register-level driver per peripheral (portable)
#   app/                   the control application: observation, safety monitor, state machine, telemetry
#   board/<part>/          the peripheral models, the accelerator model, the rv32 core (host-only)
#   board/cosim/           the Verilated RTL of rtl/ behind the same register interface (host-only)
#   rv32/                  the bare-metal rv32imc images: startup, linker scripts, budgets, QEMU check
# The portable parts build twice: natively for the hosted build (CPSDRIVE_FW_HOSTED, tests and the
# emulated ECU) and for rv32 (rv32/, from the same sources).

# Flags of every portable firmware source. -nostdinc++ removes the C++ standard library's include
# directories: a stray <cstdint> or <array> fails to compile here, natively, long before the rv32
# toolchain (which has no C++ standard library) would notice. The flags are PRIVATE: they describe
# how the firmware is compiled, not how its (hosted) users are.
function(cpsdrive_fw_freestanding target)
  cpsdrive_warnings(${target})
  target_compile_options(${target} PRIVATE -ffreestanding -fno-exceptions -fno-rtti -nostdinc++)
endfunction()

# cpsdrive_fw_part(<name> SOURCES <files...> [INCLUDE_DIR <dir>] [EXTRA_INCLUDES <dirs...>]
#                  [DEPENDS <parts or targets...>])
# One portable part of the firmware: builds the hosted library cpsdrive_fw_<name> (freestanding
# flags, linked to the hal) and records its absolute sources and include folder in the global
# properties CPSDRIVE_FW_PART_<name>_SOURCES / _INCLUDES, from which rv32/ compiles the same code.
function(cpsdrive_fw_part name)
  cmake_parse_arguments(ARG "" "INCLUDE_DIR" "SOURCES;DEPENDS;EXTRA_INCLUDES" ${ARGN})
  if(NOT ARG_INCLUDE_DIR)
    set(ARG_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include)
  endif()
  set(abs_sources)
  foreach(s ${ARG_SOURCES})
    get_filename_component(a ${s} ABSOLUTE)
    list(APPEND abs_sources ${a})
  endforeach()
  add_library(cpsdrive_fw_${name} STATIC ${abs_sources})
  target_include_directories(cpsdrive_fw_${name} PUBLIC ${ARG_INCLUDE_DIR} ${ARG_EXTRA_INCLUDES})
  target_link_libraries(cpsdrive_fw_${name} PUBLIC cpsdrive_fw_hal ${ARG_DEPENDS})
  cpsdrive_fw_freestanding(cpsdrive_fw_${name})
  set_property(GLOBAL PROPERTY CPSDRIVE_FW_PART_${name}_SOURCES ${abs_sources})
  set_property(GLOBAL PROPERTY CPSDRIVE_FW_PART_${name}_INCLUDES ${ARG_INCLUDE_DIR} ${ARG_EXTRA_INCLUDES})
endfunction()

include(CpsdriveCanCodegen)

add_library(cpsdrive_fw_e2e STATIC src/e2e.cpp)
target_include_directories(cpsdrive_fw_e2e PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
cpsdrive_fw_freestanding(cpsdrive_fw_e2e)
if(CPSDRIVE_HAVE_GENERAL_REGS_ONLY)
  target_compile_options(cpsdrive_fw_e2e PRIVATE -mgeneral-regs-only)  # integer-only, like the raw codec
endif()

# The DBC is the single definition of the message set; tests/firmware/can reads it from here too.
set(CPSDRIVE_DBC_FILE ${CMAKE_CURRENT_SOURCE_DIR}/can/cpsdrive.dbc CACHE INTERNAL "The vehicle CAN DBC")
# cpsdrive_fw_can: the integer-only codec and checked receive (what the rv32 firmware links);
# cpsdrive_fw_messages: the physical (float) path on top, for the host.
cpsdrive_add_can_db(cpsdrive_fw DBC ${CPSDRIVE_DBC_FILE} OUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)

add_subdirectory(hal)
foreach(part uart16550 sja1000 intc timer wdt gpio qei imu accel)
  add_subdirectory(drivers/${part})
endforeach()
add_subdirectory(board/core)
foreach(part uart16550 sja1000 intc timer wdt gpio qei imu accel rv32)
  add_subdirectory(board/${part})
endforeach()
if(TARGET cpsdrive_rtl_models)
  add_subdirectory(board/cosim)  # the Verilated RTL behind the models' register interface
endif()
add_subdirectory(app)
add_subdirectory(board/ecu)  # the assembled ECU board: every model mapped, the firmware on top
add_subdirectory(rv32)
