# base/: the small header-only helpers that sim/, hls/golden and host/ share, so each exists once:
# the seeded random stream and its normal draw, angle wrapping, argument checks, atomic output files,
# nearest-rank percentiles.
# Never used by the synthesizable kernel (hls/include, hls/src) or the freestanding firmware: this is
# hosted C++ with exceptions and the standard library.
add_library(cpsdrive_base INTERFACE)
target_include_directories(cpsdrive_base INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
