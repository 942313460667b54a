# Tests of host/scr (label scr): the SCR message codec, the bridge between the world and the SCR
# messages, the UDP server over real loopback datagrams, and the real `cpsdrive scr-server` program
# driven by an independent snakeoil-style Python client.
cpsdrive_add_catch_test(scr_codec_tests LABEL scr
  SOURCES test_scr_codec.cpp
  LIBS cpsdrive_host_scr)

# The bridge between the world and the SCR messages (pure functions).
cpsdrive_add_catch_test(scr_bridge_tests LABEL scr
  SOURCES test_scr_bridge.cpp
  LIBS cpsdrive_host_scr)

# The UDP server, over real loopback datagrams from a plain POSIX test client.
cpsdrive_add_catch_test(scr_server_tests LABEL scr
  SOURCES test_scr_server.cpp scr_test_client.cpp
  LIBS cpsdrive_host_scr)
target_include_directories(scr_server_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The real `cpsdrive scr-server` program driven by an independent snakeoil-style Python client.
cpsdrive_add_program_test(scr_server_snakeoil_client LABEL scr
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scr_snakeoil_client.py $<TARGET_FILE:cpsdrive> 400)
