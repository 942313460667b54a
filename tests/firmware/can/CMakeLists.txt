# Tests of the CAN message set (label firmware): E2E, the generated codec (raw and physical paths), the
# checked receive, bit-time arithmetic, the DBC against the generated tables (own reader), an
# independent decode with canmatrix, the generator's determinism, a DBC change that regenerates a
# working codec with no hand edit, and the tie of the observation / beam / action sizes across sim,
# hls and the message set.
set(cpsdrive_dbc ${CPSDRIVE_DBC_FILE})

cpsdrive_add_catch_test(test_can_e2e LABEL firmware SOURCES test_e2e.cpp LIBS cpsdrive_fw_e2e)
cpsdrive_add_catch_test(test_can_messages LABEL firmware SOURCES test_can_messages.cpp LIBS cpsdrive_fw_messages)
cpsdrive_add_catch_test(test_can_raw LABEL firmware SOURCES test_can_raw.cpp LIBS cpsdrive_fw_can)
cpsdrive_add_catch_test(test_can_bits LABEL firmware SOURCES test_can_bits.cpp LIBS cpsdrive_fw_messages)
cpsdrive_add_catch_test(test_can_rx LABEL firmware SOURCES test_can_rx.cpp LIBS cpsdrive_fw_messages)
cpsdrive_add_catch_test(test_can_dbc LABEL firmware SOURCES test_dbc_consistency.cpp dbc_reader.cpp
                        LIBS cpsdrive_fw_messages)
target_compile_definitions(test_can_dbc PRIVATE CPSDRIVE_DBC_FILE="${cpsdrive_dbc}")
# GCC 12 reports -Wmaybe-uninitialized inside libstdc++'s <regex> (std::function in the NFA states)
# when optimising with the sanitizers on: a false positive in the standard headers, not in this file.
set_source_files_properties(dbc_reader.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)

add_executable(can_encode_examples encode_examples.cpp)
target_link_libraries(can_encode_examples PRIVATE cpsdrive_fw_messages)
cpsdrive_warnings(can_encode_examples)

# canmatrix comes from Debian's python3-canmatrix, which only Debian's own interpreter sees (the
# python3 first on PATH may be a separate build): CPSDRIVE_CANMATRIX_PYTHON (/usr/bin/python3).
set(cpsdrive_canmatrix_check ${CMAKE_CURRENT_SOURCE_DIR}/check_with_canmatrix.py)
cpsdrive_add_program_test(canmatrix_decodes_codec_frames LABEL firmware
                          COMMAND ${CPSDRIVE_CANMATRIX_PYTHON} ${cpsdrive_canmatrix_check} ${cpsdrive_dbc}
                                  $<TARGET_FILE:can_encode_examples>)
# The same check must fail, naming the mismatch, when one printed value is off by two steps.
cpsdrive_add_expected_failure(canmatrix_check_detects_mismatch LABEL firmware REGEX "MISMATCH ACTUATION.steer"
                              COMMAND ${CPSDRIVE_CANMATRIX_PYTHON} ${cpsdrive_canmatrix_check} ${cpsdrive_dbc}
                                      $<TARGET_FILE:can_encode_examples> --perturb)

# ---------------------------------------------------------------- the generator
# Deterministic: two runs on the DBC give byte-identical files, identical to what the build compiled.
cpsdrive_add_program_test(can_generator_is_deterministic LABEL firmware
  COMMAND ${CMAKE_COMMAND} -DPYTHON=${CPSDRIVE_CANMATRIX_PYTHON} -DGENERATOR=${CPSDRIVE_CAN_GENERATOR}
          -DDBC=${cpsdrive_dbc} -DBUILT=${PROJECT_BINARY_DIR}/firmware/generated
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/determinism -P ${CMAKE_CURRENT_SOURCE_DIR}/generator_determinism.cmake)
# A DBC the code cannot honour is refused at generation with the message and signal named.
cpsdrive_add_expected_failure(can_generator_rejects_overlap LABEL firmware
  REGEX "SENSOR_GAP\\.rel_speed: overlaps another signal"
  COMMAND ${CMAKE_COMMAND} -DPYTHON=${CPSDRIVE_CANMATRIX_PYTHON} -DGENERATOR=${CPSDRIVE_CAN_GENERATOR}
          -DDBC=${cpsdrive_dbc} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/overlap -DMUTATION=overlap
          -P ${CMAKE_CURRENT_SOURCE_DIR}/mutate_and_generate.cmake)

