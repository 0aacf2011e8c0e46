#!/usr/bin/env bash
# granmovie run end to end: exit codes, messages, files (docs/cli.md, docs/run-file.md).
# Usage: run_cli.sh BUILD_BIN_DIR SOURCE_DIR
set -u
bin="$1/granmovie"; src="$2"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

scene="$src/assets/scenes/tests/small_mixture.toml"
"$bin" run "$scene" -o "$work/a" --quiet || fail "run exited $?"
[ -f "$work/a/run.h5" ] || fail "no run.h5"
[ ! -e "$work/a/run.h5.partial" ] || fail "partial left behind"
if /usr/bin/python3 -c 'import h5py' 2>/dev/null; then
  /usr/bin/python3 "$src/tests/io/check_layout.py" "$work/a/run.h5" || fail "h5py layout check"
else
  echo "h5py missing: install python3-h5py (tools/test does)"; exit 1
fi
if command -v h5dump >/dev/null; then
  h5dump -H "$work/a/run.h5" >/dev/null || fail "h5dump cannot read the file"
fi

# Bad input: exit 2 with file, line and key.
printf '[box]\nwidth = 1\nheight = 1\nbreadth = 2\n' > "$work/bad.toml"
msg=$("$bin" run "$work/bad.toml" -o "$work/b" 2>&1); code=$?
[ $code -eq 2 ] || fail "bad scene exited $code"
echo "$msg" | grep -q "bad.toml:4: box.breadth: unknown key" || fail "message: $msg"
msg=$("$bin" run "$scene" -o "$work/c" --set collisions.restitution=3 2>&1); code=$?
[ $code -eq 2 ] || fail "bad --set exited $code"
echo "$msg" | grep -q "expected a number in \[0, 1\], got 3" || fail "message: $msg"
# Rough disks: a bad beta, friction on smooth disks, a bad inertia (each file:line:key, exit 2).
sed 's/^restitution = .*/&\ntangential_restitution = 1.5/' "$src/assets/scenes/rough/segregation.toml" | grep -v '^tangential_restitution = 0.0' > "$work/rough.toml"
line=$(grep -n '^tangential_restitution = 1.5' "$work/rough.toml" | cut -d: -f1)
msg=$("$bin" run "$work/rough.toml" -o "$work/r" 2>&1); code=$?
[ $code -eq 2 ] || fail "bad tangential_restitution exited $code"
echo "$msg" | grep -q "rough.toml:$line: collisions.tangential_restitution: expected a number in \[-1, 1\]" || fail "message: $msg"
msg=$("$bin" run "$scene" -o "$work/r2" --set collisions.friction=0.3 2>&1); code=$?
[ $code -eq 2 ] || fail "friction on smooth disks exited $code"
echo "$msg" | grep -q "collisions.friction: friction limits the tangential impulse of rough disks" || fail "message: $msg"
msg=$("$bin" run "$scene" -o "$work/r3" --set species.small.inertia=0 2>&1); code=$?
[ $code -eq 2 ] || fail "inertia 0 exited $code"
echo "$msg" | grep -q "inertia: expected a number in (0, 1\]" || fail "message: $msg"
ls "$work/r" "$work/r2" "$work/r3" >/dev/null 2>&1 && fail "a refused rough scene left an output folder"
# A rough run's last frame as the state of another: the spins go on (frame 0 of
# the second run is the first's last, angular velocities and orientations too).
"$bin" run "$scene" -o "$work/spin1" --set collisions.tangential_restitution=0.5 --quiet || fail "rough run"
sed -e 's/^count = .*//' -e 's/^restitution = .*/&\ntangential_restitution = 0.5/' "$scene" > "$work/tail.toml"
printf '[initial]\nstate = "spin1/run.h5"\n' >> "$work/tail.toml"
"$bin" run "$work/tail.toml" -o "$work/spin2" --set run.warmup=0 --quiet || fail "rough run from a rough state"
/usr/bin/python3 - "$work/spin1/run.h5" "$work/spin2/run.h5" <<'PY' || fail "the spins did not go on"
import sys, h5py, numpy as np
a, b = h5py.File(sys.argv[1]), h5py.File(sys.argv[2])
assert np.array_equal(a["frames/angular_velocity"][-1], b["frames/angular_velocity"][0])
assert np.allclose(a["frames/orientation"][-1], b["frames/orientation"][0], rtol=0, atol=1e-12)
PY
msg=$("$bin" run "$work/none.toml" 2>&1); code=$?
[ $code -eq 2 ] || fail "missing scene exited $code"
echo "$msg" | grep -q "none.toml: cannot open the scene file" || fail "message: $msg"
msg=$("$bin" run "$scene" --set species.small.count=100000 -o "$work/d" 2>&1); code=$?
[ $code -eq 2 ] || fail "infeasible packing exited $code"
echo "$msg" | grep -q "close-packing\|random insertion" || fail "message: $msg"

