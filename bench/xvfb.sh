# Sourced by the benchmark scripts that open windows: starts Xvfb on a display it picks itself
# (-displayfd: the server takes the first free number and writes it once it accepts clients), so
# a benchmark never draws into another program's server. Sets BENCH_DISPLAY (":N") and
# BENCH_XVFB (its pid, for the caller's EXIT trap to kill).
# usage: start_xvfb WIDTHxHEIGHTxDEPTH
start_xvfb() {
  local fifo number
  fifo=$(mktemp -u /tmp/bench_xvfb.XXXXXX)
  mkfifo "$fifo"
  Xvfb -displayfd 3 -screen 0 "$1" -nolisten tcp 3>"$fifo" >/dev/null 2>&1 &
  BENCH_XVFB=$!
  if ! read -r -t 20 number <"$fifo"; then
    rm -f "$fifo"
    echo "$(basename "$0"): Xvfb did not start" >&2
    exit 2
  fi
  rm -f "$fifo"
  BENCH_DISPLAY=:$number
}
