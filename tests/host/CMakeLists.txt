# Tests of host/: the SCR protocol (scr/, label scr) and the cpsdrive CLI's commands (cli/ and below,
# label cli).
add_subdirectory(scr)

# Command-line errors: exit non-zero (2) with a message naming the problem.
cpsdrive_add_expected_failure(scr_server_port_not_a_number LABEL cli
  REGEX "--port: value 'abc' is not an integer"
  COMMAND $<TARGET_FILE:cpsdrive> scr-server --port abc)
cpsdrive_add_expected_failure(scr_server_port_out_of_range LABEL cli
  REGEX "--port: value 70000 not in range \\[0, 65535\\]"
  COMMAND $<TARGET_FILE:cpsdrive> scr-server --port 70000)
cpsdrive_add_expected_failure(scr_server_unknown_option LABEL cli
  REGEX "unknown option '--frobnicate'"
  COMMAND $<TARGET_FILE:cpsdrive> scr-server --frobnicate 1)
cpsdrive_add_expected_failure(cli_unknown_command LABEL cli
  REGEX "unknown command 'teleport'"
  COMMAND $<TARGET_FILE:cpsdrive> teleport)
cpsdrive_add_expected_failure(scr_server_unknown_track LABEL cli
  REGEX "--track: unknown value 'moon' \\(one of: oval, road\\)"
  COMMAND $<TARGET_FILE:cpsdrive> scr-server --track moon)
cpsdrive_add_expected_failure(scr_server_missing_value LABEL cli
  REGEX "--seed: needs a value"
  COMMAND $<TARGET_FILE:cpsdrive> scr-server --seed)

# `cpsdrive render`: a short episode into the build folder (frames + overview), and its usage errors.
cpsdrive_add_program_test(render_runs LABEL cli
  COMMAND $<TARGET_FILE:cpsdrive> render --steps 50 --every 10 --size 320x240 --track road --weather rain
          --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/render-out)
cpsdrive_add_expected_failure(render_rejects_bad_flag LABEL cli
  REGEX "unknown option '--bogus'"
  COMMAND $<TARGET_FILE:cpsdrive> render --bogus)
cpsdrive_add_expected_failure(render_rejects_bad_size LABEL cli
  REGEX "--size: expected WxH"
  COMMAND $<TARGET_FILE:cpsdrive> render --size 640)
cpsdrive_add_expected_failure(render_rejects_bad_weather LABEL cli
  REGEX "--weather: unknown value 'snow' \\(one of: clear, rain, fog\\)"
  COMMAND $<TARGET_FILE:cpsdrive> render --weather snow)
cpsdrive_add_expected_failure(render_rejects_bad_mpp LABEL cli
  REGEX "--mpp: value 'x1' is not a number"
  COMMAND $<TARGET_FILE:cpsdrive> render --mpp x1)

# `cpsdrive drive`: a demonstration log of 200 steps, then its CSV is checked by an independent reader.
cpsdrive_add_program_test(drive_writes_demonstration LABEL cli
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_demonstration.py $<TARGET_FILE:cpsdrive>
          ${CMAKE_CURRENT_BINARY_DIR}/demonstration.csv)
cpsdrive_add_expected_failure(drive_rejects_unwritable_path LABEL cli
  REGEX "no-such-folder/x\\.csv': cannot create .*No such file or directory"
  COMMAND $<TARGET_FILE:cpsdrive> drive --steps 10 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/no-such-folder/x.csv)
# An episode the reference driver ends off the road (a 0.6 s actuation delay on the road course, seed
# 0: off the road at step 583) exits 1 and says why (issue 9: it used to exit 0, "episode ended early").
cpsdrive_add_expected_failure(drive_off_road_exits_1_with_the_reason LABEL cli
  REGEX "LEFT THE ROAD, episode ended early: off road"
  COMMAND $<TARGET_FILE:cpsdrive> drive --steps 3000 --quiet --delay 30 --track road
          --out ${CMAKE_CURRENT_BINARY_DIR}/off-road.csv)
cpsdrive_add_expected_failure(drive_rejects_bad_delay LABEL cli
  REGEX "--delay: value 51 not in range \\[0, 50\\]"
  COMMAND $<TARGET_FILE:cpsdrive> drive --delay 51)
cpsdrive_add_expected_failure(scr_server_unknown_weather LABEL cli
  REGEX "--weather: unknown value 'snow' \\(one of: clear, rain, fog, random\\)"
  COMMAND $<TARGET_FILE:cpsdrive> scr-server --weather snow)

# The CLI as programs: --help, exit codes, messages, --json (tests/host/cli/).
add_subdirectory(cli)
add_subdirectory(rl)     # the RL trainer core and its CartPole-v1 check (label rl)
add_subdirectory(monitor)  # `cpsdrive monitor` and host/monitor: the ECU's UART telemetry (label monitor)
add_subdirectory(hil)    # the HIL gateway, cpsdrive-ecu and cpsdrive hil (label hil; SocketCAN runs inside UML)