# A changed DBC (a signal added to SENSOR_GAP, SENSOR_ENCODER_IMU.accel_lat moved and shrunk), copied
# and mutated at build time, regenerates a codec that the round-trip test below compiles against with
# no hand edit anywhere: the same generator, the same firmware sources, only the DBC differs.
set(mutant_dbc ${CMAKE_CURRENT_BINARY_DIR}/mutant/cpsdrive_mutant.dbc)
add_custom_command(OUTPUT ${mutant_dbc}
  COMMAND ${CMAKE_COMMAND} -DIN=${cpsdrive_dbc} -DOUT=${mutant_dbc} -P ${CMAKE_CURRENT_SOURCE_DIR}/mutant_dbc.cmake
  DEPENDS ${cpsdrive_dbc} ${CMAKE_CURRENT_SOURCE_DIR}/mutant_dbc.cmake
  COMMENT "Mutating a copy of the DBC (add a signal, move one)" VERBATIM)
cpsdrive_add_can_db(cpsdrive_mutant DBC ${mutant_dbc} OUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/mutant/generated)
cpsdrive_add_catch_test(test_can_dbc_mutation LABEL firmware SOURCES test_dbc_mutation.cpp
                        LIBS cpsdrive_mutant_messages)

# ---------------------------------------------------------------- one contract across the parts
# Observation size, beam count and action count of sim's environment, hls' network and the message
# set: static_asserts, so a change to one side alone stops the build (and the test checks at run time).
cpsdrive_add_catch_test(test_contract_sizes LABEL firmware SOURCES test_contract_sizes.cpp
                        LIBS cpsdrive_fw_messages cpsdrive_sim_headers cpsdrive_hls)
# The proof that it does: the same translation unit compiled against codecs generated from DBC copies
# with one beam fewer / one action more must fail to compile, naming the broken tie.
get_target_property(contract_sim_includes cpsdrive_sim_headers INTERFACE_INCLUDE_DIRECTORIES)
get_target_property(contract_hls_includes cpsdrive_hls INTERFACE_INCLUDE_DIRECTORIES)
get_target_property(contract_base_includes cpsdrive_base INTERFACE_INCLUDE_DIRECTORIES)
string(REPLACE ";" "|" contract_includes
       "${contract_sim_includes};${contract_hls_includes};${contract_base_includes};${PROJECT_SOURCE_DIR}/firmware/include")
foreach(mutation beam action observation)
  if(mutation STREQUAL "beam")
    set(regex "beam count")
  elseif(mutation STREQUAL "action")
    set(regex "action count")
  else()
    set(regex "observation size")
  endif()
  cpsdrive_add_expected_failure(contract_breaks_on_dbc_${mutation}_change LABEL firmware
    REGEX "${regex}"
    COMMAND ${CMAKE_COMMAND} -DPYTHON=${CPSDRIVE_CANMATRIX_PYTHON} -DGENERATOR=${CPSDRIVE_CAN_GENERATOR}
            -DDBC=${cpsdrive_dbc} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/contract_${mutation} -DMUTATION=${mutation}
            -DCXX=${CMAKE_CXX_COMPILER} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/test_contract_sizes.cpp
            "-DINCLUDES=${contract_includes}" -P ${CMAKE_CURRENT_SOURCE_DIR}/mutate_and_generate.cmake)
