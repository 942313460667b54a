# Waiting helpers for the shell tests that run inside User-Mode Linux (sourced, POSIX sh). Each wait
# polls every 50 ms and gives up only after 30 s: far beyond what any machine needs, so a slower
# machine never changes a verdict, and a real hang still ends in a failure that says what it waited for.
# The sourcing script defines fail().

# wait_for "WHAT" COMMAND...: until COMMAND succeeds.
wait_for() {
  what=$1
  shift
  tries=0
  until "$@"; do
    tries=$((tries + 1))
    [ "$tries" -lt 600 ] || fail "$what (waited 30 s)"
    sleep 0.05
  done
}

can_receivers() { wc -l </proc/net/can/rcvlist_all; }
receivers_above() { [ "$(can_receivers)" -gt "$1" ]; }

# start_candump OUT ARGS...: `candump ARGS > OUT` in the background (its pid in $candump_pid), back once
# candump's socket is bound (a CAN_RAW receiver more in /proc/net/can/rcvlist_all): frames sent before
# that would be lost, and candump prints no "ready" line.
start_candump() {
  out=$1
  shift
  before=$(can_receivers)
  candump "$@" >"$out" &
  candump_pid=$!
  wait_for "candump $* did not bind its socket" receivers_above "$before"
}

# wait_for_line FILE TEXT WHAT: until FILE has a line containing TEXT (a program's "ready" line).
has_line() { grep -q "$2" "$1" 2>/dev/null; }
wait_for_line() { wait_for "$3: $(cat "$1" 2>/dev/null)" has_line "$1" "$2"; }
