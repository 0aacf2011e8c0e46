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
# A square box first and one twice as tall: the row is as tall as the tall panel, whichever
# comes first, and the two orders give images of one size.
"$bin" run "$scene" -o "$work/tall" --quiet --set box.height=0.04 --set run.duration=0.05 || fail "run (tall box)"
"$bin" figure "$work/run/run.h5" "$work/tall/run.h5" -o "$work/mixed1.png" --size 64 || fail "figure of mixed shapes"
"$bin" figure "$work/tall/run.h5" "$work/run/run.h5" -o "$work/mixed2.png" --size 64 || fail "figure of mixed shapes"
h1=$(file "$work/mixed1.png" | sed -E 's/.* x ([0-9]+),.*/\1/'); h2=$(file "$work/mixed2.png" | sed -E 's/.* x ([0-9]+),.*/\1/')
[ "$h1" = "$h2" ] && [ "$h1" -ge 128 ] || fail "figure of a square and a tall box: heights $h1 and $h2 (expected equal, >= 128)"
"$bin" profiles "$work/run/run.h5" "$work/run/run.h5" -o "$work/prof.png" --csv "$work/prof.csv" --labels a b || fail "profiles"
[ -s "$work/prof.png" ] || fail "no profile plot"
[ "$(wc -l < "$work/prof.csv")" -eq $((1 + 2 * 2 * 20)) ] || fail "profile table rows: $(wc -l < "$work/prof.csv")"
# Two seeds of one scene are told apart by their seeds in the default legend, one run given twice by its place.
"$bin" run "$scene" -o "$work/seed2" --quiet --set run.duration=0.05 --set initial.seed=2 || fail "run (seed 2)"
/usr/bin/python3 - "$src/tools/paper" "$work" <<'EOF' || fail "profiles' default labels"
import os, sys
sys.path.insert(0, sys.argv[1])
import plot_profiles, runfile
runs = [runfile.load(os.path.join(sys.argv[2], d, "run.h5")) for d in ("run", "seed2", "run")]
labels = plot_profiles.distinct([plot_profiles.label_of(r, runs) for r in runs], runs)
assert labels == ["r = 0.95, seed 1 (#1)", "r = 0.95, seed 2", "r = 0.95, seed 1 (#3)"], labels
EOF
"$bin" run "$scene" -o "$work/noprof" --quiet --set run.duration=0.05 --set profiles.bins=4 >/dev/null || fail "run"
printf 'title = "x"\n[box]\nwidth = 0.02\nheight = 0.02\n[[species]]\nradius = 2.5e-4\ncount = 10\n[run]\nduration = 0.01\n[frames]\ninterval = 0.01\n' > "$work/np.toml"
"$bin" run "$work/np.toml" -o "$work/np" --quiet || fail "run without profiles"
msg=$("$bin" profiles "$work/np/run.h5" -o "$work/x.png" 2>&1); [ $? -eq 2 ] || fail "profiles of a run without them should exit 2"
echo "$msg" | grep -q "the run has no profiles" || fail "message: $msg"
echo "render CLI ok"
