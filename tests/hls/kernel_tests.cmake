# Unit tests of the DDQN kernel and its golden model, the C-simulation test bench, and the
# proof that the test bench fails when a golden value is perturbed.
cpsdrive_add_catch_test(hls_kernel_tests LABEL hls
  SOURCES test_qnet_forward.cpp test_qnet_backward.cpp test_ddqn_update.cpp test_weight_image.cpp
          test_fpga_estimate.cpp test_train_convergence.cpp
  LIBS cpsdrive_golden)

cpsdrive_add_program_test(csim_testbench LABEL hls COMMAND $<TARGET_FILE:cpsdrive-hls-csim> --states 10000)
cpsdrive_add_expected_failure(csim_testbench_fails_on_perturbed_golden LABEL hls
  REGEX "\\[FAIL\\] forward: max \\|Q - Q_float\\|"
  COMMAND $<TARGET_FILE:cpsdrive-hls-csim> --states 200 --perturb-golden 123:0.05)
cpsdrive_add_expected_failure(csim_testbench_rejects_bad_flag LABEL hls
  REGEX "unknown option '--bogus'"
  COMMAND $<TARGET_FILE:cpsdrive-hls-csim> --bogus)
cpsdrive_add_expected_failure(csim_testbench_rejects_negative_count LABEL hls
  REGEX "--states: value '-5' is not a whole number"
  COMMAND $<TARGET_FILE:cpsdrive-hls-csim> --states -5)
