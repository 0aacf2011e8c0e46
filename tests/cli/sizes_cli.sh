#!/usr/bin/env bash
# Radius spreads end to end: every refusal exits 2 naming file, line and key;
# a spread run stores each disk's drawn radius and mass (within its law, the
# mass following the radius), exports them (GSD and XYZ read back against the
# run file), draws them per disk, and resumes from a checkpoint to the same
# radii.
set -u
bin="$1/granmovie"; src="$2"
work=$(mktemp -d "${TMPDIR:-/tmp}/granmovie-sizes-XXXXXX"); trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# expect_error TEXT SCENE_TEXT: run exits 2 and says TEXT.
expect_error() {
  local text=$1
  printf '%s\n' "$2" > "$work/bad.toml"
  local msg; msg=$("$bin" run "$work/bad.toml" -o "$work/bad" 2>&1 >/dev/null); local got=$?
  [ $got -eq 2 ] || fail "exited $got, expected 2 ($msg)"
  echo "$msg" | grep -qF -- "$text" || fail "message '$msg' lacks '$text'"
  [ ! -e "$work/bad/run.h5" ] || fail "a run file after a refusal"
}
head='[box]
width = 0.02
height = 0.02
[run]
duration = 0.01
[[species]]
name = "g"
count = 20
radius = 1e-3'
expect_error "bad.toml:11: species[0].radius_spread: expected a relative spread sigma_a / <a> in [0, 0.5], got 0.7" \
  "$head
radius_distribution = \"gaussian\"
radius_spread = 0.7"
expect_error "bad.toml:10: species[0].radius_distribution: expected \"fixed\", \"uniform\", \"gaussian\" or \"lognormal\", got \"normal\"" \
  "$head
radius_distribution = \"normal\"
radius_spread = 0.1"
expect_error "bad.toml:10: species[0].radius_spread: expected no spread for fixed radii" "$head
radius_spread = 0.1"
# The mean 2e-3 m fits the box (4 x 2e-3 < 0.02 m), its largest log-normal disk (3.69 x) does not.
expect_error "species[0].radius_spread: the largest disk this spread can draw has radius 0.00737959 m" \
  "${head/radius = 1e-3/radius = 2e-3}
radius_distribution = \"lognormal\"
radius_spread = 0.5"
expect_error "species[0].radius_spread: missing" "$head
radius_distribution = \"uniform\""

# A spread run: radii and masses per disk in the run file.
scene="$src/assets/scenes/sizes/lognormal_clustering.toml"
"$bin" run "$scene" -o "$work/a" --set run.duration=0.1 --set frames.interval=0.02 --set output.movie='""' \
  --set profiles.interval=0.002 --set profiles.bins=10 > "$work/a.log" || fail "spread run"
grep -q "radii drawn per disk: .* area fraction .* (the scene's mean " "$work/a.log" || fail "no drawn sizes in: $(cat "$work/a.log")"
/usr/bin/python3 - "$work/a/run.h5" <<'PY' || fail "run file radii"
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
a, m = f["particles/radius"][()], f["particles/mass"][()]
w = np.sqrt(np.log(1 + 0.3**2)); mu = np.log(3.5e-4) - w * w / 2
assert len(np.unique(a)) == len(a) == 1200, "radii drawn per disk"
assert a.min() >= np.exp(mu - 3 * w) and a.max() <= np.exp(mu + 3 * w), (a.min(), a.max())
assert abs(np.log(a).mean() - mu) < 4 * w / np.sqrt(len(a)), np.log(a).mean()
assert np.allclose(m, (a / 3.5e-4) ** 3, rtol=1e-12), "mass ~ a^3 at mass 1 for the mean radius"
assert f["species/radius"][0] == 3.5e-4
PY
"$bin" export "$work/a/run.h5" -o "$work/a.gsd" || fail "export gsd"
/usr/bin/python3 "$src/tests/cli/check_export.py" "$work/a/run.h5" "$work/a.gsd" || fail "check gsd"
"$bin" export "$work/a/run.h5" -o "$work/a.xyz" || fail "export xyz"
/usr/bin/python3 "$src/tests/cli/check_export.py" "$work/a/run.h5" "$work/a.xyz" || fail "check xyz"
"$bin" render "$work/a/run.h5" -o "$work/a.png" >/dev/null || fail "render"
[ -s "$work/a.png" ] || fail "no picture"
# Profiles stay per species, Z in units of the species' mean radius.
"$bin" profiles "$work/a/run.h5" --csv "$work/profiles.csv" || fail "profiles"
[ "$(grep -c '^[^,]*,grains,' "$work/profiles.csv")" -eq 10 ] || fail "profiles: $(cat "$work/profiles.csv")"
grep -q ',grains,0.002,5.71429,' "$work/profiles.csv" || fail "profiles: Z = z / 3.5e-4 m expected"
# Stopped and resumed: the same radii, the same last frame as a run never stopped.
"$bin" run "$scene" -o "$work/whole" --set run.duration=0.5 --set output.movie='""' --quiet || fail "whole run"
"$bin" run "$scene" -o "$work/b" --set run.duration=0.5 --set output.movie='""' --quiet &
pid=$!
"$src/tests/support/signal_when_ready.sh" $pid INT 0.3 || { kill -KILL $pid; fail "no stop handlers"; }
wait $pid
[ -e "$work/b/run.h5.checkpoint" ] || fail "no checkpoint after the stop"
"$bin" run "$scene" -o "$work/b" --set run.duration=0.5 --set output.movie='""' --quiet --resume || fail "resume"
/usr/bin/python3 - "$work/whole/run.h5" "$work/b/run.h5" <<'PY' || fail "resumed run differs"
import sys, h5py, numpy as np
a, b = (h5py.File(p, "r") for p in sys.argv[1:])
for k in ["particles/radius", "particles/mass", "frames/position", "frames/velocity"]:
    assert np.array_equal(a[k][()], b[k][()]), k
PY
echo "sizes: ok"
