#!/bin/sh
# Runs inside User-Mode Linux (scripts/uml/run-in-uml.sh): vcan0 becomes classic CAN (MTU 16; vcan
# starts with CAN FD's 72), vcan1 stays CAN FD (MTU 72), vcan2 is taken down, then the SocketCAN test
# program runs with its arguments.
set -eu
ip link set vcan0 down
ip link set vcan0 mtu 16
ip link set vcan0 up
ip link set vcan1 down
ip link set vcan1 mtu 72
ip link set vcan1 up
ip link set vcan2 down
exec "$@"
