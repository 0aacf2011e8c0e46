#!/usr/bin/env bash
# Outputs never destroy inputs or other files, in every command (run, sweep,
# render, figure, movie, export, profiles, compare --diff):
#   1. an output that is an input (the same path spelled otherwise, a symbolic
#      link to it, a hard link to it) is refused, exit 2, naming both;
#   2. a symbolic link planted at a temporary name (NAME.partial.EXT, a
#      sweep's log.txt, sweep.h5.partial, the folder lock) is never written
#      through: the file it points to is unchanged;
#   3. an output that is a FIFO, a device or a folder is refused, --force too;
#   4. two outputs of one command with one name are refused before anything runs;
# and values that cannot work are refused before the run (frame rates a
# container cannot hold, line widths beyond the image), with messages that
# say what happened (a run file being written, a FIFO as a run file, a sweep
# file as a scene, no lock left behind). Every command is bounded (timeout).
# Usage: safe_outputs_cli.sh BUILD_BIN_DIR SOURCE_DIR
set -u
bin="$(cd "$1" && pwd)/granmovie"; src="$(cd "$2" && pwd)"
work=$(mktemp -d "${TMPDIR:-/tmp}/granmovie-safe-outputs-XXXXXX")
[ "${GRANMOVIE_KEEP_TEMP:-0}" = 1 ] || trap 'kill $live 2>/dev/null; rm -rf "$work"' EXIT
live=
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
  [ "${GRANMOVIE_KEEP_GOING:-0}" = 1 ] || exit 1
}
cd "$work" || exit 2
# expect CODE PATTERN -- COMMAND...: exit CODE within 30 s (a FIFO opened for
# writing would hang), and PATTERN (grep -F) in stderr.
expect() {
  local code=$1 pattern=$2; shift 3
  local out status
  out=$( (ulimit -f 200000; timeout -k 5 30 "$@") 2>&1 >/dev/null); status=$?
  [ "$status" -eq "$code" ] || fail "exit $status (expected $code): $* -- $out"
  grep -qF -- "$pattern" <<<"$out" || fail "message of '$*' lacks '$pattern': $out"
}
# unchanged FILE COPY: FILE still holds what COPY holds.
unchanged() { cmp -s "$1" "$2" || fail "$1 was changed"; }

cp "$src/assets/scenes/tests/small_mixture.toml" scene.toml
cp scene.toml scene.orig
"$bin" run scene.toml -o r --quiet --set run.duration=0.06 || fail "the run to read"
cp r/run.h5 run.orig
[ ! -e r/.granmovie-lock ] || fail "a finished run left r/.granmovie-lock"
"$bin" render r/run.h5 -o a.png || fail "render"
cp a.png a.orig
echo "not to be touched" > victim; cp victim victim.orig

# --- 1. an output that is an input --------------------------------------------------
same="is the same file as the run file r/run.h5"
mkdir -p x && ln -s r/run.h5 link.h5 && ln r/run.h5 hard.h5
for spelled in r/run.h5 ./x/../r/run.h5 link.h5 hard.h5; do
  expect 2 "-o $spelled is the same file as the run file r/run.h5" -- "$bin" export r/run.h5 -o "$spelled" --format xyz
done
ln -s r/run.h5 L.png && ln r/run.h5 H.png
expect 2 "-o L.png $same" -- "$bin" render r/run.h5 -o L.png
expect 2 "-o H.png $same" -- "$bin" render r/run.h5 -o H.png
ln -s r/run.h5 all_2.png
expect 2 "-o all_2.png $same" -- "$bin" render r/run.h5 -o all.png --all
expect 2 "-o H.png $same" -- "$bin" figure r/run.h5 -o H.png
ln -s r/run.h5 L.gif && ln r/run.h5 H.mp4
expect 2 "-o L.gif $same" -- "$bin" movie r/run.h5 -o L.gif
expect 2 "-o H.mp4 $same" -- "$bin" movie r/run.h5 -o H.mp4
expect 2 "--csv link.h5 is the same file as the run file r/run.h5" -- "$bin" profiles r/run.h5 --csv link.h5
expect 2 "-o hard.h5 is the same file as the run file r/run.h5" -- "$bin" profiles r/run.h5 -o hard.h5
ln -s a.png La.png
expect 2 "--diff La.png is the same file as EXPECTED a.png" -- "$bin" compare a.png a.png --diff La.png
expect 2 "--diff ./a.png is the same file as EXPECTED a.png" -- "$bin" compare a.png r/../a.png --diff ./a.png
# run: the scene is its input, --force or not.
expect 2 "output.hdf5 ./scene.toml is the same file as the scene scene.toml" -- \
  "$bin" run scene.toml -o . --set output.hdf5=scene.toml --force --quiet
