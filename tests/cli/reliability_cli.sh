#!/usr/bin/env bash
# Hostile but fair input, end to end: every case ends with a clear message and
# exit 2 (or the documented code), within its time, memory and disk bounds,
# and never with a crash, a hang, unbounded growth or a file that looks
# complete after a failure. Each case is bounded (timeout, ulimit).
# Usage: reliability_cli.sh BUILD_BIN_DIR SOURCE_DIR
set -u
bin="$1/granmovie"; src="$2"
work=$(mktemp -d "${TMPDIR:-/tmp}/granmovie-reliability-XXXXXX")
[ "${GRANMOVIE_KEEP_TEMP:-0}" = 1 ] || trap 'rm -rf "$work"' EXIT
# GRANMOVIE_KEEP_GOING=1 reports every failing case instead of stopping at the first.
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
  [ "${GRANMOVIE_KEEP_GOING:-0}" = 1 ] || exit 1
}
py=/usr/bin/python3
S="$src/assets/scenes/tests/small_mixture.toml"

# limit_memory KB: bounds the memory of what the (sub)shell runs next. An
# address-space limit (ulimit -v) normally; for a program built with
# AddressSanitizer (tools/test --sanitize), which reserves terabytes of
# address space for its shadow memory and cannot start under ulimit -v, the
# same bound on resident memory (ASan's hard_rss_limit_mb).
if grep -q -a __asan_init "$bin"; then
  limit_memory() { export ASAN_OPTIONS="${ASAN_OPTIONS:-}${ASAN_OPTIONS:+:}hard_rss_limit_mb=$(($1 / 1000))"; }
else
  limit_memory() { ulimit -v "$1"; }
fi

# expect CODE PATTERN -- COMMAND...: runs COMMAND (at most 30 s, 2 GB of
# memory, 200 MB of file) and checks its exit code and that stderr holds PATTERN.
expect() {
  local code=$1 pattern=$2; shift 3
  local out status
  out=$( (limit_memory 2000000; ulimit -f 200000; timeout -k 5 30 "$@") 2>&1 >/dev/null); status=$?
  [ "$status" -eq "$code" ] || fail "exit $status (expected $code): $* -- $out"
  echo "$out" | grep -q -- "$pattern" || fail "message of '$*' lacks '$pattern': $out"
}

# --- what a scene may ask for --------------------------------------------------
expect 2 "above limits.frames = 100000" -- "$bin" run "$S" -o "$work/u1" --set frames.interval=1e-9
expect 2 "above limits.series_samples" -- "$bin" run "$S" -o "$work/u2" --set series.interval=1e-13
expect 2 "above limits.profile_samples" -- "$bin" run "$S" -o "$work/u3" --set profiles.interval=1e-308
expect 2 "above limits.frame_bytes" -- "$bin" run "$S" -o "$work/u4" --set limits.frames=1e9 --set limits.frame_bytes=1e8 --set frames.interval=1e-6
expect 2 "species\[0\].radius: expected at least 1e-10 of the box" -- "$bin" run "$S" -o "$work/c1" --set species.small.radius=1e-107
expect 2 "initial.temperature: 1e+308 makes species small" -- "$bin" run "$S" -o "$work/c2" --set initial.temperature=1e308
expect 2 "species\[0\].mass: the mass of this species is 1e-300" -- "$bin" run "$S" -o "$work/c3" --set species.small.mass=1e-300
expect 2 "larger than 1 MB" -- "$bin" run /dev/zero -o "$work/z"
expect 2 "a folder, not a scene file" -- "$bin" run "$work" -o "$work/z"
# A huge box for few disks: memory follows N, not the box's area.
( limit_memory 1000000; timeout -k 5 30 "$bin" run "$S" -o "$work/box" --quiet --set box.width=400 --set box.height=400 \
    --set reservoir.0.z=4 --set reservoir.1.z=14 --set run.duration=1 ) || fail "a 400 m box of 330 disks did not run in 1 GB"

# --- walls, gravity and chosen states: refused before anything runs ----------
expect 2 "walls.left: box.boundary_x is \"periodic\": this side has no wall" -- \
  "$bin" run "$S" -o "$work/w1" --set box.boundary_z=walls --set walls.left.restitution=0.5
