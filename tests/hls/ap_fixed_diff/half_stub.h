// Stand-in for Vitis' hls_half.h: Xilinx's public ap_fixed headers name a `half` type.
#pragma once
class half;
