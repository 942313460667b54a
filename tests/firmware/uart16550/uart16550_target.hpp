// Which UART the driver tests run on: the C++ model, or (built with CPSDRIVE_DRIVER_TEST_RTL, the rtl
// label's copy of the same tests) the Verilated RTL behind the same register interface and host side.
#pragma once

#if CPSDRIVE_DRIVER_TEST_RTL
#include "cpsdrive/board/cosim/uart16550_rtl.hpp"
using uart_under_test = cpsdrive::board::cosim::uart16550_rtl;
#else
#include "cpsdrive/board/uart16550_model.hpp"
using uart_under_test = cpsdrive::board::uart16550_model;
#endif