endforeach()
# And a change on the other sides alone (sim's action count, hls' input width), simulated by the same
# translation unit's override macros, must fail as well.
foreach(side CPSDRIVE_CONTRACT_SIM_ACTIONS=10 CPSDRIVE_CONTRACT_HLS_INPUTS=17)
  string(REGEX REPLACE "=.*" "" side_name ${side})
  if(side_name STREQUAL "CPSDRIVE_CONTRACT_SIM_ACTIONS")
    set(regex "action count")
  else()
    set(regex "observation size")
  endif()
  cpsdrive_add_expected_failure(contract_breaks_on_${side_name} LABEL firmware
    REGEX "${regex}"
    COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/test_contract_sizes.cpp
            "-DINCLUDES=${contract_includes}|${PROJECT_BINARY_DIR}/firmware/generated/include" -DDEFINE=${side}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/mutate_and_generate.cmake)
endforeach()
# The control of the two above: unmutated, the same compile through the same script succeeds, so the
# failures above come from the broken tie and not from the way the file is compiled.
cpsdrive_add_program_test(contract_compiles_unmutated LABEL firmware
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/test_contract_sizes.cpp
          "-DINCLUDES=${contract_includes}|${PROJECT_BINARY_DIR}/firmware/generated/include"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/mutate_and_generate.cmake)

# The raw path's no-floating-point guarantee is enforced, not assumed: with the flags cpsdrive_fw_can is
# compiled with, the physical path's source (which computes in double) must fail to compile.
if(CPSDRIVE_HAVE_GENERAL_REGS_ONLY)
  cpsdrive_add_expected_failure(raw_path_flags_reject_floating_point LABEL firmware
    REGEX "SSE disabled"
    COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -O2 -S -o ${CMAKE_CURRENT_BINARY_DIR}/can_phys_no_fp.s
            -mgeneral-regs-only -ffreestanding -nostdinc++ -I${PROJECT_BINARY_DIR}/firmware/generated/include
            -I${PROJECT_SOURCE_DIR}/firmware/include ${PROJECT_SOURCE_DIR}/firmware/src/can_phys.cpp)
endif()

# The same guarantee for the real target: the raw path (generated raw codec, packing, checked receive,
# E2E) built for the soft MCU (rv32imc, no FPU) needs no soft-float routine; the physical path does.
find_program(CPSDRIVE_RV32_CXX riscv64-unknown-elf-g++)
find_program(CPSDRIVE_RV32_NM riscv64-unknown-elf-nm)
set(rv32_includes "${PROJECT_BINARY_DIR}/firmware/generated/include|${PROJECT_SOURCE_DIR}/firmware/include")
set(fw_src ${PROJECT_SOURCE_DIR}/firmware/src)
cpsdrive_add_program_test(raw_path_builds_for_rv32_without_float LABEL firmware
  COMMAND ${CMAKE_COMMAND} -DCXX=${CPSDRIVE_RV32_CXX} -DNM=${CPSDRIVE_RV32_NM} "-DINCLUDES=${rv32_includes}"
          "-DSOURCES=${PROJECT_BINARY_DIR}/firmware/generated/can_db_raw.cpp|${fw_src}/can_pack.cpp|${fw_src}/can_rx.cpp|${fw_src}/e2e.cpp"
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/rv32_raw -P ${CMAKE_CURRENT_SOURCE_DIR}/rv32_no_float.cmake)
cpsdrive_add_expected_failure(phys_path_needs_float_on_rv32 LABEL firmware
  REGEX "can_db_phys: needs soft-float"
  COMMAND ${CMAKE_COMMAND} -DCXX=${CPSDRIVE_RV32_CXX} -DNM=${CPSDRIVE_RV32_NM} "-DINCLUDES=${rv32_includes}"
          "-DSOURCES=${PROJECT_BINARY_DIR}/firmware/generated/can_db_phys.cpp"
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/rv32_phys -P ${CMAKE_CURRENT_SOURCE_DIR}/rv32_no_float.cmake)
