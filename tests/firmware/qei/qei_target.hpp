// Which encoder interface the driver tests run on: the C++ model, or (built with
// CPSDRIVE_DRIVER_TEST_RTL, the rtl label's copy of the same tests) the Verilated RTL behind the same
// register interface and wheel.
#pragma once

#if CPSDRIVE_DRIVER_TEST_RTL
#include "cpsdrive/board/cosim/qei_rtl.hpp"
using qei_under_test = cpsdrive::board::cosim::qei_rtl;
#else
#include "cpsdrive/board/qei_model.hpp"
using qei_under_test = cpsdrive::board::qei_model;
#endif
