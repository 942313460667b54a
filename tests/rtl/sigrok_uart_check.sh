#!/bin/sh
# The sigrok check of the RTL UART (label rtl): the firmware sends through the Verilated UART with the
# RTL traced, then sigrok-cli's UART decoder reads `sout` from the VCD and must give the same bytes.
# usage: sigrok_uart_check.sh UART_LINE_VCD CHECKER.py WORK_DIR
set -eu
mkdir -p "$3"
"$1" "$3/uart_rtl.vcd" "$3/uart_sent.bin"
/usr/bin/python3 "$2" "$3/uart_rtl.vcd" "$3/uart_sent.bin" --baud 115200
