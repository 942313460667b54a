# `cpsdrive can-bench` on real vcan inside User-Mode Linux (label uml): raw vs project round trips,
# lossless throughput, control-step bus load; fails on loss, E2E errors or a p50 overhead of the
# project's path over raw CAN_RAW above 25 %. That is a ratio of two workloads measured interleaved in
# the same boot, so a slower machine slows both alike; it is measured at 0.4-1.4 %, and the guard sits
# well above the 10 % goal so that noise never decides it (the goal itself is checked by the figures
# in docs/can-bench.md, from the benchmark command). The CLI carries
# ASan in sanitizer builds and ASan cannot run inside UML, so it runs in the default preset only.
if(NOT CPSDRIVE_SANITIZE)
  cpsdrive_add_uml_test(can_bench VCAN 1 TIMEOUT 180
    COMMAND $<TARGET_FILE:cpsdrive> can-bench --round-trips 1000 --frames 20000 --max-overhead 25)
endif()
