#!/bin/sh
# signal_when_ready.sh PID SIGNAL SECONDS: waits until process PID catches
# SIGINT, SIGTERM and SIGHUP (its stop handlers are installed: /proc/PID/status,
# SigCgt), at most 120 s, then SECONDS more, then sends it SIGNAL.
# A signal sent after a fixed sleep alone races with the program's start: on a
# busy machine it can arrive before the handlers are there, and the default
# action kills the program with the very exit status (128 + signal) a handled
# stop has, while leaving none of its files.
# Exit 1 (and no signal) if PID ends or never installs the handlers.
pid=$1 signal=$2 seconds=$3
i=0
while :; do
  mask=$(sed -n 's/^SigCgt:[[:space:]]*//p' "/proc/$pid/status" 2>/dev/null)
  [ -n "$mask" ] || { echo "signal_when_ready.sh: process $pid is gone" >&2; exit 1; }
  # SIGHUP (1), SIGINT (2), SIGTERM (15): bits 0, 1 and 14.
  [ $((0x$mask & 0x4003)) -eq $((0x4003)) ] && break
  i=$((i + 1))
  [ $i -le 2400 ] || { echo "signal_when_ready.sh: process $pid installed no stop handlers in 120 s" >&2; exit 1; }
  sleep 0.05
done
sleep "$seconds"
kill "-$signal" "$pid"
