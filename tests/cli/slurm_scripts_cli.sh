#!/usr/bin/env bash
# The Slurm job script assets/sweeps/slurm-run.sh, with stand-ins for srun
# (runs its command) and sbatch (records its arguments): its log shows the
# run moving (progress lines, the summary), the options after DIR reach
# granmovie run, and a run stopped by SIGTERM (143) queues the job again with
# the same arguments. Usage: slurm_scripts_cli.sh BUILD_BIN_DIR SOURCE_DIR
set -u
bin_dir="$1"; src="$2"
work=$(mktemp -d "${TMPDIR:-/tmp}/granmovie-slurm-XXXXXX"); trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
scene="$src/assets/scenes/tests/small_mixture.toml"
mkdir "$work/fake"
printf '#!/bin/bash\nexec "$@"\n' > "$work/fake/srun"
printf '#!/bin/bash\necho "$@" >> "%s/sbatch.args"\n' "$work" > "$work/fake/sbatch"
chmod +x "$work/fake/srun" "$work/fake/sbatch"
export PATH="$work/fake:$bin_dir:$PATH"
cd "$work"

# About 2 s of wall time: progress lines every 0.2 s in the job's log.
timeout -k 5 120 bash "$src/assets/sweeps/slurm-run.sh" "$scene" "$work/run" --set run.duration=10 \
  --progress-every 0.2 > "$work/slurm.out" 2>&1 </dev/null || fail "slurm-run.sh exited $?: $(cat "$work/slurm.out")"
lines=$(grep -cE '^t = [0-9.e+-]+ / 10\.05 s  .*collisions/s  .* left$' "$work/slurm.out")
[ "$lines" -ge 2 ] || fail "$lines progress lines in the job's log: $(cat "$work/slurm.out")"
grep -q "^simulated 10.05 s" "$work/slurm.out" || fail "no summary in the job's log: $(cat "$work/slurm.out")"
[ ! -e "$work/sbatch.args" ] || fail "a complete run queued the job again"

# Stopped by the time limit's SIGTERM: exit 143 and the job queued again with its arguments.
bash "$src/assets/sweeps/slurm-run.sh" "$scene" "$work/long" --set run.duration=1000 > "$work/long.out" 2>&1 </dev/null &
job=$!
# srun execs granmovie: the job script's one child (its PID, nothing matched by name).
run_pid=""
for _ in $(seq 100); do run_pid=$(pgrep -P "$job"); [ -n "$run_pid" ] && [ -e "$work/long/run.h5.partial" ] && break; sleep 0.1; done
[ -n "$run_pid" ] || fail "the job started no run"
sleep 1
kill -TERM "$run_pid"
timeout 60 tail --pid="$job" -f /dev/null
wait "$job"; code=$?
[ $code -eq 143 ] || fail "the stopped job exited $code: $(cat "$work/long.out")"
grep -qx -- "$src/assets/sweeps/slurm-run.sh $scene $work/long --set run.duration=1000" "$work/sbatch.args" ||
  fail "sbatch was called with: $(cat "$work/sbatch.args" 2>/dev/null)"
echo "Slurm scripts ok"
