# Code generation of the CAN message set from its DBC (firmware/can/gen_can_db.py, docs/can-messages.md).
#
# cpsdrive_add_can_db(<prefix> DBC <file> OUT_DIR <dir>)
#   Generates <dir>/include/cpsdrive/fw/can_db.h, <dir>/can_db_raw.cpp and <dir>/can_db_phys.cpp from the
#   DBC at build time (re-run whenever the DBC or the generator changes), and builds two freestanding
#   static libraries on them:
#     <prefix>_can       the integer-only path: generated raw codec, bit packing, checked receive
#                        (compiled without floating-point registers where the compiler can enforce it)
#     <prefix>_messages  the physical path on top (float scaling, generic table-driven layer)
#   The firmware calls it once for firmware/can/cpsdrive.dbc (prefix cpsdrive_fw); tests call it for
#   mutated copies of the DBC to show that a DBC change alone regenerates a working codec.
include_guard(GLOBAL)
include(CheckCXXCompilerFlag)

# canmatrix is Debian's python3-canmatrix, which only Debian's own interpreter sees (the python3 first
# on PATH may be a separate build): hence /usr/bin/python3 by default.
set(CPSDRIVE_CANMATRIX_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python interpreter that can import canmatrix (generates the CAN codec from the DBC)")
execute_process(COMMAND ${CPSDRIVE_CANMATRIX_PYTHON} -c "import canmatrix.formats"
                RESULT_VARIABLE cpsdrive_canmatrix_rc OUTPUT_QUIET ERROR_QUIET)
if(NOT cpsdrive_canmatrix_rc EQUAL 0)
  message(FATAL_ERROR "'${CPSDRIVE_CANMATRIX_PYTHON}' cannot import canmatrix, which generates the CAN codec "
                      "from firmware/can/cpsdrive.dbc: install python3-canmatrix (scripts/install-deps.sh) or "
                      "set CPSDRIVE_CANMATRIX_PYTHON to an interpreter that has it")
endif()
set(CPSDRIVE_CAN_GENERATOR ${PROJECT_SOURCE_DIR}/firmware/can/gen_can_db.py CACHE INTERNAL "")

# -mgeneral-regs-only (GCC on x86-64) makes any floating-point code in a translation unit a compile
# error: the native build then proves what the rv32 build needs, that the raw path has no float in it.
check_cxx_compiler_flag(-mgeneral-regs-only CPSDRIVE_HAVE_GENERAL_REGS_ONLY)

function(cpsdrive_add_can_db prefix)
  cmake_parse_arguments(ARG "" "DBC;OUT_DIR" "" ${ARGN})
  if(NOT ARG_DBC OR NOT ARG_OUT_DIR)
    message(FATAL_ERROR "cpsdrive_add_can_db(${prefix}): DBC and OUT_DIR are required")
  endif()
  set(header ${ARG_OUT_DIR}/include/cpsdrive/fw/can_db.h)
  set(raw ${ARG_OUT_DIR}/can_db_raw.cpp)
  set(phys ${ARG_OUT_DIR}/can_db_phys.cpp)
  add_custom_command(
    OUTPUT ${header} ${raw} ${phys}
    COMMAND ${CPSDRIVE_CANMATRIX_PYTHON} ${CPSDRIVE_CAN_GENERATOR} ${ARG_DBC} ${ARG_OUT_DIR}
    DEPENDS ${ARG_DBC} ${CPSDRIVE_CAN_GENERATOR}
    COMMENT "Generating the CAN codec from ${ARG_DBC}"
    VERBATIM)
  set(fw ${PROJECT_SOURCE_DIR}/firmware)

  add_library(${prefix}_can STATIC ${raw} ${header} ${fw}/src/can_pack.cpp ${fw}/src/can_rx.cpp)
  target_include_directories(${prefix}_can PUBLIC ${ARG_OUT_DIR}/include ${fw}/include)
  target_link_libraries(${prefix}_can PUBLIC cpsdrive_fw_e2e)
  cpsdrive_fw_freestanding(${prefix}_can)
  if(CPSDRIVE_HAVE_GENERAL_REGS_ONLY)
    target_compile_options(${prefix}_can PRIVATE -mgeneral-regs-only)
  endif()

  add_library(${prefix}_messages STATIC ${phys} ${fw}/src/can_phys.cpp)
  target_link_libraries(${prefix}_messages PUBLIC ${prefix}_can)
  cpsdrive_fw_freestanding(${prefix}_messages)
endfunction()
