# Catch2 suites per component and integration tests; every test carries a component label.
add_subdirectory(base)
add_subdirectory(hls)
add_subdirectory(sim)
add_subdirectory(host)
add_subdirectory(firmware)   # firmware/can: the message set, its generated codec, E2E (label firmware)
add_subdirectory(host/can)   # the host CAN layer and the CAN bench (labels can, uml)
add_subdirectory(uml)
if(TARGET cpsdrive_rtl_models)
  add_subdirectory(rtl)  # rtl/: lint, test benches, the drivers' tests on the RTL, synthesis (label rtl)
endif()
# The replay of the fuzz targets' seed corpora and regression inputs (label fuzz). Not in the sanitizer
# build: the fuzz stage of scripts/test.sh builds every target with clang, ASan and UBSan and replays
# the same inputs before it fuzzes, so here it would only repeat that.
if(NOT CPSDRIVE_SANITIZE)
  add_subdirectory(fuzz)
endif()
