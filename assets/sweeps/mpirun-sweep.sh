#!/bin/bash
# A granmovie sweep under Open MPI's mpirun, for job scripts that requeue on
# 143 (SIGTERM) or 130 (SIGINT): mpirun-sweep.sh SWEEP.toml DIR [NP]
# Given SIGTERM or SIGINT, mpirun stops the ranks (their runs close their
# files) but itself exits 1 whatever they return; this script passes the
# signal on to mpirun, waits for it, and exits 128 + the signal's number when
# the sweep stopped, else with mpirun's own status (0 when the sweep finished
# before the signal took effect). Without NP, mpirun takes the allocation's
# slots. DIR must be on a file system every node sees.
set -u
[ $# -ge 2 ] && [ $# -le 3 ] || { echo "usage: mpirun-sweep.sh SWEEP.toml DIR [NP]" >&2; exit 2; }
np=()
[ $# -eq 3 ] && np=(-np "$3")
signalled=0
mpirun "${np[@]}" granmovie sweep "$1" -o "$2" &
launcher=$!
trap 'signalled=143; kill -TERM $launcher 2>/dev/null' TERM
trap 'signalled=130; kill -INT $launcher 2>/dev/null' INT
# wait returns early (above 128) when a trapped signal arrives: wait again
# until mpirun itself has ended.
while :; do
  wait $launcher; code=$?
  kill -0 $launcher 2>/dev/null || break
done
[ $signalled -ne 0 ] && [ $code -ne 0 ] && exit $signalled
exit $code
