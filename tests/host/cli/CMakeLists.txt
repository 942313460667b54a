# The command lines of `cpsdrive` and the hls tools, run as programs (label cli): --help, exit codes
# and messages of bad command lines, and the --json documents.
cpsdrive_add_catch_test(cli_tests LABEL cli
  SOURCES test_cli_usage.cpp test_cli_json.cpp run_program.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE
  CPSDRIVE_EXE="$<TARGET_FILE:cpsdrive>"
  HLS_CSIM_EXE="$<TARGET_FILE:cpsdrive-hls-csim>"
  HLS_ESTIMATE_EXE="$<TARGET_FILE:cpsdrive-hls-estimate>")
# The test runs the programs: build them first when only cli_tests is asked for.
add_dependencies(cli_tests cpsdrive cpsdrive-hls-csim cpsdrive-hls-estimate)

# `cpsdrive scr-server --json` driven by a plain UDP client: the counters at shutdown as JSON.
cpsdrive_add_program_test(scr_server_json LABEL cli
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scr_server_json.py $<TARGET_FILE:cpsdrive>)

# Output files: a refused run leaves the old output, modes are kept, FIFOs stay FIFOs, directories are
# refused, no temp file is left (base/include/cpsdrive/base/atomic_file.hpp).
cpsdrive_add_program_test(outputs_are_safe LABEL cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/outputs_are_safe.sh $<TARGET_FILE:cpsdrive> $<TARGET_FILE:cpsdrive-hls-csim>)

# Standard output that cannot be written (/dev/full, closed): every program fails with a message.
cpsdrive_add_program_test(stdout_errors_fail LABEL cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stdout_errors_fail.sh $<TARGET_FILE:cpsdrive> $<TARGET_FILE:cpsdrive-hls-csim>
          $<TARGET_FILE:cpsdrive-hls-estimate>)

# train's configuration files, validation, checkpoints, resume and SIGINT (docs/training.md).
cpsdrive_add_program_test(train_resume LABEL cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/train_resume.sh $<TARGET_FILE:cpsdrive>)

# scripts/plot-figures.py (matplotlib, Debian python3-matplotlib) on a small real experiment folder.
cpsdrive_add_program_test(plot_figures LABEL cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plot_figures.sh $<TARGET_FILE:cpsdrive> ${PROJECT_SOURCE_DIR}/scripts/plot-figures.py)

# The committed default weights (host/weights/) reproduce their recorded metrics bit for bit
# (scripts/record-default-weights.sh wrote them; docs/training.md).
foreach(network default16 paper12)
  cpsdrive_add_program_test(default_weights_${network} LABEL cli
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/default_weights.sh $<TARGET_FILE:cpsdrive>
            ${PROJECT_SOURCE_DIR}/host/weights/${network}.img ${PROJECT_SOURCE_DIR}/host/weights/${network}.eval.json
            ${network})
endforeach()
