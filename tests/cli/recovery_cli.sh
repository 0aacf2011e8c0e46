#!/usr/bin/env bash
# Recovery end to end: --resume never replaces a file not its own run's;
# failures stay visible (a run whose pictures fail is not complete, and
# --resume finishes it; a sweep merges only whole runs and says so); a scene
# or sweep file that never comes still stops on SIGINT, SIGTERM and SIGHUP;
# a sweep of 10^6 runs starts at once. Each case is bounded (timeout, ulimit).
# Usage: recovery_cli.sh BUILD_BIN_DIR SOURCE_DIR
set -u
bin="$1/granmovie"; src="$2"
work=$(mktemp -d "${TMPDIR:-/tmp}/granmovie-recovery-XXXXXX")
[ "${GRANMOVIE_KEEP_TEMP:-0}" = 1 ] || trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
py=/usr/bin/python3
S="$src/assets/scenes/tests/small_mixture.toml"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1

# expect CODE PATTERN -- COMMAND...: exit code and a stderr line holding PATTERN (30 s at most).
expect() {
  local code=$1 pattern=$2; shift 3
  local out status
  out=$( (ulimit -f 200000; timeout -k 5 30 "$@") 2>&1 >/dev/null); status=$?
  [ "$status" -eq "$code" ] || fail "exit $status (expected $code): $* -- $out"
  echo "$out" | grep -q -- "$pattern" || fail "message of '$*' lacks '$pattern': $out"
}
# unchanged FILE: the file has the inode, size and time it had when `keep FILE` ran.
keep() { stat -c '%i %s %Y' "$1" > "$1.kept-stat"; cp "$1" "$work/kept-copy"; }
unchanged() { stat -c '%i %s %Y' "$1" | cmp -s - "$1.kept-stat" && cmp -s "$1" "$work/kept-copy" || fail "$1 was changed"; }
# same_run A B: every dataset of two run files bit-identical (wall_seconds and resumes aside).
same_run() {
  $py - "$1" "$2" <<'EOF' || fail "$1 and $2 differ"
import sys, h5py
def datasets(path):
    out = {}
    with h5py.File(path, "r") as f:
        assert f.attrs["complete"] == 1, path + " is not complete"
        f.visititems(lambda n, o: out.__setitem__(n, o[()]) if isinstance(o, h5py.Dataset) else None)
        out["stats"] = {k: v for k, v in f["stats"].attrs.items() if k != "wall_seconds"}
    return out
a, b = datasets(sys.argv[1]), datasets(sys.argv[2])
assert sorted(a) == sorted(b), (sorted(a), sorted(b))
for name in a:
    if name == "stats": assert a[name] == b[name], (a[name], b[name])
    elif a[name].dtype.kind in "fiu": assert a[name].tobytes() == b[name].tobytes(), name
    else: assert (a[name] == b[name]).all(), name
EOF
}

timeout -k 5 60 "$bin" run "$S" -o "$work/ref" --quiet || fail "the small mixture did not run"

# --- 2. --resume never replaces a complete run, nor a file not its own ---------------------
cp -r "$work/ref" "$work/done"
keep "$work/done/run.h5"
out=$(timeout -k 5 30 "$bin" run "$S" -o "$work/done" --resume 2>&1) || fail "--resume of a complete run exited $?: $out"
echo "$out" | grep -q "is complete already; nothing to do" || fail "--resume of a complete run said: $out"
unchanged "$work/done/run.h5"
# Another scene, other overrides, or the same scene at another quality: refused, untouched.
expect 2 "is a complete run of another scene" -- "$bin" run "$S" -o "$work/done" --resume --set run.duration=0.1
unchanged "$work/done/run.h5"
expect 2 "is a complete run of another scene" -- "$bin" run "$S" -o "$work/done" --resume --quality draft
unchanged "$work/done/run.h5"
sed 's/restitution = 0.95/restitution = 0.9/' "$S" > "$work/other.toml"
expect 2 "give --force to replace it" -- "$bin" run "$work/other.toml" -o "$work/done" --resume
unchanged "$work/done/run.h5"
# Files that are not granmovie run files: text, another program's HDF5, a folder, a FIFO.
mkdir -p "$work/text" "$work/h5" "$work/dir" "$work/fifo"
echo "my notes" > "$work/text/run.h5"
$py -c "import h5py; h5py.File('$work/h5/run.h5', 'w').create_dataset('x', data=[1, 2])"
mkdir "$work/dir/run.h5"
mkfifo "$work/fifo/run.h5"
for d in text h5; do
  keep "$work/$d/run.h5"
  expect 2 "is not a granmovie run file" -- "$bin" run "$S" -o "$work/$d" --resume
  unchanged "$work/$d/run.h5"
