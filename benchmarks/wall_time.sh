# Sourced by the benchmark scripts: wall time of one run of a command, and
# the median of three (these machines are shared, single runs vary).
seconds() {  # seconds COMMAND...
  local t0 t1
  t0=$(date +%s.%N)
  "$@" > /dev/null 2>&1
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }'
}
median3() {  # median3 COMMAND...
  { seconds "$@"; seconds "$@"; seconds "$@"; } | sort -g | sed -n 2p
}
