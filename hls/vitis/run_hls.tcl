# Vitis HLS flow for the cpsdrive DDQN accelerator: C simulation, C synthesis, C/RTL
# co-simulation and IP export. Run from the repository root:
#   vitis_hls -f hls/vitis/run_hls.tcl
# Optional environment: CPSDRIVE_PART (default xczu3eg-sbva484-1-i, Ultra96-V2),
# CPSDRIVE_CLOCK_NS (default 5 = 200 MHz), CPSDRIVE_STEPS (csim,csynth,cosim,export),
# EIGEN_INCLUDE (default /usr/include/eigen3, needed by the test bench's golden model),
# TB_DEPS_INCLUDE (default /usr/include: the folder holding CLI/ and nlohmann/, the test bench's
# option parsing and --json output; searched after the tool's own headers, so it shadows none).
# The kernel is compiled against the tool's own ap_fixed.h (CPSDRIVE_USE_AP_FIXED).

set part     [expr {[info exists ::env(CPSDRIVE_PART)]     ? $::env(CPSDRIVE_PART)     : "xczu3eg-sbva484-1-i"}]
set clock_ns [expr {[info exists ::env(CPSDRIVE_CLOCK_NS)] ? $::env(CPSDRIVE_CLOCK_NS) : 5}]
set steps    [expr {[info exists ::env(CPSDRIVE_STEPS)]    ? $::env(CPSDRIVE_STEPS)    : "csim,csynth,cosim,export"}]
set eigen    [expr {[info exists ::env(EIGEN_INCLUDE)]     ? $::env(EIGEN_INCLUDE)     : "/usr/include/eigen3"}]
set tb_deps  [expr {[info exists ::env(TB_DEPS_INCLUDE)]   ? $::env(TB_DEPS_INCLUDE)   : "/usr/include"}]

set kernel_flags "-std=c++17 -Ihls/include -DCPSDRIVE_USE_AP_FIXED=1"
set tb_flags     "$kernel_flags -Ihls/golden/include -Ihls/tools/include -Ibase/include -I$eigen -idirafter $tb_deps"

open_project -reset build/vitis_hls/ddqn
set_top ddqn_top
add_files hls/src/ddqn_top.cpp -cflags $kernel_flags
add_files -tb hls/tb/ddqn_csim_tb.cpp -cflags $tb_flags

open_solution -reset solution1 -flow_target vivado
set_part $part
create_clock -period $clock_ns -name default
config_interface -m_axi_addr64=false

if {[string first csim $steps] >= 0}   { csim_design -argv "--states 10000" }
if {[string first csynth $steps] >= 0} { csynth_design }
if {[string first cosim $steps] >= 0}  { cosim_design -argv "--states 200" -trace_level none }
if {[string first export $steps] >= 0} { export_design -format ip_catalog -vendor cpsdrive.org -library hls -version 0.1 }
exit