mkdir s1 && ln -s ../scene.toml s1/run.h5
expect 2 "output.hdf5 s1/run.h5 is the same file as the scene scene.toml" -- "$bin" run scene.toml -o s1 --force --quiet
mkdir s2 && ln scene.toml s2/snap.png
expect 2 "output.snapshot s2/snap.png is the same file as the scene scene.toml" -- \
  "$bin" run scene.toml -o s2 --set output.snapshot=snap.png --force --quiet
# sweep: the merge is never the sweep file.
mkdir sw && printf 'scene = "../scene.toml"\nseeds = 1\n[set]\n"run.duration" = 0.02\n' > sw/sweep.h5
expect 2 "the merge sw/sweep.h5 is the same file as the sweep file sw/sweep.h5" -- "$bin" sweep sw/sweep.h5 -o sw -q
unchanged r/run.h5 run.orig; unchanged scene.toml scene.orig; unchanged a.png a.orig
[ -L L.png ] && [ -L link.h5 ] && [ -L s1/run.h5 ] || fail "a refused output's link was replaced"
[ -e sw/runs ] && fail "a refused sweep made its runs"

# --- 2. symbolic links planted at temporary names ------------------------------
plant() { for name in "$@"; do ln -sfn "$work/victim" "$name"; done; }
plant o.partial.png f.partial.png d.partial.png m.partial.gif m2.partial.mp4 t.partial.gsd t.partial.xyz p.partial.csv
"$bin" render r/run.h5 -o o.png || fail "render with a link at o.partial.png"
"$bin" figure r/run.h5 r/run.h5 -o f.png || fail "figure with a link at f.partial.png"
"$bin" compare a.png o.png --diff d.png >/dev/null || fail "compare --diff with a link at d.partial.png"
"$bin" movie r/run.h5 -o m.gif || fail "movie with a link at m.partial.gif"
"$bin" movie r/run.h5 -o m2.mp4 || fail "movie with a link at m2.partial.mp4"
"$bin" export r/run.h5 -o t.gsd || fail "export with a link at t.partial.gsd"
"$bin" export r/run.h5 -o t.xyz || fail "export with a link at t.partial.xyz"
"$bin" profiles r/run.h5 --csv p.csv || fail "profiles with a link at p.partial.csv"
for f in o.png f.png d.png m.gif m2.mp4 t.gsd t.xyz p.csv; do
  [ -f "$f" ] && [ ! -L "$f" ] || fail "$f was not written"
done
ls | grep -q partial && fail "a temporary name was left: $(ls | grep partial)"
unchanged victim victim.orig
# render --all into a folder of links; snapshots of a run with --force.
mkdir all && plant all/s_0.partial.png all/s_1.partial.png
"$bin" render r/run.h5 --all -o all/s.png || fail "render --all"
[ -f all/s_1.png ] && [ ! -e all/s_1.partial.png ] || fail "render --all left $(ls all)"
mkdir rf && plant rf/run.h5.partial rf/snap.partial.png rf/run.h5.checkpoint.new
"$bin" run scene.toml -o rf --set run.duration=0.02 --set output.snapshot=snap.png --force --quiet || fail "run --force over links"
[ -f rf/run.h5 ] && [ -f rf/snap.png ] && [ ! -e rf/run.h5.partial ] || fail "run --force: $(ls -la rf)"
# The folder's lock: a link there is refused, never followed.
mkdir lk && plant lk/.granmovie-lock
expect 2 "lk/.granmovie-lock: a symbolic link where granmovie keeps its lock" -- "$bin" run scene.toml -o lk --quiet
# A sweep's log.txt and merge.
mkdir -p sl/runs/p0-s1 && plant sl/runs/p0-s1/log.txt sl/sweep.h5.partial
printf 'scene = "../scene.toml"\nseeds = 1\n[set]\n"run.duration" = 0.02\n' > sl/sweep.toml
"$bin" sweep sl/sweep.toml -o sl -q -j 1 || fail "sweep with links at log.txt and sweep.h5.partial"
[ -f sl/sweep.h5 ] && [ -f sl/runs/p0-s1/log.txt ] && [ ! -L sl/runs/p0-s1/log.txt ] || fail "sweep: $(ls -la sl sl/runs/p0-s1)"
unchanged victim victim.orig