expect 2 "walls.bottom.amplitude: expected a frequency (Hz) with it" -- \
  "$bin" run "$S" -o "$work/w2" --set box.boundary_z=walls --set walls.bottom.amplitude=1e-3
expect 2 "gravity.acceleration: expected \[gx, gz\], two finite numbers" -- \
  "$bin" run "$S" -o "$work/w3" --set "gravity.acceleration=[0, nan]"
printf 'x,z,vx,vz,species\n0.01,0.01,0,0,small\n0.01,oops,0,0,small\n' > "$work/state.csv"
expect 2 "initial.state: $work/state.csv:3: row 2: z: expected a number, got \"oops\"" -- \
  "$bin" run "$S" -o "$work/w4" --set "initial.state=$work/state.csv"
[ ! -e "$work/w4" ] || fail "a refused state left an output folder"

# --- messages ------------------------------------------------------------------
expect 2 "^granmovie run: --set box.width=abc: box.width: expected a positive number (m), got a string" -- \
  "$bin" run "$S" -o "$work/m1" --set box.width=abc
expect 2 "output.hdf5: expected a plain file name" -- "$bin" run "$S" -o "$work/m2" --set output.hdf5=../escape.h5
expect 2 "output.hdf5: expected a plain file name" -- "$bin" run "$S" -o "$work/m2" --set output.hdf5=/tmp/escape.h5
"$bin" run "$S" -o "$work/r" --quiet || fail "the small mixture did not run"
expect 2 "the run has frames 0 to 10" -- "$bin" render "$work/r/run.h5" --frame -1 -o "$work/x.png"
expect 2 "expected a finite time" -- "$bin" render "$work/r/run.h5" --time nan -o "$work/x.png"
# A time outside the stored frames (at 0.05 to 0.25 s, every 0.02 s) is refused, not taken as the last frame;
# within half an interval of the ends it is the end's frame.
expect 2 "--time 9 s is outside the run's frames, which are at t = 0.05 to 0.25 s (11 frames)" -- \
  "$bin" render "$work/r/run.h5" --time 9 -o "$work/x.png"
expect 2 "--time -1 s is outside the run's frames" -- "$bin" render "$work/r/run.h5" --time=-1 -o "$work/x.png"
"$bin" render "$work/r/run.h5" --time 0.259 -o "$work/near_end.png" 2>/dev/null || fail "--time half an interval past the last frame"
mkdir -p "$work/folder"
expect 2 "expected a file name, got a folder" -- "$bin" render "$work/r/run.h5" -o "$work/folder/"
expect 2 "is a folder" -- "$bin" render "$work/r/run.h5" -o "$work/folder"
[ -z "$(ls -A "$work/folder")" ] || fail "render -o folder/ left files in the folder: $(ls -A "$work/folder")"
expect 2 "stopped before the first frame" -- \
  sh -c "'$bin' run '$S' -o '$work/nf' --quiet --set run.warmup=100 --set limits.frames=1e9 & p=\$!; '$src/tests/support/signal_when_ready.sh' \$p TERM 1; wait \$p; '$bin' render '$work/nf/run.h5.partial' -o '$work/x.png'"
expect 2 "is the file of a run that did not finish" -- "$bin" render "$work/nf/run.h5.partial" -o "$work/x.png"
# An 11-frame run of 330 disks: chunks no longer than the run (about 240 kB, not 8 MB).
[ "$(stat -c %s "$work/r/run.h5")" -lt 1000000 ] || fail "11 frames of 330 disks make $(stat -c %s "$work/r/run.h5") bytes"

