#!/usr/bin/env bash
# granmovie sweep of rough disks: sweep.h5 holds each run's rotational
# temperature profile and the seeds' means and errors of it and of the series'
# rotational temperature, checked against the run files; the smooth point of
# an axis over beta has NaN there.
# Usage: sweep_rough_cli.sh BUILD_BIN_DIR SOURCE_DIR
set -u
bin="$1/granmovie"; src="$2"
work=$(mktemp -d "${TMPDIR:-/tmp}/granmovie-sweep-rough-XXXXXX")
[ "${GRANMOVIE_KEEP_TEMP:-0}" = 1 ] || trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
py=/usr/bin/python3

cp "$src/assets/scenes/tests/small_mixture.toml" "$work/base.toml"
cat > "$work/sweep.toml" <<'EOF'
scene = "base.toml"
seeds = 2
[axes]
"collisions.tangential_restitution" = [-1.0, 0.4]
[set]
"run.warmup" = 0.01
"run.duration" = 0.05
"series.interval" = 0.01
EOF

timeout -k 5 120 "$bin" sweep "$work/sweep.toml" -o "$work/out" -j 2 --quiet || fail "sweep exited $?"
$py - "$work/out" <<'EOF' || fail "merged rotational temperatures differ from the run files"
import sys, os, h5py, numpy as np
d = sys.argv[1]
with h5py.File(os.path.join(d, "sweep.h5"), "r") as s:
    assert s.attrs["complete"] == 1
    runs_table = s["profiles/rotational_temperature_runs"][()]
    assert runs_table.shape == (2, 2, 2, 20), runs_table.shape
    # Point 0 is smooth (beta = -1): no spins, NaN everywhere.
    assert np.isnan(runs_table[0]).all()
    assert np.isnan(s["profiles/rotational_temperature"][0]).all()
    assert np.isnan(s["scalars/rotational_temperature"][0]).all()
    with h5py.File(os.path.join(d, "runs", "p0-s1", "run.h5"), "r") as r:
        assert "profiles/rotational_temperature" not in r
    # Point 1 is rough: each run's own profile bit for bit, the mean and the error over seeds.
    runs = [h5py.File(os.path.join(d, "runs", f"p1-s{k}", "run.h5"), "r") for k in (1, 2)]
    values = np.array([r["profiles/rotational_temperature"][()] for r in runs])
    assert runs_table[1].tobytes() == values.tobytes()
    assert np.allclose(s["profiles/rotational_temperature"][1], values.mean(axis=0), rtol=1e-12, atol=0, equal_nan=True)
    error = values.std(axis=0, ddof=1) / np.sqrt(2)
    assert np.allclose(s["profiles/rotational_temperature_error"][1], error, rtol=1e-9, atol=1e-15, equal_nan=True)
    series = np.array([r["series/rotational_temperature"][()].mean(axis=0) for r in runs])
    assert s["scalars/rotational_temperature"].shape == (2, 2)
    assert np.allclose(s["scalars/rotational_temperature"][1], series.mean(axis=0), rtol=1e-12)
    assert np.allclose(s["scalars/rotational_temperature_error"][1], series.std(axis=0, ddof=1) / np.sqrt(2), rtol=1e-9)
    assert (series > 0).all()
EOF

# A smooth sweep's file has no rotational datasets (as before).
sed -i 's/"collisions.tangential_restitution" = \[-1.0, 0.4\]/"collisions.restitution" = [1.0, 0.9]/' "$work/sweep.toml"
timeout -k 5 120 "$bin" sweep "$work/sweep.toml" -o "$work/smooth" -j 2 --quiet || fail "smooth sweep exited $?"
$py - "$work/smooth/sweep.h5" <<'EOF' || fail "a smooth sweep has rotational datasets"
import sys, h5py
with h5py.File(sys.argv[1], "r") as s:
    names = []
    s.visit(names.append)
    assert not [n for n in names if "rotational" in n], names
EOF
echo "sweep of rough disks: ok"
