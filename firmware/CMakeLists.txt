# firmware/: the soft microcontroller's portable core (freestanding C-style C++, C headers only).
# So far: the vehicle CAN message set (the host <-> ECU contract: can/cpsdrive.dbc, from which the codec
# is generated at build time) and the E2E protection. Host code links these same libraries, so both
# sides share one definition.

# Flags of every portable firmware source. -nostdinc++ removes the C++ standard library's include
# directories: a stray <cstdint> or <array> fails to compile here, natively, long before the rv32
# toolchain (which has no C++ standard library) would notice. The flags are PRIVATE: they describe
# how the firmware is compiled, not how its (hosted) users are.
function(cpsdrive_fw_freestanding target)
  cpsdrive_warnings(${target})
  target_compile_options(${target} PRIVATE -ffreestanding -fno-exceptions -fno-rtti -nostdinc++)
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
