# Catch2 suites per component and integration tests; every test carries a component label.
add_subdirectory(base)
add_subdirectory(hls)
add_subdirectory(sim)
add_subdirectory(host)
add_subdirectory(can)
add_subdirectory(can_bus)
add_subdirectory(uml)
add_subdirectory(can_bench)
