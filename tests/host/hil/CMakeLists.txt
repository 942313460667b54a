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
