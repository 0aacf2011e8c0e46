#!/usr/bin/env bash
# granmovie sweep end to end: the same sweep.h5 with -j 1, -j 2 and under
# mpirun; its means and errors against the run files; a stopped sweep resumed;
# shards and --merge; bad sweep files refused before anything runs.
# Usage: sweep_cli.sh BUILD_BIN_DIR SOURCE_DIR
set -u
bin="$1/granmovie"; src="$2"
work=$(mktemp -d "${TMPDIR:-/tmp}/granmovie-sweep-XXXXXX")
[ "${GRANMOVIE_KEEP_TEMP:-0}" = 1 ] || trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
py=/usr/bin/python3
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1

cp "$src/assets/scenes/tests/small_mixture.toml" "$work/base.toml"
cat > "$work/sweep.toml" <<'EOF'
scene = "base.toml"
seeds = 3
[axes]
"collisions.restitution" = [1.0, 0.9]
[set]
"run.duration" = 0.1
"series.interval" = 0.01
EOF

# same_datasets A B: every dataset of two sweep files equal, bit for bit.
same_datasets() {
  $py - "$1" "$2" <<'EOF'
import sys, h5py, numpy as np
def datasets(path):
    out = {}
    with h5py.File(path, "r") as f:
        f.visititems(lambda name, obj: out.__setitem__(name, obj[()]) if isinstance(obj, h5py.Dataset) else None)
        assert f.attrs["complete"] == 1, path + " is not complete"
    return out
a, b = datasets(sys.argv[1]), datasets(sys.argv[2])
assert sorted(a) == sorted(b), (sorted(a), sorted(b))
for name in a:
    if a[name].dtype.kind in "fiu":
        assert a[name].tobytes() == b[name].tobytes(), name
    else:
        assert (a[name] == b[name]).all(), name
EOF
}

timeout -k 5 120 "$bin" sweep "$work/sweep.toml" -o "$work/j1" -j 1 --quiet || fail "sweep -j 1 exited $?"
timeout -k 5 120 "$bin" sweep "$work/sweep.toml" -o "$work/j2" -j 2 --quiet || fail "sweep -j 2 exited $?"
same_datasets "$work/j1/sweep.h5" "$work/j2/sweep.h5" || fail "-j 1 and -j 2 differ"
if command -v mpirun >/dev/null; then
  # Built with AddressSanitizer (tools/test --sanitize): Open MPI's components,
  # loaded and unloaded at run time, leave allocations that LeakSanitizer
  # cannot name (and so cannot suppress); leaks are not checked in the ranks.
  asan_options="${ASAN_OPTIONS-}"
  if grep -q -a __asan_init "$bin"; then export ASAN_OPTIONS="${ASAN_OPTIONS:-}${ASAN_OPTIONS:+:}detect_leaks=0"; fi
  timeout -k 5 120 mpirun -np 3 "$bin" sweep "$work/sweep.toml" -o "$work/mpi" --quiet || fail "mpirun -np 3 exited $?"
  same_datasets "$work/j1/sweep.h5" "$work/mpi/sweep.h5" || fail "-j 1 and mpirun -np 3 differ"
  msg=$(timeout -k 5 60 mpirun -np 1 "$bin" sweep "$work/sweep.toml" -o "$work/np1" 2>&1); code=$?
  [ $code -ne 0 ] || fail "mpirun -np 1 exited 0"
  echo "$msg" | grep -q "under mpirun with a single process" || fail "message: $msg"
  [ ! -e "$work/np1/sweep.h5" ] || fail "mpirun -np 1 wrote a sweep.h5"
  export ASAN_OPTIONS="$asan_options"
else
  echo "mpirun missing: install openmpi-bin (tools/install-deps does)"; exit 1
fi