# --- damaged and inconsistent run files ---------------------------------------------
damage() {  # damage NAME PYTHON: a copy of the good run file, changed by PYTHON (h5py file f)
  cp "$work/r/run.h5" "$work/$1.h5"
  $py -c "import h5py, numpy as np
f = h5py.File('$work/$1.h5', 'r+')
$2" || fail "could not make $1"
}
damage species7 "f['particles/species'][0] = 7"
damage species_neg "f['particles/species'][3] = -1"
damage short "d = f['particles/species'][:-100]; del f['particles/species']; f['particles/species'] = d"
damage rank3 "del f['frames/position']; f['frames/position'] = np.zeros((11, 330, 3))"
damage profile_shape "del f['profiles/density']; f['profiles/density'] = np.zeros((3, 7))"
damage claims "del f['frames/time']; f.create_dataset('frames/time', shape=(10**9,), dtype='f8', chunks=(1024,))"
for name in species7 species_neg short rank3 claims; do
  expect 2 "$name.h5: " -- "$bin" render "$work/$name.h5" -o "$work/$name.png"
  [ ! -e "$work/$name.png" ] || fail "render of $name.h5 wrote an image"
  expect 2 "$name.h5: " -- "$bin" movie "$work/$name.h5" -o "$work/$name.mp4"
  [ ! -e "$work/$name.mp4" ] || fail "movie of $name.h5 left a complete-looking movie"
done
expect 2 "profiles/density is not \[species, bins\]" -- "$bin" profiles "$work/profile_shape.h5" --csv "$work/p.csv"
# Outputs and options that would be ignored or misread are refused.
expect 2 "should end in .png, not .jpg" -- "$bin" render "$work/r/run.h5" -o "$work/x.jpg"
[ ! -e "$work/x.jpg" ] || fail "render wrote x.jpg"
expect 2 "drawn on movie frames only" -- "$bin" render "$work/r/run.h5" -o "$work/x.png" --set output.overlay=both
expect 2 "title has no part in them" -- "$bin" figure "$work/r/run.h5" -o "$work/f.png" --set title=x
expect 2 "bogus not in" -- "$bin" movie "$work/r/run.h5" -o "$work/o.mp4" --overlay bogus
[ ! -e "$work/x.png" ] && [ ! -e "$work/f.png" ] && [ -z "$(ls "$work" | grep '^o\.')" ] || fail "a refused command wrote a file"
# figure --set changes every panel's look: coloured by speed (viridis), some pixels are far from
# grey, as none of the species' black and grey figure is.
colourful() {
  MPLBACKEND=Agg $py -c "
import sys, matplotlib.image as m
a = m.imread(sys.argv[1])[..., :3]
sys.exit(0 if (a.max(-1) - a.min(-1) > 0.25).any() else 1)" "$1"
}
"$bin" figure "$work/r/run.h5" "$work/r/run.h5" -o "$work/f.png" || fail "figure"
"$bin" figure "$work/r/run.h5" "$work/r/run.h5" -o "$work/fs.png" --set render.color_by=speed || fail "figure --set"
! colourful "$work/f.png" && colourful "$work/fs.png" || fail "figure --set render.color_by=speed did not colour the disks"
# A run file cut short: its first bytes are HDF5's, the rest is missing.
cp "$work/r/run.h5" "$work/cut.h5" && truncate -s $(($(stat -c %s "$work/r/run.h5") / 2)) "$work/cut.h5"
expect 2 "cut.h5: starts as an HDF5 file but cannot be opened (truncated or damaged?)" -- "$bin" render "$work/cut.h5" -o "$work/cut.png"
# Damaged values are refused, never drawn wrong: a velocity, a frame time.
damage nan_velocity "f['frames/velocity'][4, 5, 1] = np.nan"
damage nan_time "f['frames/time'][3] = np.nan"
damage time_back "f['frames/time'][5] = f['frames/time'][4] - 1"
expect 2 "frames/velocity of frame 4 holds a velocity that is not finite (disk 5)" -- \
  "$bin" render "$work/nan_velocity.h5" --frame 4 -o "$work/v.png" --set render.color_by=speed
[ ! -e "$work/v.png" ] || fail "render of a NaN velocity wrote an image"
expect 2 "frames/time of frame 3 is not a finite number" -- "$bin" render "$work/nan_time.h5" -o "$work/t.png"
expect 2 "frames/time goes back at frame 5" -- "$bin" movie "$work/time_back.h5" -o "$work/t.mp4"
# A movie that meets a damaged frame says what it leaves: the frames before, under the ".partial" name.
damage nan_position "f['frames/position'][6, 3, 0] = np.nan"
expect 2 "nan_position.partial.mp4 plays the 6 frames before it" -- "$bin" movie "$work/nan_position.h5" -o "$work/nan_position.mp4"
[ -s "$work/nan_position.partial.mp4" ] && [ ! -e "$work/nan_position.mp4" ] || fail "the movie of a damaged frame left $(ls "$work" | grep nan_position)"
mkdir "$work/all"
expect 2 "the 6 frames before it (.*all/s_00.png to .*all/s_05.png) were written" -- \
  "$bin" render "$work/nan_position.h5" --all -o "$work/all/s_%02d.png"