# --- 3. outputs that are not regular files, --force or not ----------------------
mkfifo fifo.png fifo.gif fifo.xyz fifo.csv fifo.h5; mkdir dir.png
for out in fifo.png /dev/null /dev/full; do
  expect 2 "-o $out: not a regular file" -- "$bin" render r/run.h5 -o "$out"
done
expect 2 "-o dir.png: is a folder" -- "$bin" render r/run.h5 -o dir.png
expect 2 "-o fifo.png: not a regular file (a FIFO)" -- "$bin" figure r/run.h5 -o fifo.png
expect 2 "-o fifo.gif: not a regular file (a FIFO)" -- "$bin" movie r/run.h5 -o fifo.gif
expect 2 "-o fifo.xyz: not a regular file (a FIFO)" -- "$bin" export r/run.h5 -o fifo.xyz
expect 2 "--csv fifo.csv: not a regular file (a FIFO)" -- "$bin" profiles r/run.h5 --csv fifo.csv
expect 2 "--diff /dev/null: not a regular file (a character device)" -- "$bin" compare a.png a.png --diff /dev/null
for force in "" --force; do
  expect 2 "output.hdf5 ./fifo.h5: not a regular file (a FIFO)" -- \
    "$bin" run scene.toml -o . --set output.hdf5=fifo.h5 --quiet $force
  expect 2 "output.snapshot ./dir.png: is a folder" -- \
    "$bin" run scene.toml -o . --set output.hdf5=new.h5 --set output.snapshot=dir.png --quiet $force
done
mkdir rp && mkfifo rp/run.h5.partial
expect 2 "output.hdf5's partial file rp/run.h5.partial: not a regular file (a FIFO)" -- \
  "$bin" run scene.toml -o rp --quiet --force
[ -p fifo.h5 ] && [ -d dir.png ] && [ ! -e new.h5 ] && [ -p rp/run.h5.partial ] || fail "--force replaced a special file"
# A FIFO given as a run file or an image is named as one (reading it would block).
expect 2 "fifo.h5: not a regular file (a FIFO)" -- "$bin" render fifo.h5 -o z.png
expect 2 "fifo.h5: not a regular file (a FIFO)" -- "$bin" export fifo.h5 -o z.xyz
expect 2 "fifo.png: not a regular file (a FIFO), not a PNG file" -- "$bin" compare fifo.png a.png

# --- 4. two outputs of one command with one name ---------------------------------
expect 2 "output.hdf5 d1/run.h5 and output.snapshot d1/run.h5 name the same file" -- \
  "$bin" run scene.toml -o d1 --set output.snapshot=run.h5
expect 2 "output.hdf5 d1/m.mp4 and output.movie d1/m.mp4 name the same file" -- \
  "$bin" run scene.toml -o d1 --set output.hdf5=m.mp4 --set output.movie=m.mp4
expect 2 "output.movie d1/m.gif and output.snapshot d1/m.gif name the same file" -- \
  "$bin" run scene.toml -o d1 --set output.snapshot=m.gif --set output.movie=m.gif
expect 2 "output.snapshot d1/run.h5.partial and output.hdf5's partial file d1/run.h5.partial name the same file" -- \
  "$bin" run scene.toml -o d1 --set output.snapshot=run.h5.partial
