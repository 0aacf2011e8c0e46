#!/usr/bin/env bash
# Progress where no terminal is: run and sweep with stdout sent to a log file
# print a whole progress line every --progress-every seconds (runs done,
# collisions per second, time left); 0 prints none; a negative value is
# refused. Usage: progress_cli.sh BUILD_BIN_DIR SOURCE_DIR
set -u
bin="$1/granmovie"; src="$2"
work=$(mktemp -d "${TMPDIR:-/tmp}/granmovie-progress-XXXXXX"); trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
scene="$src/assets/scenes/tests/small_mixture.toml"

# About 2 s of wall time (a Release build makes 3 s of simulated time in 0.6 s): progress lines every 0.2 s.
timeout -k 5 120 "$bin" run "$scene" -o "$work/run" --set run.duration=10 --progress-every 0.2 > "$work/run.log" 2>&1 </dev/null ||
  fail "run exited $?: $(cat "$work/run.log")"
lines=$(grep -cE '^t = [0-9.e+-]+ / 10\.05 s  [0-9. ]+[kMG]?collisions/s  .* left$' "$work/run.log")
[ "$lines" -ge 2 ] || fail "run: $lines progress lines in its log: $(cat "$work/run.log")"
grep -q $'\r' "$work/run.log" && fail "run: a terminal's carriage return in the log"
grep -q "^simulated 10.05 s" "$work/run.log" || fail "run: no summary after the progress lines"

timeout -k 5 120 "$bin" run "$scene" -o "$work/run0" --set run.duration=1 --progress-every 0 > "$work/run0.log" 2>&1 </dev/null ||
  fail "run --progress-every 0 exited $?"
grep -q "collisions/s  .* left" "$work/run0.log" && fail "--progress-every 0 printed progress: $(cat "$work/run0.log")"

cp "$scene" "$work/base.toml"
printf '%s\n' 'scene = "base.toml"' 'seeds = 4' '[set]' '"run.duration" = 1.0' > "$work/sweep.toml"
timeout -k 5 120 "$bin" sweep "$work/sweep.toml" -o "$work/sweep" -j 2 --progress-every 0.2 > "$work/sweep.log" 2>&1 </dev/null ||
  fail "sweep exited $?: $(cat "$work/sweep.log")"
lines=$(grep -cE '^runs [0-4] / 4  [0-9. ]+[kMG]?collisions/s  .* left$' "$work/sweep.log")
[ "$lines" -ge 2 ] || fail "sweep: $lines progress lines in its log: $(cat "$work/sweep.log")"
grep -q "^sweep: 4 runs" "$work/sweep.log" || fail "sweep: no summary"
# Run again, every run complete: no worker is started, and the summary says so.
"$bin" sweep "$work/sweep.toml" -o "$work/sweep" > "$work/again.log" 2>&1 || fail "the resumed sweep exited $?"
grep -q "(4 complete before), nothing left to make" "$work/again.log" || fail "resumed summary: $(cat "$work/again.log")"

msg=$("$bin" run "$scene" -o "$work/bad" --progress-every -1 2>&1); code=$?
[ $code -eq 2 ] || fail "--progress-every -1 exited $code"
echo "$msg" | grep -q "progress-every" || fail "--progress-every -1: $msg"
echo "progress CLI ok"
