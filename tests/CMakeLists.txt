# Catch2 suites per component and integration tests; every test carries a component label.
add_subdirectory(base)
add_subdirectory(hls)
add_subdirectory(sim)
add_subdirectory(host)
add_subdirectory(firmware)   # firmware/can: the message set, its generated codec, E2E (label firmware)
add_subdirectory(host/can)   # the host CAN layer and the CAN bench (labels can, uml)
add_subdirectory(uml)
add_subdirectory(fuzz)       # replay of the fuzz targets' seed corpora and regression inputs (label fuzz)