expect 2 "output.hdf5 d1/s_0.png and output.snapshot_times[0]'s snapshot d1/s_0.png name the same file" -- \
  "$bin" run scene.toml -o d1 --set output.snapshot=s.png --set 'output.snapshot_times=[0.1]' --set output.hdf5=s_0.png
expect 2 "-o same.csv and --csv ./same.csv name the same file" -- "$bin" profiles r/run.h5 -o same.csv --csv ./same.csv
[ ! -e d1 ] || fail "a refused run made its folder"

# --- values that cannot work, refused before the run --------------------------
expect 2 "output.fps: expected a frame rate in (0, 100] for GIF, got 101" -- \
  "$bin" run scene.toml -o v1 --set output.movie=m.gif --set output.fps=101
expect 2 "output.fps: expected a frame rate in (0, 240] for MP4, got 241" -- \
  "$bin" run scene.toml -o v1 --set output.movie=m.mp4 --set output.fps=241
expect 2 "fps must be in (0, 100] for GIF, got 120" -- "$bin" movie r/run.h5 -o v.gif --fps 120
expect 2 "render.outline_width: expected a width (px) in [0, 1024], the image's larger side, got 1e+09" -- \
  "$bin" run scene.toml -o v1 --set render.outline_width=1e9
expect 2 "render.reservoir_width: expected a width (px) in [0, 64], the image's larger side" -- \
  "$bin" render r/run.h5 -o v.png --set render.width=64 --set render.height=32 --set render.reservoir_width=65
"$bin" render r/run.h5 -o v.png --set render.width=64 --set render.height=32 --set render.reservoir_width=64 \
  --set render.outline_width=64 --set 'render.outline="#000000"' || fail "lines as wide as the image"
[ ! -e v1 ] && [ ! -e v.gif ] && [ ! -e v.partial.gif ] || fail "a refused value left files"

# --- messages ----------------------------------------------------------------------
expect 2 "sweep.toml: a sweep file (it has scene = and seeds), not a scene: run it with granmovie sweep" -- \
  "$bin" run sl/sweep.toml -o w1
# Sweeps that would run, but not as meant (--merge: nothing is run).
printf 'scene = "../scene.toml"\nseeds = 1\n[axes]\n"collisions.restitution" = [1.0, 0.9, 1]\n"species.small.name" = ["small", "tiny"]\n' \
  > sl/warn.toml
warnings=$(timeout -k 5 30 "$bin" sweep sl/warn.toml -o wm --merge -q 2>&1 >/dev/null)
grep -qF "warning: sl/warn.toml: axes.collisions.restitution lists 1.0 twice (values 0 and 2)" <<<"$warnings" ||
  fail "no warning for a repeated axis value: $warnings"
grep -qF "warning: sl/warn.toml: axes.species.small.name = \"tiny\" names the species tiny, large, the base scene small, large" \
  <<<"$warnings" || fail "no warning for an axis that renames the species: $warnings"
printf 'scene = "../scene.toml"\nseeds = 1\n[axes]\n"collisions.restitution" = [1.0, 0.9]\n' > sl/plain.toml
warnings=$(timeout -k 5 30 "$bin" sweep sl/plain.toml -o wp --merge -q 2>&1 >/dev/null)
grep -q warning <<<"$warnings" && fail "a plain sweep warned: $warnings"
# A run file being written by a live run.
( exec "$bin" run scene.toml -o lv --quiet --set run.duration=1000 --set frames.interval=0.5 ) &
live=$!
for _ in $(seq 100); do [ -e lv/run.h5.partial ] && break; sleep 0.1; done
expect 2 "lv/run.h5.partial: being written by another granmovie run" -- "$bin" render lv/run.h5.partial -o w.png
expect 2 "lv is being written by another granmovie run" -- "$bin" run scene.toml -o lv --quiet --resume
kill -INT $live; wait $live; live=
[ ! -e lv/.granmovie-lock ] || fail "a stopped run left its lock"
[ "$failures" -eq 0 ] || { echo "$failures failures"; exit 1; }
echo "safe outputs CLI ok"
