# Tests of the host's CAN layer (host/include/cpsdrive/host/can, host/src/can): frames, candump -L logs,
# the in-process bus, the bus handing out the message set's frames (label can). The SocketCAN back end's
# tests run inside User-Mode Linux (label uml); the can-bench run is in bench.cmake.
cpsdrive_add_catch_test(can_bus_tests LABEL can
  SOURCES test_can_frame.cpp test_candump_log.cpp test_inproc_bus.cpp test_socketcan_open.cpp
          test_log_replay.cpp
  LIBS cpsdrive_host_can)

# The SocketCAN back end on real vcan interfaces inside User-Mode Linux: one boot, the whole program.
# AddressSanitizer cannot run in the UML guest (docs/uml-harness.md): in sanitizer builds the guest
# program compiles the CAN layer's own sources without ASan (UBSan stays on) instead of linking the
# ASan-built libraries.
add_executable(can_socketcan_tests test_socketcan.cpp)
cpsdrive_warnings(can_socketcan_tests)
if(CPSDRIVE_SANITIZE)
  set(guest_sources)
  foreach(lib cpsdrive_host_can cpsdrive_fw_messages cpsdrive_fw_can cpsdrive_fw_e2e)
    get_target_property(lib_sources ${lib} SOURCES)
    get_target_property(lib_dir ${lib} SOURCE_DIR)
    foreach(src ${lib_sources})
      if(NOT IS_ABSOLUTE ${src})
        set(src ${lib_dir}/${src})
      endif()
      list(APPEND guest_sources ${src})
    endforeach()
  endforeach()
  target_sources(can_socketcan_tests PRIVATE ${guest_sources})
  get_target_property(fw_can_includes cpsdrive_fw_can INCLUDE_DIRECTORIES)  # firmware + generated headers
  target_include_directories(can_socketcan_tests PRIVATE ${PROJECT_SOURCE_DIR}/host/include ${fw_can_includes})
  add_dependencies(can_socketcan_tests cpsdrive_fw_can)  # the generated codec exists before it compiles
  target_link_libraries(can_socketcan_tests PRIVATE Catch2::Catch2WithMain Boost::headers Threads::Threads)
  cpsdrive_uml_guest_program(can_socketcan_tests)
else()
  target_link_libraries(can_socketcan_tests PRIVATE Catch2::Catch2WithMain cpsdrive_host_can)
endif()
cpsdrive_add_uml_test(socketcan VCAN 3 TIMEOUT 120
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/socketcan_in_uml.sh $<TARGET_FILE:can_socketcan_tests>)

# The `cpsdrive` command line inside UML, against can-utils and canmatrix. The CLI links most of the
# project; in sanitizer builds it carries ASan and cannot start in the guest, so these run in the
# default (release) build of the same test command only.
if(NOT CPSDRIVE_SANITIZE)
  # can-dump / can-replay against cansend, candump -L and canplayer.
  cpsdrive_add_uml_test(can_utils_interop VCAN 1 TIMEOUT 90
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/can_utils_interop.sh $<TARGET_FILE:cpsdrive>)
  # cansend-injected frames (valid, stale, bad CRC, wrong length, unknown id, jump) -> the verdicts.
  cpsdrive_add_uml_test(rx_injection VCAN 1 TIMEOUT 90
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/rx_injection.sh $<TARGET_FILE:cpsdrive>)
  # Frames the project encodes and sends, captured by candump, decoded by canmatrix from the DBC.
  cpsdrive_add_uml_test(capture_canmatrix VCAN 1 TIMEOUT 90
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/capture_canmatrix.sh $<TARGET_FILE:cpsdrive> $<TARGET_FILE:can_encode_examples>
            ${PROJECT_SOURCE_DIR}/firmware/can/cpsdrive.dbc ${PROJECT_SOURCE_DIR}/tests/firmware/can/check_with_canmatrix.py)
else()
  message(STATUS "cpsdrive: the CLI's UML tests (can_utils_interop, rx_injection, capture_canmatrix) run in the "
                 "non-sanitizer build only: ASan cannot run inside User-Mode Linux")
endif()
cpsdrive_add_expected_failure(can_replay_needs_a_log LABEL can
  REGEX "--log is required"
  COMMAND $<TARGET_FILE:cpsdrive> can-replay)
# A directory given as the log is refused by name (it used to replay as an empty log), before any
# interface is opened.
cpsdrive_add_expected_failure(can_replay_refuses_a_directory LABEL can
  REGEX "the log '.*' is a directory"
  COMMAND $<TARGET_FILE:cpsdrive> can-replay --interface vcan0 --log ${CMAKE_CURRENT_SOURCE_DIR})
cpsdrive_add_expected_failure(can_dump_bad_count LABEL can
  REGEX "--count: value 'x' is not a non-negative integer"
  COMMAND $<TARGET_FILE:cpsdrive> can-dump --count x)
cpsdrive_add_expected_failure(can_encode_unknown_signal LABEL can
  REGEX "SENSOR_EGO has no signal 'bogus'"
  COMMAND $<TARGET_FILE:cpsdrive> can-encode --message SENSOR_EGO bogus=1)
cpsdrive_add_expected_failure(can_encode_out_of_range LABEL can
  REGEX "SENSOR_EGO.speed: 300 is outside its range"
  COMMAND $<TARGET_FILE:cpsdrive> can-encode --message SENSOR_EGO speed=300)

include(${CMAKE_CURRENT_SOURCE_DIR}/bench.cmake)