done
expect 2 "run.h5: is a folder" -- "$bin" run "$S" -o "$work/dir" --resume
[ -d "$work/dir/run.h5" ] || fail "--resume removed a folder in its way"
expect 2 "not a regular file" -- "$bin" run "$S" -o "$work/fifo" --resume
[ -p "$work/fifo/run.h5" ] || fail "--resume removed a FIFO in its way"
# A damaged run file of this very scene (its /stats removed) is refused too.
cp -r "$work/ref" "$work/damaged"
$py -c "import h5py; f = h5py.File('$work/damaged/run.h5', 'r+'); del f['stats']"
keep "$work/damaged/run.h5"
expect 2 "is a damaged run file (no /stats)" -- "$bin" run "$S" -o "$work/damaged" --resume
unchanged "$work/damaged/run.h5"
# --force says so: the run is made anew, as the one never in the way.
timeout -k 5 60 "$bin" run "$S" -o "$work/text" --resume --force --quiet || fail "--resume --force exited $?"
same_run "$work/ref/run.h5" "$work/text/run.h5"
timeout -k 5 60 "$bin" run "$S" -o "$work/damaged" --resume --force --quiet || fail "--resume --force exited $?"
same_run "$work/ref/run.h5" "$work/damaged/run.h5"

# A checkpoint whose attributes were changed after it was written (frames,
# resumes, scene: what a resume relies on) is refused as damaged.
long="$work/long.toml"
sed 's/duration = 0.2/duration = 3.0/' "$S" > "$long"
for attribute in frames resumes; do
  "$bin" run "$long" -o "$work/cp-$attribute" --quiet 2>/dev/null &  # the program itself: its handlers are awaited
  pid=$!
  ( sleep 60; kill -KILL $pid 2>/dev/null ) &
  watchdog=$!
  "$src/tests/support/signal_when_ready.sh" $pid TERM 0.5 || fail "the run to stop did not start"
  wait $pid; code=$?
  kill $watchdog 2>/dev/null; wait $watchdog 2>/dev/null
  [ $code -eq 143 ] || fail "a stopped run exited $code"
  $py -c "import h5py; f = h5py.File('$work/cp-$attribute/run.h5.checkpoint', 'r+'); f.attrs['$attribute'] = max(0, int(f.attrs['$attribute']) - 1) if '$attribute' == 'frames' else 7"
  expect 2 "damaged (its attributes differ from their copy under the checksum)" -- \
    "$bin" run "$long" -o "$work/cp-$attribute" --resume
done

# --- 3. failures stay visible --------------------------------------------------------------
# The movie cannot be written (a file size limit of 300 kB: the run file,
# 150 kB, fits; the GIF, about 700 kB, does not): exit non-zero, no run.h5,
# the simulation's results kept; --resume then makes the pictures without
# simulating again, and the run file is the one of a run that never failed.
pictures=(--set output.movie=m.gif --set output.snapshot=s.png --set render.width=512 --set render.height=512)
timeout -k 5 60 "$bin" run "$S" -o "$work/pic-ref" --quiet "${pictures[@]}" || fail "the run with pictures exited $?"
out=$( (ulimit -f 300; timeout -k 5 60 "$bin" run "$S" -o "$work/pic" --quiet "${pictures[@]}") 2>&1); code=$?
[ $code -ne 0 ] || fail "a run whose movie failed exited 0"
echo "$out" | grep -q "makes the pictures without simulating again" || fail "the failed movie's message: $out"
[ ! -e "$work/pic/run.h5" ] || fail "a run whose movie failed left run.h5"
$py -c "import h5py, sys; sys.exit(int(h5py.File('$work/pic/run.h5.partial', 'r').attrs['complete'] != 0))" ||
  fail "the partial file of a run whose movie failed is not complete = 0"
