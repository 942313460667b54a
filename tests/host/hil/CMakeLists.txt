# The HIL gateway and the ECU node (host/include/cpsdrive/host/hil, host/include/cpsdrive/host/ecu):
# Catch2 tests on the in-process bus and a scripted link (label hil; run in every preset, ASan included),
# and the SocketCAN runs of `cpsdrive hil` with cpsdrive-ecu inside User-Mode Linux (labels hil and uml).
cpsdrive_add_catch_test(hil_tests LABEL hil SOURCES test_hil_gateway.cpp LIBS cpsdrive_host_hil cpsdrive_sim_driver)
target_compile_definitions(hil_tests PRIVATE CPSDRIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The CLI carries ASan in sanitizer builds and ASan cannot run inside UML (docs/uml-harness.md): the
# two-process runs are in the default preset; the sanitizer build covers the same gateway and ECU code
# through hil_tests above.
if(NOT CPSDRIVE_SANITIZE)
  # 1500 steps over vcan0 with zero deadline misses, the same decisions and metrics as the in-process
  # run of the same seed, the bus log decoded by canmatrix from the DBC, hil-bench as a tool.
  cpsdrive_add_uml_test(hil VCAN 1 TIMEOUT 240
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_in_uml.sh $<TARGET_FILE:cpsdrive> ${CPSDRIVE_CANMATRIX_PYTHON}
            ${PROJECT_SOURCE_DIR}/firmware/can/cpsdrive.dbc ${CMAKE_CURRENT_SOURCE_DIR}/check_hil_runs.py)
  # The ECU killed mid-run, frames corrupted by cangen/cansend, the ECU reset by its switch.
  cpsdrive_add_uml_test(hil_faults VCAN 1 TIMEOUT 300
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_faults_in_uml.sh $<TARGET_FILE:cpsdrive> ${CPSDRIVE_CANMATRIX_PYTHON}
            ${PROJECT_SOURCE_DIR}/firmware/can/cpsdrive.dbc
            ${CMAKE_CURRENT_SOURCE_DIR}/check_hil_runs.py)
  # Nothing else runs beside them: a deadline is wall time, and on 2 cores a parallel build or test
  # steals the guest's only CPU.
  set_tests_properties(uml/hil uml/hil_faults PROPERTIES LABELS "hil;uml" RUN_SERIAL TRUE)
endif()

# Bad input, named: a weight image of another network, for both programs (exit 1); cpsdrive-ecu's flags
# (exit 2). cpsdrive hil's flags are in tests/host/cli/test_cli_usage.cpp with the other commands'.
cpsdrive_add_expected_failure(hil_refuses_other_network LABEL hil
  REGEX "weight image '.*paper12.img' refused: .*not the network the board's accelerator is built for"
  COMMAND $<TARGET_FILE:cpsdrive> hil --bus inproc --weights ${PROJECT_SOURCE_DIR}/host/weights/paper12.img)
cpsdrive_add_expected_failure(hil_refuses_corrupt_weights LABEL hil
  REGEX "weight image '.*cpsdrive.dbc': [0-9]+ bytes is not a whole number of 32-bit words|weight image '.*cpsdrive.dbc' refused"
  COMMAND $<TARGET_FILE:cpsdrive> hil --bus inproc --weights ${PROJECT_SOURCE_DIR}/firmware/can/cpsdrive.dbc)
cpsdrive_add_expected_failure(ecu_refuses_other_network LABEL hil
  REGEX "cpsdrive-ecu: weight image '.*paper12.img' refused"
  COMMAND $<TARGET_FILE:cpsdrive-ecu> --weights ${PROJECT_SOURCE_DIR}/host/weights/paper12.img)
cpsdrive_add_expected_failure(ecu_refuses_missing_weights LABEL hil
  REGEX "cpsdrive-ecu: weight image 'no-such.img': cannot be opened"
  COMMAND $<TARGET_FILE:cpsdrive-ecu> --weights no-such.img)
cpsdrive_add_expected_failure(ecu_rejects_bad_flag LABEL hil
  REGEX "cpsdrive-ecu: .*--bogus"
  COMMAND $<TARGET_FILE:cpsdrive-ecu> --bogus)
# Without CAN in this kernel and --no-uml, cpsdrive-ecu and cpsdrive hil say so (exit 1).
cpsdrive_add_expected_failure(ecu_without_can_names_the_interface LABEL hil
  REGEX "cpsdrive-ecu: .*vcan9"
  COMMAND $<TARGET_FILE:cpsdrive-ecu> --interface vcan9)
# The RTL switches, named when wrong: an unknown block (exit 2 for both programs), a time scale where
# the ECU runs in board time anyway.
cpsdrive_add_expected_failure(hil_rejects_unknown_rtl_block LABEL hil
  REGEX "--ecu-rtl: RTL block 'uart16650' is not one of uart, qei, gpio, all, none"
  COMMAND $<TARGET_FILE:cpsdrive> hil --bus inproc --ecu-rtl uart16650)
cpsdrive_add_expected_failure(hil_rejects_time_scale_in_process LABEL hil
  REGEX "--time-scale: the in-process ECU runs in board time already"
  COMMAND $<TARGET_FILE:cpsdrive> hil --bus inproc --time-scale 0.5)
cpsdrive_add_expected_failure(ecu_rejects_unknown_rtl_block LABEL hil
  REGEX "cpsdrive-ecu: --rtl: RTL block 'can' is not one of"
  COMMAND $<TARGET_FILE:cpsdrive-ecu> --rtl uart,can)