# The merge against the run files: mean over seeds, std (ddof 1) / sqrt(K).
$py - "$work/j1" "$src" <<'EOF' || fail "merged profiles differ from the run files"
import sys, os, h5py, numpy as np
d = sys.argv[1]
with h5py.File(os.path.join(d, "sweep.h5"), "r") as s:
    assert s["points/overrides"][0] == b"collisions.restitution=1.0", s["points/overrides"][()]
    assert s["points/seeds"][()].tolist() == [[1, 2, 3], [1, 2, 3]]
    for p in range(2):
        runs = [h5py.File(os.path.join(d, "runs", f"p{p}-s{k}", "run.h5"), "r") for k in (1, 2, 3)]
        for name in ("density", "temperature"):
            values = np.array([r["profiles/" + name][()] for r in runs])
            assert np.allclose(s["profiles/" + name][p], values.mean(axis=0), rtol=1e-12, atol=0, equal_nan=True), name
            error = values.std(axis=0, ddof=1) / np.sqrt(3)
            assert np.allclose(s["profiles/" + name + "_error"][p], error, rtol=1e-9, atol=1e-15, equal_nan=True), name
        pressure = np.array([r["series/pressure"][()].mean() for r in runs])
        assert np.isclose(s["scalars/pressure"][p], pressure.mean(), rtol=1e-12)
        assert s["points/collisions"][p].tolist() == [int(r["stats"].attrs["collisions"]) for r in runs]
        # Each run's own profiles and measures, against its file and claims.py's definitions.
        for name in ("density", "temperature"):
            values = np.array([r["profiles/" + name][()] for r in runs])
            assert np.array_equal(s["profiles/" + name + "_runs"][p], values, equal_nan=True), name
        for k, r in enumerate(runs):
            st = r["stats"].attrs
            assert s["points/tc_elastic_share"][p, k] == st["tc_elastic"] / (st["collisions"] + st.get("wall_collisions", 0))
    assert s["points/axes/collisions.restitution"][()].tolist() == [1.0, 0.9]
sys.path.insert(0, os.path.join(sys.argv[2], "tools", "paper"))
import claims, runfile
with h5py.File(os.path.join(d, "sweep.h5"), "r") as s:
    for p in range(2):
        for k in range(3):
            run = runfile.load(os.path.join(d, "runs", f"p{p}-s{k + 1}", "run.h5"))
            assert np.isclose(s["points/segregation"][p, k], claims.segregation(run)[0], rtol=1e-12, atol=0)
            assert np.isclose(s["points/clustering"][p, k], claims.clustering(run)[0], rtol=1e-12, atol=0)
EOF

# granmovie profiles of the merge: a curve per point (the mean over seeds, with its error), plot and table.
"$bin" profiles "$work/j1/sweep.h5" -o "$work/sweep_profiles.png" --csv "$work/sweep_profiles.csv" || fail "profiles of sweep.h5"
[ -s "$work/sweep_profiles.png" ] || fail "no plot of the sweep's profiles"
[ "$(wc -l < "$work/sweep_profiles.csv")" -eq $((1 + 2 * 2 * 20)) ] || fail "sweep profile rows: $(wc -l < "$work/sweep_profiles.csv")"
grep -q "^$work/j1/sweep.h5#1 collisions.restitution=0.9,large," "$work/sweep_profiles.csv" || fail "the table's run column names the point"
msg=$("$bin" profiles "$work/j1/sweep.h5" -o "$work/x.png" --labels a b c 2>&1); [ $? -eq 2 ] || fail "3 labels for 2 curves"
echo "$msg" | grep -q "3 labels for 2 curves" || fail "message: $msg"

# granmovie analyze of the merge: every complete run analysed as analyze does one run; per point
# g(r)'s mean and seed-to-seed error; S and C per run equal to sweep.h5's.
"$bin" analyze "$work/j1/sweep.h5" -o "$work/sweep_analysis.h5" 2>/dev/null || fail "analyze of sweep.h5"
"$bin" analyze "$work/j1/runs/p1-s2/run.h5" -o "$work/p1-s2_analysis.h5" 2>/dev/null || fail "analyze of a run"
$py - "$work" <<'EOF' || fail "the sweep's analysis"
import sys, os, h5py, numpy as np
w = sys.argv[1]
a, s = h5py.File(os.path.join(w, "sweep_analysis.h5"), "r"), h5py.File(os.path.join(w, "j1", "sweep.h5"), "r")
one = h5py.File(os.path.join(w, "p1-s2_analysis.h5"), "r")
assert sorted(a["runs"]) == [f"p{p}-s{k}" for p in range(2) for k in (1, 2, 3)], list(a["runs"])
assert np.array_equal(a["runs/p1-s2/rdf/g"][()], one["rdf/g"][()])
assert a["runs/p1-s2/measures"].attrs["clustering"] == one["measures"].attrs["clustering"]
np.testing.assert_allclose(a["points/segregation"][()], s["points/segregation"][()], rtol=1e-12)
np.testing.assert_allclose(a["points/clustering"][()], s["points/clustering"][()], rtol=1e-12)
g = np.array([a[f"runs/p1-s{k}/rdf/g"][()] for k in (1, 2, 3)])
np.testing.assert_allclose(a["points/rdf_g"][1], g.mean(axis=0), rtol=1e-12)
np.testing.assert_allclose(a["points/rdf_g_error"][1], g.std(axis=0, ddof=1) / np.sqrt(3), rtol=1e-9, atol=1e-15)
EOF

