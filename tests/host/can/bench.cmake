# `cpsdrive can-bench` on real vcan inside User-Mode Linux (label uml): raw vs project round trips,
# lossless throughput, control-step bus load; fails on loss, E2E errors or a p50 overhead of the
# project's path over raw CAN_RAW above the goal (10 %). Figures: docs/can-bench.md. The CLI carries
# ASan in sanitizer builds and ASan cannot run inside UML, so it runs in the default preset only.
if(NOT CPSDRIVE_SANITIZE)
  cpsdrive_add_uml_test(can_bench VCAN 1 TIMEOUT 180
    COMMAND $<TARGET_FILE:cpsdrive> can-bench --round-trips 1000 --frames 20000 --max-overhead 10)
endif()