out=$(timeout -k 5 60 "$bin" run "$S" -o "$work/pic" --resume "${pictures[@]}" 2>&1) || fail "the resume after a failed movie exited $?: $out"
echo "$out" | grep -q "the simulation had finished: the pictures were made from the stored frames" ||
  fail "the resume simulated again: $out"
same_run "$work/pic-ref/run.h5" "$work/pic/run.h5"
cmp -s "$work/pic-ref/m.gif" "$work/pic/m.gif" || fail "the movie made on resume differs from the one never failed"
cmp -s "$work/pic-ref/s.png" "$work/pic/s.png" || fail "the snapshot made on resume differs from the one never failed"
[ ! -e "$work/pic/run.h5.checkpoint" ] || fail "the finished resume left its checkpoint"

# The movie fails while the simulation goes on (an MP4, written as the frames
# come, past a limit of 1.5 MB; the run file is 0.6 MB, the movie 3.9 MB): the
# run is kept as a stopped run is, and --resume goes on to the end.
streaming=(--set output.movie=m.mp4 --set render.width=1024 --set render.height=1024 --set run.duration=0.5 --set frames.interval=0.01)
timeout -k 5 60 "$bin" run "$S" -o "$work/mp4-ref" --quiet "${streaming[@]}" || fail "the run with an MP4 exited $?"
out=$( (ulimit -f 1500; timeout -k 5 60 "$bin" run "$S" -o "$work/mp4" --quiet "${streaming[@]}") 2>&1); code=$?
[ $code -eq 2 ] || fail "a run whose movie failed midway exited $code: $out"
echo "$out" | grep -q "File too large; the run so far is in .*run.h5.partial (complete = 0): the same command with --resume goes on" ||
  fail "the message of a movie failed midway: $out"
[ ! -e "$work/mp4/run.h5" ] && [ -e "$work/mp4/run.h5.checkpoint" ] || fail "a movie failed midway left: $(ls "$work/mp4")"
timeout -k 5 60 "$bin" run "$S" -o "$work/mp4" --quiet --resume "${streaming[@]}" || fail "the resume after a movie failed midway exited $?"
same_run "$work/mp4-ref/run.h5" "$work/mp4/run.h5"
cmp -s "$work/mp4-ref/m.mp4" "$work/mp4/m.mp4" || fail "the movie finished on resume differs from the one never failed"

# A sweep: a damaged run is refused by --merge, naming the dataset, and made
# anew by the next sweep; an empty merge fails; counts are true.
cp "$S" "$work/base.toml"
cat > "$work/sweep.toml" <<'EOF'
scene = "base.toml"
seeds = 2
[axes]
"collisions.restitution" = [1.0, 0.9]
[set]
"run.duration" = 0.1
EOF
expect 2 "none of the sweep's 4 runs is complete: nothing to merge" -- "$bin" sweep "$work/sweep.toml" -o "$work/empty" --merge
[ ! -e "$work/empty/sweep.h5" ] || fail "an empty merge wrote sweep.h5"
out=$(timeout -k 5 60 "$bin" sweep "$work/sweep.toml" -o "$work/shard" --shard 99/100 2>&1) || fail "an empty shard exited $?: $out"
echo "$out" | grep -q "0 in this shard (0 complete before), nothing left to make" || fail "an empty shard's summary: $out"
timeout -k 5 60 "$bin" sweep "$work/sweep.toml" -o "$work/sw" -j 2 --quiet || fail "the sweep exited $?"
cp "$work/sw/sweep.h5" "$work/sweep-ref.h5"
for dataset in profiles series stats; do
  $py -c "import h5py; f = h5py.File('$work/sw/runs/p1-s2/run.h5', 'r+'); del f['$dataset']"
  expect 2 "p1-s2/run.h5: a damaged run file (no /$dataset)" -- "$bin" sweep "$work/sweep.toml" -o "$work/sw" --merge
  out=$(timeout -k 5 60 "$bin" sweep "$work/sweep.toml" -o "$work/sw" -j 2 2>&1) || fail "the sweep after a damaged run exited $?: $out"
  echo "$out" | grep -q "(3 complete before), made 1 on" || fail "the damaged run was not made anew: $out"
  $py -c "import h5py, sys; a, b = h5py.File('$work/sweep-ref.h5', 'r'), h5py.File('$work/sw/sweep.h5', 'r'); sys.exit(int(a['profiles/density'][()].tobytes() != b['profiles/density'][()].tobytes() or b.attrs['complete'] != 1))" ||
    fail "the sweep with a run made anew differs"
