#!/usr/bin/env bash
# granmovie render / compare / figure end to end, and determinism across LP_NUM_THREADS.
set -u
bin="$1/granmovie"; src="$2"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

scene="$src/assets/scenes/tests/small_mixture.toml"
"$bin" run "$scene" -o "$work/run" --quiet --set output.snapshot=snap.png || fail "run"
[ -f "$work/run/snap.png" ] || fail "no snapshot"
LP_NUM_THREADS=1 "$bin" render "$work/run/run.h5" -o "$work/t1.png" || fail "render"
LP_NUM_THREADS=4 "$bin" render "$work/run/run.h5" -o "$work/t4.png" || fail "render"
cmp -s "$work/t1.png" "$work/t4.png" || fail "LP_NUM_THREADS changes the image"
cmp -s "$work/t1.png" "$work/run/snap.png" || fail "render of the last frame differs from the run's snapshot"
"$bin" compare "$work/t1.png" "$work/t4.png" >/dev/null || fail "compare identical exited $?"
"$bin" render "$work/run/run.h5" --all -o "$work/all_%03d.png" || fail "render --all"
[ -f "$work/all_000.png" ] && [ -f "$work/all_010.png" ] || fail "render --all files"
"$bin" render "$work/run/run.h5" --frame 0 -o "$work/small.png" --set render.width=300 --set render.height=300 || fail "--set"
"$bin" compare "$work/t1.png" "$work/all_000.png" >/dev/null; [ $? -eq 1 ] || fail "different frames should differ (exit 1)"
msg=$("$bin" compare "$work/t1.png" "$work/small.png" 2>&1); [ $? -eq 2 ] || fail "size mismatch should exit 2"
echo "$msg" | grep -q "sizes differ" || fail "message: $msg"
msg=$("$bin" compare "$work/none.png" "$work/t1.png" 2>&1); [ $? -eq 2 ] || fail "missing file should exit 2"
echo "$msg" | grep -q "none.png: cannot open" || fail "message: $msg"
"$bin" compare "$work/t1.png" "$work/all_000.png" --diff "$work/diff.png" >/dev/null; [ -f "$work/diff.png" ] || fail "no diff image"
msg=$("$bin" render "$work/run/run.h5" --frame 99 -o "$work/x.png" 2>&1); [ $? -eq 2 ] || fail "bad frame should exit 2"
"$bin" figure "$work/run/run.h5" "$work/run/run.h5" -o "$work/fig.png" --labels a b || fail "figure"
[ -f "$work/fig.png" ] || fail "no figure"
echo "render CLI ok"