# Inelastic collapse: r = 0.3 without TC stops at once with exit 3, a message
# naming the TC model, and a partial file; with TC the run completes.
msg=$("$bin" run "$scene" -o "$work/f" --set collisions.restitution=0.3 --set run.duration=5 --quiet 2>&1); code=$?
[ $code -eq 3 ] || fail "collapsing run exited $code"
echo "$msg" | grep -q "inelastic collapse at t = .*set \[collisions\] tc" || fail "message: $msg"
[ -f "$work/f/run.h5.partial" ] && [ ! -e "$work/f/run.h5" ] || fail "a collapsed run must leave only a partial file"
"$bin" run "$scene" -o "$work/g" --set collisions.restitution=0.3 --set collisions.tc=1e-5 --set run.duration=1 --quiet \
  || fail "the same run with TC exited $?"

# Quality presets: draft records 1/16 of the duration; --set wins over the preset.
"$bin" run "$scene" -o "$work/h" --quality draft --quiet || fail "draft run exited $?"
"$bin" run "$scene" -o "$work/i" --quality draft --set run.duration=0.3 --quiet || fail "draft run with --set exited $?"
duration() {  # [run] duration of the scene stored in a run file
  /usr/bin/python3 -c "import h5py, sys, tomllib; print(tomllib.loads(h5py.File(sys.argv[1]).attrs['scene'])['run']['duration'])" "$1"
}
base=$(/usr/bin/python3 -c "import sys, tomllib; print(tomllib.load(open(sys.argv[1], 'rb'))['run']['duration'])" "$scene")
/usr/bin/python3 -c "import sys; sys.exit(abs(float(sys.argv[1]) - float(sys.argv[2]) / 16) > 1e-12)" "$(duration "$work/h/run.h5")" "$base" \
  || fail "draft duration $(duration "$work/h/run.h5") is not $base / 16"
[ "$(duration "$work/i/run.h5")" = "0.3" ] || fail "--set did not win over the preset"
msg=$("$bin" run "$scene" -o "$work/j" --quality best 2>&1); code=$?
[ $code -eq 2 ] || fail "bad --quality exited $code"

# Interrupted: SIGINT stops the run, the file is readable but not complete.
"$bin" run "$scene" -o "$work/e" --set run.duration=1000 --set frames.interval=0.1 --quiet &
pid=$!
"$src/tests/support/signal_when_ready.sh" $pid INT 1.5 || { kill -KILL $pid; fail "the run did not install its stop handlers"; }
wait $pid; code=$?
[ $code -eq 130 ] || fail "interrupted run exited $code"
[ ! -e "$work/e/run.h5" ] || fail "an interrupted run left a complete-looking run.h5"
[ -f "$work/e/run.h5.partial" ] || fail "no partial file"
if command -v h5dump >/dev/null; then
  h5dump -a complete "$work/e/run.h5.partial" | grep -q "(0): 0" || fail "partial file not marked incomplete"
fi
echo "run CLI ok"