done
# A run that fails: the sweep exits non-zero and says the merge is not complete.
rm -r "$work/sw/runs/p0-s1"
mkdir -p "$work/sw/runs/p0-s1/run.h5.partial/x"  # in the run's way: it fails
out=$(timeout -k 5 60 "$bin" sweep "$work/sweep.toml" -o "$work/sw" -j 2 2>&1); code=$?
[ $code -eq 2 ] || fail "a sweep with a failed run exited $code: $out"
echo "$out" | grep -q "1 run failed" || fail "the failed run is not said: $out"
echo "$out" | grep -q "3 of 4 runs, complete = 0" || fail "the sweep with a failed run claims a complete merge: $out"

# --- 5. signals are answered while a scene or sweep file never comes ------------------------
mkfifo "$work/never.toml" "$work/pipe"
exec 8<>"$work/pipe"  # a writer (this shell) that never writes
# stops_within_a_second SIGNAL CODE COMMAND...: COMMAND (in the background, its
# standard input the silent pipe) ends with CODE within a second of SIGNAL,
# sent once its stop handlers are there; killed after 20 s otherwise.
stops_within_a_second() {
  local signal=$1 code=$2; shift 2
  "$@" < "$work/pipe" 2>/dev/null &
  local pid=$! start status elapsed
  ( sleep 20; kill -KILL $pid 2>/dev/null ) &
  local watchdog=$!
  "$src/tests/support/signal_when_ready.sh" $pid $signal 0.2 || fail "$*: no stop handlers"
  start=$(date +%s%N)
  wait $pid; status=$?
  elapsed=$(( ($(date +%s%N) - start) / 1000000 ))
  kill $watchdog 2>/dev/null; wait $watchdog 2>/dev/null
  [ $status -eq $code ] || fail "$* exited $status on SIG$signal (expected $code)"
  [ $elapsed -lt 1000 ] || fail "$* took $elapsed ms to stop on SIG$signal"
}
for signal in INT:130 TERM:143 HUP:129; do
  stops_within_a_second ${signal%:*} ${signal#*:} "$bin" run "$work/never.toml" -o "$work/never-run"
  stops_within_a_second ${signal%:*} ${signal#*:} "$bin" sweep "$work/never.toml" -o "$work/never-sweep"
  stops_within_a_second ${signal%:*} ${signal#*:} "$bin" run /dev/stdin -o "$work/stdin"
done
exec 8>&-
# Under mpirun, a stop of the ranks (as srun and Slurm's --signal send it) ends the sweep with 143.
if command -v mpirun >/dev/null; then
  sed 's/"run.duration" = 0.1/"run.duration" = 3.0/' "$work/sweep.toml" > "$work/long-sweep.toml"
  timeout -k 5 120 mpirun -np 3 "$bin" sweep "$work/long-sweep.toml" -o "$work/mpi" --quiet > "$work/mpi.txt" 2>&1 &
  pid=$!
  ranks=""
  for _ in $(seq 400); do
    launcher=$(pgrep -P $pid | head -n 1)
    [ -n "$launcher" ] && ranks=$(pgrep -P "$launcher" -x granmovie | tr '\n' ' ')
    [ "$(echo $ranks | wc -w)" -ge 3 ] && [ -e "$work/mpi/runs/p0-s1/log.txt" ] && break
    sleep 0.05
  done
  sleep 0.5
  for r in $ranks; do kill -TERM "$r" 2>/dev/null; done
  wait $pid; code=$?
  [ $code -eq 143 ] || fail "a SIGTERM'd sweep under mpirun exited $code: $(cat "$work/mpi.txt")"

  # mpirun itself, given the SIGTERM, exits 1: assets/sweeps/mpirun-sweep.sh passes the signal
  # on to it, waits for the ranks to stop, and exits 143; the stopped sweep then resumes.
  script="$src/assets/sweeps/mpirun-sweep.sh"
  PATH="$1:$PATH" timeout -k 5 120 "$script" "$work/long-sweep.toml" "$work/mpi-script" 3 > "$work/mpi-script.txt" 2>&1 &
  pid=$!
  for _ in $(seq 400); do
    job=$(pgrep -P $pid | head -n 1)
    [ -n "$job" ] && [ -e "$work/mpi-script/runs/p0-s1/log.txt" ] && break
    sleep 0.05
  done
  [ -n "$job" ] || fail "mpirun-sweep.sh did not start"
  launcher=$(pgrep -P "$job" -x mpirun)
  [ -n "$launcher" ] || fail "mpirun-sweep.sh started no mpirun"
  sleep 0.5
  kill -TERM "$job"
  wait $pid; code=$?
  [ $code -eq 143 ] || fail "mpirun-sweep.sh, SIGTERM'd, exited $code: $(cat "$work/mpi-script.txt")"
  ! kill -0 "$launcher" 2>/dev/null || fail "mpirun-sweep.sh ended before its mpirun"
  [ ! -e "$work/mpi-script/sweep.h5" ] || fail "a stopped sweep wrote sweep.h5"
  PATH="$1:$PATH" timeout -k 5 120 "$script" "$work/long-sweep.toml" "$work/mpi-script" 3 > "$work/mpi-script.txt" 2>&1 ||
    fail "the resumed sweep under mpirun-sweep.sh exited $?: $(cat "$work/mpi-script.txt")"
  $py -c 'import sys, h5py; assert h5py.File(sys.argv[1], "r").attrs["complete"] == 1' "$work/mpi-script/sweep.h5" ||
    fail "the resumed sweep under mpirun-sweep.sh is not complete"
fi

# --- 6. a sweep of 10^6 runs starts within seconds, in bounded memory -----------------------
cat > "$work/million.toml" <<'EOF'
scene = "base.toml"
seeds = 10
[axes]
"collisions.restitution" = [1.0, 0.99, 0.98, 0.97, 0.96, 0.95, 0.94, 0.93, 0.92, 0.91]
"reservoir.0.temperature" = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
"reservoir.1.temperature" = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
"run.duration" = [0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08, 0.09, 0.1, 0.11]
"series.interval" = [0.01, 0.011, 0.012, 0.013, 0.014, 0.015, 0.016, 0.017, 0.018, 0.019]
EOF
( ulimit -v 2000000; exec timeout -k 5 60 "$bin" sweep "$work/million.toml" -o "$work/million" -j 1 --quiet ) &
pid=$!
for _ in $(seq 300); do [ -n "$(ls "$work/million/runs" 2>/dev/null | head -n 1)" ] && break; sleep 0.05; done
[ -n "$(ls "$work/million/runs" 2>/dev/null | head -n 1)" ] || fail "the sweep of 10^6 runs made no run in 15 s"
kill -TERM $pid; wait $pid; code=$?
[ $code -eq 143 ] || fail "the stopped sweep of 10^6 runs exited $code"
echo "recovery CLI ok"
