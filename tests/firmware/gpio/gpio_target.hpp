// Which GPIO the driver tests run on: the C++ model, or (built with CPSDRIVE_DRIVER_TEST_RTL, the rtl
// label's copy of the same tests) the Verilated RTL behind the same register interface and pins.
#pragma once

#if CPSDRIVE_DRIVER_TEST_RTL
#include "cpsdrive/board/cosim/gpio_rtl.hpp"
using gpio_under_test = cpsdrive::board::cosim::gpio_rtl;
#else
#include "cpsdrive/board/gpio_model.hpp"
using gpio_under_test = cpsdrive::board::gpio_model;
#endif