[ "$(ls "$work/all" | wc -l)" -eq 6 ] || fail "render --all of a file damaged at frame 6 left $(ls "$work/all")"
damage nan_first "f['frames/position'][0, 3, 0] = np.nan"
expect 2 "frames/position of frame 0 holds a disk outside the box (disk 3)" -- "$bin" movie "$work/nan_first.h5" -o "$work/nan_first.mp4"
[ -z "$(ls "$work" | grep 'nan_first\.\(partial\.\)\?mp4')" ] || fail "a movie of no frame left $(ls "$work" | grep nan_first)"
# A PNG whose header claims 20000 x 20000 pixels: refused (or compared) without gigabytes.
$py - "$work/huge.png" <<'EOF' || fail "could not make huge.png"
import struct, sys, zlib
def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
with open(sys.argv[1], "wb") as f:
    f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 20000, 20000, 8, 2, 0, 0, 0)))
    f.write(chunk(b"IDAT", zlib.compress(b"\0" * 60001 * 100)) + chunk(b"IEND", b""))
EOF
"$bin" render "$work/r/run.h5" -o "$work/t.png" || fail "render"
expect 2 "sizes differ" -- "$bin" compare "$work/huge.png" "$work/t.png"
( limit_memory 1000000; timeout -k 5 30 "$bin" compare "$work/huge.png" "$work/huge.png" >/dev/null 2>&1 ); code=$?
[ $code -eq 2 ] || fail "compare of a truncated 20000^2 PNG exited $code"

# --- failures never look like success --------------------------------------------------
# A full disk (a file size limit): exit 2, a readable partial run file, no final-named movie.
mkdir "$work/full"
( ulimit -f 20000; trap '' XFSZ; timeout -k 5 60 "$bin" run "$S" -o "$work/full" --quiet --set frames.interval=1e-5 \
    --set limits.frames=1e6 ) 2>"$work/full.log"; code=$?
[ $code -eq 2 ] || fail "a full disk exited $code: $(cat "$work/full.log")"
# The system's reason, once (not followed by a guess at it).
grep -q "(File too large); " "$work/full.log" && ! grep -q "is the disk full" "$work/full.log" ||
  fail "full disk message: $(cat "$work/full.log")"
frames=$($py -c "import h5py; print(h5py.File('$work/full/run.h5.partial')['frames/time'].shape[0])") ||
  fail "the partial file of a full disk is not readable"
[ "$frames" -gt 100 ] || fail "the partial file of a full disk holds $frames frames"
mkdir "$work/fullm"
( ulimit -f 20000; trap '' XFSZ; timeout -k 5 60 "$bin" run "$S" -o "$work/fullm" --quiet --set frames.interval=1e-5 \
    --set limits.frames=1e6 --set output.movie=m.mp4 ) 2>/dev/null
[ ! -e "$work/fullm/m.mp4" ] && [ ! -e "$work/fullm/run.h5" ] || fail "a full disk left complete-looking files"
# A PNG that cannot be written says why, from errno (libpng's own message is
# "Write Error"); past the size limit the program itself ignores SIGXFSZ.
# (A device such as /dev/full is no output at all: safe_outputs_cli.sh.)
mkdir "$work/fullpng"
( ulimit -f 100; timeout -k 5 60 "$bin" render "$work/r/run.h5" -o "$work/fullpng/x.png" ) 2>"$work/fullpng.log"; code=$?
[ $code -eq 2 ] || fail "a PNG past the size limit exited $code: $(cat "$work/fullpng.log")"
grep -q "x.png: cannot write: File too large" "$work/fullpng.log" || fail "size limit message: $(cat "$work/fullpng.log")"
[ -z "$(ls -A "$work/fullpng")" ] || fail "a PNG past the size limit left files: $(ls "$work/fullpng")"
# A collapse (exit 3) leaves partial files only.
expect 3 "inelastic collapse" -- "$bin" run "$S" -o "$work/col" --set collisions.restitution=0.3 --set run.duration=5 \
  --set output.movie=m.mp4