# Stopped midway by SIGTERM, then run again: the complete runs are kept, untouched,
# and the result is the sweep never stopped.
cat > "$work/long.toml" <<'EOF'
scene = "base.toml"
seeds = 3
[axes]
"collisions.restitution" = [1.0, 0.9]
[set]
"run.duration" = 1.0
"series.interval" = 0.01
EOF
timeout -k 5 300 "$bin" sweep "$work/long.toml" -o "$work/ref" -j 2 --quiet || fail "reference sweep exited $?"
timeout -k 5 300 "$bin" sweep "$work/long.toml" -o "$work/stopped" -j 2 --quiet &
pid=$!
for _ in $(seq 200); do [ -e "$work/stopped/runs/p0-s2/run.h5" ] && break; sleep 0.05; done
kill -TERM $pid; wait $pid; code=$?
[ $code -eq 143 ] || fail "a stopped sweep exited $code"
[ ! -e "$work/stopped/sweep.h5" ] || fail "a stopped sweep wrote sweep.h5"
complete=$(ls "$work"/stopped/runs/*/run.h5 2>/dev/null | wc -l)
[ "$complete" -ge 1 ] && [ "$complete" -lt 6 ] || fail "after the stop, $complete runs are complete (expected some, not all)"
stat -c '%n %i %Y' "$work"/stopped/runs/*/run.h5 > "$work/before.txt"
timeout -k 5 300 "$bin" sweep "$work/long.toml" -o "$work/stopped" -j 2 --quiet ||
  { code=$?; tail -n 5 "$work"/stopped/runs/*/log.txt; fail "the resumed sweep exited $code"; }
stat -c '%n %i %Y' $(cut -d' ' -f1 "$work/before.txt") | cmp -s - "$work/before.txt" || fail "the resume touched complete runs"
same_datasets "$work/ref/sweep.h5" "$work/stopped/sweep.h5" || fail "the resumed sweep differs from the one never stopped"

# A run killed from outside (as by the OOM killer) is a failure named as such,
# not a stop of the sweep: the other runs are made, the merge is written.
timeout -k 5 300 "$bin" sweep "$work/long.toml" -o "$work/killed" -j 2 > "$work/killed.txt" 2>&1 &
pid=$!
sweep_pid="" child=""
for _ in $(seq 400); do
  sweep_pid=$(pgrep -P $pid | head -n 1)
  [ -n "$sweep_pid" ] && child=$(pgrep -P "$sweep_pid" | head -n 1)
  [ -n "$child" ] && break
  sleep 0.025
done
[ -n "$child" ] || fail "no run of the sweep to kill"
kill -KILL "$child"; wait $pid; code=$?
[ $code -eq 2 ] || fail "a sweep whose run was killed exited $code: $(cat "$work/killed.txt")"
grep -q "the run was ended by signal 9 (Killed), not by the sweep" "$work/killed.txt" ||
  fail "the killed run is not named: $(cat "$work/killed.txt")"
grep -q "made 5 of 6" "$work/killed.txt" || fail "the summary miscounts: $(cat "$work/killed.txt")"
[ -e "$work/killed/sweep.h5" ] || fail "the sweep with a killed run wrote no sweep.h5"

# Shards make their own runs only; --merge makes none and merges what exists.
for k in 0 1 2; do
  timeout -k 5 120 "$bin" sweep "$work/sweep.toml" -o "$work/shards" --shard $k/3 -j 1 --quiet || fail "shard $k exited $?"
done
[ ! -e "$work/shards/sweep.h5" ] || fail "a shard wrote sweep.h5"
timeout -k 5 60 "$bin" sweep "$work/sweep.toml" -o "$work/shards" --merge --quiet || fail "--merge exited $?"
same_datasets "$work/j1/sweep.h5" "$work/shards/sweep.h5" || fail "three shards and a merge differ from one sweep"
# A merge that cannot be written (here a file size limit of 4 KB; a full disk
# alike) fails with exit 2 and leaves neither sweep.h5 nor its .partial.
rm "$work/shards/sweep.h5"
msg=$( (ulimit -f 4; timeout -k 5 60 "$bin" sweep "$work/sweep.toml" -o "$work/shards" --merge --quiet) 2>&1); code=$?
[ $code -eq 2 ] || fail "a merge past the file size limit exited $code: $msg"
echo "$msg" | grep -q "sweep.h5" || fail "message does not name sweep.h5: $msg"
echo "$msg" | grep -q "File too large" || fail "message does not give the system's reason: $msg"
[ ! -e "$work/shards/sweep.h5" ] && [ ! -e "$work/shards/sweep.h5.partial" ] || fail "a failed merge left a file: $(ls "$work/shards")"

# Bad input: exit 2, a message naming the problem, nothing written.
bad() {  # bad NAME PATTERN TOML...
  local name=$1 pattern=$2; shift 2
  printf '%s\n' "$@" > "$work/$name.toml"
  local msg code
  msg=$(timeout -k 5 60 "$bin" sweep "$work/$name.toml" -o "$work/$name" 2>&1); code=$?
  [ $code -eq 2 ] || fail "$name exited $code: $msg"
  echo "$msg" | grep -q -- "$pattern" || fail "$name: message lacks '$pattern': $msg"
  [ ! -e "$work/$name" ] || fail "$name left $work/$name behind"
}
bad unknown_key "point 0 (collisions.restitucion=0.5): .*collisions.restitucion: unknown key" \
  'scene = "base.toml"' 'seeds = 2' '[axes]' '"collisions.restitucion" = [0.5]'
bad empty_axis "axes.collisions.restitution: expected a list of at least one value" \
  'scene = "base.toml"' 'seeds = 2' '[axes]' '"collisions.restitution" = []'
bad bad_point "point 1 (collisions.restitution=2): .*expected a number in \[0, 1\], got 2" \
  'scene = "base.toml"' 'seeds = 2' '[axes]' '"collisions.restitution" = [0.9, 2]'
bad no_scene "none.toml: cannot open the scene file" 'scene = "none.toml"' 'seeds = 2'
bad seed_axis "the seeds come from the top-level key seeds" \
  'scene = "base.toml"' 'seeds = 2' '[axes]' '"initial.seed" = [1, 2]'
bad bad_seeds "seeds: expected a number of seeds" 'scene = "base.toml"' 'seeds = [1, 1]'
bad unknown_top "colour: unknown key" 'scene = "base.toml"' 'seeds = 2' 'colour = 3'
bad bins "the points of a sweep share one shape of profiles" \
  'scene = "base.toml"' 'seeds = 1' '[axes]' '"profiles.bins" = [10, 20]'
bad bad_title "title: {collisions.restitutio} is neither an axis of \[axes\], a key of \[\[points\]\], nor {seed}" \
  'scene = "base.toml"' 'seeds = 1' 'title = "r = {collisions.restitutio}"' '[axes]' '"collisions.restitution" = [0.9]'
bad title_twice "title: given twice: here and in \[set\]" \
  'scene = "base.toml"' 'seeds = 1' 'title = "r"' '[set]' 'title = "s"'

# Each run's title: from the template, or the base title followed by the axis values.
printf '%s\n' 'scene = "base.toml"' 'seeds = [3, 4]' 'title = "r = {collisions.restitution}, seed {seed}"' \
  '[axes]' '"collisions.restitution" = [1.0, 0.9]' '[set]' '"run.duration" = 0.02' > "$work/titled.toml"
printf '%s\n' 'scene = "base.toml"' 'seeds = 1' '[axes]' '"collisions.restitution" = [1.0, 0.9]' \
  '"run.duration" = [0.02]' > "$work/untitled.toml"
timeout -k 5 120 "$bin" sweep "$work/titled.toml" -o "$work/titled" -j 2 --quiet || fail "titled sweep exited $?"
timeout -k 5 120 "$bin" sweep "$work/untitled.toml" -o "$work/untitled" -j 2 --quiet || fail "untitled sweep exited $?"
$py - "$work" <<'EOF' || fail "the runs' titles"
import sys, os, h5py, tomllib
def title(path):
    text = h5py.File(os.path.join(sys.argv[1], path), "r").attrs["scene"]
    return tomllib.loads(text.decode() if isinstance(text, bytes) else text)["title"]
for p, r in enumerate(["1.0", "0.9"]):
    for s in (3, 4):
        assert title(f"titled/runs/p{p}-s{s}/run.h5") == f"r = {r}, seed {s}", title(f"titled/runs/p{p}-s{s}/run.h5")
    want = f"small mixture, collisions.restitution={r}, run.duration=0.02"
    assert title(f"untitled/runs/p{p}-s1/run.h5") == want, title(f"untitled/runs/p{p}-s1/run.h5")
EOF

# A title's key that only some points set: the others show their scene's own value,
# and a scene that does not give it (its default) is refused, not shown as nothing.
bad title_default "title: {collisions.tangential_restitution} is not set by every point, and the scene .*base.toml does not give it" \
  'scene = "base.toml"' 'seeds = 1' 'title = "beta {collisions.tangential_restitution}"' \
  '[axes]' '"collisions.restitution" = [0.9]' '[[points]]' '"collisions.tangential_restitution" = 0.5'
printf '%s\n' 'scene = "base.toml"' 'seeds = 1' 'title = "r = {collisions.restitution}"' \
  '[axes]' '"run.duration" = [0.02]' '[[points]]' '"collisions.restitution" = 0.5' '"run.duration" = 0.02' > "$work/mixed.toml"
timeout -k 5 120 "$bin" sweep "$work/mixed.toml" -o "$work/mixed" -j 2 --quiet || fail "mixed sweep exited $?"
$py - "$work/mixed" <<'EOF2' || fail "a title's key from the scene"
import sys, os, h5py, tomllib
for p, r in enumerate(["0.95", "0.5"]):
    text = h5py.File(os.path.join(sys.argv[1], "runs", f"p{p}-s1", "run.h5"), "r").attrs["scene"]
    title = tomllib.loads(text.decode() if isinstance(text, bytes) else text)["title"]
    assert title == f"r = {r}", title
EOF2

bad empty_point "an empty \[\[points\]\] table" 'scene = "base.toml"' 'seeds = 1' '[[points]]'
bad point_seed "points.0.initial.seed: the seeds come from the top-level key seeds" \
  'scene = "base.toml"' 'seeds = 1' '[[points]]' '"initial.seed" = 3'

# [[points]] after the grid: each its own overrides (over [set]'s), in /points/axes and the titles;
# a repeated table is warned of.
printf '%s\n' 'scene = "base.toml"' 'seeds = 1' 'title = "r = {collisions.restitution} for {run.duration} s"' \
  '[axes]' '"collisions.restitution" = [1.0, 0.9]' '[set]' '"run.duration" = 0.02' \
  '[[points]]' '"collisions.restitution" = 0.6' '"run.duration" = 0.04' \
  '[[points]]' '"collisions.restitution" = 0.5' '[[points]]' '"collisions.restitution" = 0.50' > "$work/listed.toml"
msg=$(timeout -k 5 120 "$bin" sweep "$work/listed.toml" -o "$work/listed" -j 2 2>&1) || fail "listed sweep exited $?: $msg"
echo "$msg" | grep -q "warning: .*listed.toml: \[\[points\]\] 2 repeats \[\[points\]\] 1" || fail "no warning of a repeated point: $msg"
$py - "$work/listed" <<'EOF' || fail "[[points]]"
import sys, os, h5py, tomllib
d = sys.argv[1]
s = h5py.File(os.path.join(d, "sweep.h5"), "r")
assert s["points/axes/collisions.restitution"][()].tolist() == [1.0, 0.9, 0.6, 0.5, 0.5]
assert s["points/axes/run.duration"][()].tolist() == [0.02, 0.02, 0.04, 0.02, 0.02]
assert s["points/complete"][()].tolist() == [[1]] * 5
for p, (r, t) in enumerate([("1.0", 0.02), ("0.9", 0.02), ("0.6", 0.04), ("0.5", 0.02)]):
    text = h5py.File(os.path.join(d, "runs", f"p{p}-s1", "run.h5"), "r").attrs["scene"]
    scene = tomllib.loads(text.decode() if isinstance(text, bytes) else text)
    assert scene["title"] == f"r = {r} for {t:g} s", scene["title"]
    assert scene["run"]["duration"] == t and scene["collisions"]["restitution"] == float(r), scene
EOF

mkdir -p "$work/ro" && chmod 500 "$work/ro"
if [ "$(id -u)" -ne 0 ]; then
  msg=$("$bin" sweep "$work/sweep.toml" -o "$work/ro/x" 2>&1); [ $? -eq 2 ] || fail "an unwritable folder: $msg"
fi
msg=$("$bin" sweep "$work/sweep.toml" -o /proc/granmovie 2>&1); [ $? -eq 2 ] || fail "an unwritable folder: $msg"
echo "$msg" | grep -q "cannot create the output folder" || fail "message: $msg"
echo "sweep CLI ok"