[ ! -e "$work/col/m.mp4" ] && [ -e "$work/col/m.partial.mp4" ] || fail "a collapsed run left a complete-looking movie"
# A second run into the same folder is refused, and replaces the first with --force.
expect 2 "already holds run.h5 from an earlier run" -- "$bin" run "$S" -o "$work/r"
"$bin" run "$S" -o "$work/r" --quiet --force --set run.duration=0.1 || fail "--force"
$py -c "import h5py; assert h5py.File('$work/r/run.h5')['frames/time'].shape[0] == 6" || fail "--force did not replace"

# --- signals: honoured within a second whatever the scene --------------------------------
# stop_within SIGNAL CODE SECONDS SET...: a run sampling far faster than it
# collides, stopped by SIGNAL after 1 s, must exit CODE within SECONDS more.
stop_within() {
  local signal=$1 code=$2 bound=$3; shift 3
  stops=$((${stops:-0} + 1))
  "$bin" run "$S" -o "$work/stop$stops" --quiet --set species.small.count=3 --set species.large.count=0 \
    --set run.duration=1e6 --set limits.frames=1e30 --set limits.frame_bytes=1e40 --set limits.profile_samples=1e30 \
    --set limits.series_samples=1e30 "$@" &
  local pid=$! start status
  # 1 s after the run installed its stop handlers (signal 0: none sent).
  "$src/tests/support/signal_when_ready.sh" $pid 0 1 ||
    { kill -KILL $pid; fail "the run did not install its stop handlers ($*)"; return; }
  start=$(date +%s.%N)
  kill "-$signal" $pid
  for _ in $(seq 50); do kill -0 $pid 2>/dev/null || break; sleep 0.1; done
  if kill -0 $pid 2>/dev/null; then kill -KILL $pid; fail "SIGNAL $signal not honoured within 5 s ($*)"; return; fi
  wait $pid; status=$?
  [ $status -eq "$code" ] || fail "stopped by $signal, exited $status ($*)"
  awk -v a="$start" -v b="$(date +%s.%N)" -v c="$bound" 'BEGIN { exit !(b - a < c) }' || fail "$signal took more than $bound s ($*)"
}
# Each signal against each sampling far faster than the 3 disks collide: frames
# (1e-7), profiles (1e-12, and 1e-9 with a series).
for sig in INT:130 TERM:143 HUP:129; do
  stop_within "${sig%:*}" "${sig#*:}" 1 --set frames.interval=1e-7
  stop_within "${sig%:*}" "${sig#*:}" 1 --set profiles.interval=1e-12
  stop_within "${sig%:*}" "${sig#*:}" 1 --set profiles.interval=1e-9 --set series.interval=1
done
# A series sampled about a million times a second (wall time) holds some 45 MB
# after 1 s, which the stop writes twice (the run file and its checkpoint)
# before it exits: about 1 s on 2 busy cores, hence the looser bound
# (docs/testing.md, "Signals").
for sig in INT:130 TERM:143 HUP:129; do
  stop_within "${sig%:*}" "${sig#*:}" 4 --set series.interval=1e-7
done
stop_within TERM 143 4 --set series.interval=1e-9

# --- devices are refused (never written, never replaced); links are written through ---------
if [ "$(id -u)" -eq 0 ]; then
  mknod "$work/null" c 1 3
  expect 2 "null: not a regular file (a character device)" -- "$bin" render "$work/r/run.h5" -o "$work/null"
  [ -c "$work/null" ] || fail "render replaced a device with a regular file"
fi
"$bin" render "$work/r/run.h5" -o "$work/target.png" || fail "render"
ln -s target.png "$work/link.png"
"$bin" render "$work/r/run.h5" --frame 0 -o "$work/link.png" || fail "render through a link"
[ -L "$work/link.png" ] || fail "render replaced a symbolic link"
cmp -s "$work/target.png" "$work/link.png" && ! cmp -s "$work/target.png" "$work/t.png" || fail "not written through the link"
[ $failures -eq 0 ] || exit 1
echo "reliability CLI ok"
